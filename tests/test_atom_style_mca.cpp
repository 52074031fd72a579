/* ----------------------------------------------------------------------
   atom_style mca: sphere compatibility and the per-automaton bond lists.

   The bond entries are filled from a rule f(atom-ID, partner-ID) (a test-only way to fill
   them; bond creation comes with pair_style mca), so after any sequence of migrations,
   restarts and data-file round trips every rank can check every entry of its atoms
   exactly (bit for bit) against the rule.  The same binary runs on 1, 2 and 4 ranks.
------------------------------------------------------------------------- */

#include "mca_test_lammps.h"

#include "atom.h"
#include "atom_vec_mca.h"
#include "compute.h"
#include "math_const.h"
#include "modify.h"
#include "update.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

using namespace LAMMPS_NS;
using MCATest::sum_all;

namespace {

constexpr int LATTICE_N = 8;    // atoms per box edge; box is periodic, 8 x 8 x 8
constexpr int NATOMS = LATTICE_N * LATTICE_N * LATTICE_N;

struct Entry {
  tagint partner;
  int state;
  double r0, gamma[3], rolling[3], twist;
};

// the rule: 6 partners per atom, values that are not exactly representable in few digits
std::vector<Entry> rule_entries(tagint t, tagint natoms)
{
  std::vector<Entry> entries;
  for (tagint d : {tagint(1), tagint(2), tagint(5), natoms - 1, natoms - 2, natoms - 5}) {
    const tagint p = (t - 1 + d) % natoms + 1;
    Entry e;
    e.partner = p;
    e.state = int((t * p) % 8);
    // the two entries of a pair agree as fix mca/bonds checks after a read: the same state,
    // r0 and twist, opposite shear and bending angles (all bit for bit)
    e.r0 = 0.9 + 0.001 * (t + p) + 1.0 / (3.0 * t * p);
    e.gamma[0] = std::sin(double(t)) * p - std::sin(double(p)) * t;
    e.gamma[1] = (t - p) / 7.0;
    e.gamma[2] = std::sqrt(double(t + p)) * double(t - p);
    e.rolling[0] = std::cos(double(t * p)) / 3.0 * double(t - p);
    e.rolling[1] = 1.0 / (7.0 + p) - 1.0 / (7.0 + t);
    e.rolling[2] = std::log(double(t + 1)) - std::log(double(p + 1));
    e.twist = std::sin(double(t * p)) / double(t + p);
    entries.push_back(e);
  }
  return entries;
}

// per-atom state that a round trip must preserve, indexed by tag, identical on all ranks
struct Snapshot {
  static constexpr int NV = 12;    // x(3) v(3) omega(3) radius rmass image
  std::vector<double> values;
  bool operator==(const Snapshot &o) const { return values == o.values; }
};

}    // namespace

class AtomStyleMCA : public MCATest::LammpsTest {
 protected:
  AtomVecMCA *avec() { return dynamic_cast<AtomVecMCA *>(lmp->atom->avec); }

  // 512 automata on a periodic simple-cubic lattice, random velocities and spins
  void make_lattice(const std::string &style_args = "")
  {
    commands({"atom_style mca " + style_args, "lattice sc 1.0", "region box block 0 8 0 8 0 8",
              "create_box 1 box", "create_atoms 1 box", "set type 1 diameter 0.8 density 1.5",
              "velocity all create 2.0 4928459 dist gaussian", "set atom * omega 0.5 -0.25 1.0",
              "neighbor 0.3 bin", "neigh_modify every 1 delay 0 check yes", "timestep 0.005",
              "fix move all nve/sphere"});
  }

  void fill_by_rule()
  {
    Atom *atom = lmp->atom;
    for (int i = 0; i < atom->nlocal; i++)
      for (const Entry &e : rule_entries(atom->tag[i], atom->natoms)) {
        const int m = avec()->add_entry(i, e.partner, e.state, e.r0);
        ASSERT_GE(m, 0);
        for (int d = 0; d < 3; d++) {
          avec()->entry(i, m).gamma[d] = e.gamma[d];
          avec()->entry(i, m).rolling[d] = e.rolling[d];
        }
        avec()->entry(i, m).twist = e.twist;
      }
  }

  // number of entries, over all ranks, that differ from the rule (0 = all exact)
  long long mismatches_with_rule()
  {
    Atom *atom = lmp->atom;
    AtomVecMCA *av = avec();
    long long bad = 0;
    for (int i = 0; i < atom->nlocal; i++) {
      const auto expected = rule_entries(atom->tag[i], atom->natoms);
      if (av->nentries(i) != int(expected.size())) {
        bad++;
        continue;
      }
      for (int m = 0; m < av->nentries(i); m++) {
        const Entry &e = expected[m];
        const MCA::BondEntry &have = av->entries(i)[m];
        bad += (have.partner != e.partner) || (have.state != e.state) || (have.r0 != e.r0) ||
               (have.gamma[0] != e.gamma[0]) || (have.gamma[1] != e.gamma[1]) ||
               (have.gamma[2] != e.gamma[2]) || (have.twist != e.twist);
        for (int d = 0; d < 3; d++) bad += have.rolling[d] != e.rolling[d];
        for (double reserved : have.reserved) bad += reserved != 0.0;
      }
    }
    return sum_all(bad);
  }

  Snapshot snapshot()
  {
    Atom *atom = lmp->atom;
    std::vector<double> local(Snapshot::NV * atom->natoms, 0.0);
    for (int i = 0; i < atom->nlocal; i++) {
      double *row = &local[Snapshot::NV * (atom->tag[i] - 1)];
      for (int k = 0; k < 3; k++) {
        row[k] = atom->x[i][k];
        row[3 + k] = atom->v[i][k];
        row[6 + k] = atom->omega[i][k];
      }
      row[9] = atom->radius[i];
      row[10] = atom->rmass[i];
      row[11] = double(atom->image[i]);
    }
    Snapshot s;
    s.values.resize(local.size());
    // each tag is owned by exactly one rank: the sum with zeros is exact
    MPI_Allreduce(local.data(), s.values.data(), int(local.size()), MPI_DOUBLE, MPI_SUM,
                  MPI_COMM_WORLD);
    return s;
  }

  std::set<tagint> owned_tags()
  {
    std::set<tagint> tags;
    for (int i = 0; i < lmp->atom->nlocal; i++) tags.insert(lmp->atom->tag[i]);
    return tags;
  }
};

/* ----------------------------------------------------------------------
   sphere data files load unchanged; set diameter/density, fix nve/sphere and
   compute erotate/sphere work on atom_style mca exactly as on sphere
------------------------------------------------------------------------- */

TEST_F(AtomStyleMCA, ReadsSphereDataFileAndWorksWithSphereCommands)
{
  const std::string data = scratch("data");
  if (me == 0) {
    std::ofstream out(data);
    out << "sphere data file\n\n3 atoms\n1 atom types\n\n0 10 xlo xhi\n0 10 ylo yhi\n"
           "0 10 zlo zhi\n\nAtoms # sphere\n\n"
           "1 1 1.0 2.0 1.0 1.0 1.0\n2 1 0.5 3.0 5.0 5.0 5.0\n3 1 2.0 1.0 8.0 2.0 6.0\n";
  }
  MPI_Barrier(MPI_COMM_WORLD);
  commands({"atom_style mca", "read_data " + data});
  std::remove(data.c_str());
  ASSERT_EQ(lmp->atom->natoms, 3);

  // rmass = density * pi d^3 / 6, radius = d / 2 (sphere's data-file convention)
  const double d[] = {1.0, 0.5, 2.0}, rho[] = {2.0, 3.0, 1.0};
  Atom *atom = lmp->atom;
  for (int i = 0; i < atom->nlocal; i++) {
    const int t = atom->tag[i] - 1;
    EXPECT_DOUBLE_EQ(atom->radius[i], 0.5 * d[t]);
    EXPECT_DOUBLE_EQ(atom->rmass[i], rho[t] * MathConst::MY_PI * d[t] * d[t] * d[t] / 6.0);
    EXPECT_EQ(avec()->nentries(i), 0);
  }

  // set diameter/density, then spin: E_rot = sum 1/2 (2/5 m r^2) |w|^2
  commands({"set atom * diameter 0.4 density 3.0", "set atom * omega 1.0 -2.0 0.5",
            "compute erot all erotate/sphere", "velocity all set 0.1 0.2 -0.3",
            "fix move all nve/sphere", "timestep 0.01", "run 10 post no"});
  const double r = 0.2, m = 3.0 * 4.0 / 3.0 * MathConst::MY_PI * r * r * r;
  const double erot_expected = 3 * 0.5 * 0.4 * m * r * r * (1.0 + 4.0 + 0.25);
  Compute *erot = lmp->modify->compute[lmp->modify->find_compute("erot")];
  EXPECT_NEAR(erot->compute_scalar(), erot_expected, 1e-14 * erot_expected);

  // no forces or torques: fix nve/sphere keeps omega and moves x by v t (to round-off)
  for (int i = 0; i < atom->nlocal; i++) {
    EXPECT_EQ(atom->omega[i][0], 1.0);
    EXPECT_EQ(atom->omega[i][1], -2.0);
    EXPECT_EQ(atom->omega[i][2], 0.5);
    EXPECT_DOUBLE_EQ(atom->rmass[i], m);
  }
}

/* ----------------------------------------------------------------------
   atoms diffuse across sub-domain boundaries; their bond lists go with them
------------------------------------------------------------------------- */

TEST_F(AtomStyleMCA, BondListsFollowAtomsThroughMigration)
{
  make_lattice();
  fill_by_rule();
  ASSERT_EQ(mismatches_with_rule(), 0);
  const auto initial = owned_tags();

  // rms speed ~ 2.4 (T = 2, m ~ 0.4): ~ 1.2 box lengths in 1000 steps of 0.005
  command("run 1000 post no");
  EXPECT_EQ(lmp->atom->natoms, NATOMS);
  EXPECT_EQ(mismatches_with_rule(), 0);

  long long moved = 0;
  for (tagint t : owned_tags()) moved += initial.count(t) ? 0 : 1;
  moved = sum_all(moved);
  if (nprocs > 1) {
    EXPECT_GT(moved, NATOMS / 4) << "atoms must have changed rank for this test";
  }
}

/* ----------------------------------------------------------------------
   write_restart / read_restart: state identical, trajectory continues bit for bit
------------------------------------------------------------------------- */

TEST_F(AtomStyleMCA, BondListsSurviveRestartBitForBit)
{
  const std::string restart = scratch("restart");
  make_lattice("maxbond 12");
  fill_by_rule();
  command("run 300 post no");
  const Snapshot before = snapshot();
  command("write_restart " + restart);
  command("run 300 post no");
  const Snapshot continuous = snapshot();

  commands({"clear", "read_restart " + restart});
  ASSERT_NE(avec(), nullptr);
  EXPECT_EQ(avec()->maxbond(), 12);
  EXPECT_EQ(mismatches_with_rule(), 0);
  EXPECT_TRUE(snapshot() == before);
  commands({"neighbor 0.3 bin", "neigh_modify every 1 delay 0 check yes", "fix move all nve/sphere",
            "run 300 post no"});
  EXPECT_EQ(mismatches_with_rule(), 0);
  EXPECT_TRUE(snapshot() == continuous);
  MPI_Barrier(MPI_COMM_WORLD);
  if (me == 0) std::remove(restart.c_str());
}

/* ----------------------------------------------------------------------
   write_data / read_data: bond lists restored bit for bit from the text form
------------------------------------------------------------------------- */

TEST_F(AtomStyleMCA, BondListsSurviveDataFileBitForBit)
{
  const std::string data = scratch("data");
  make_lattice();
  fill_by_rule();
  command("run 300 post no");
  const Snapshot before = snapshot();
  command("write_data " + data);

  // header announces every entry: 6 per atom
  if (me == 0) {
    std::ifstream in(data);
    std::string line;
    bool found = false;
    while (std::getline(in, line))
      if (line.find("mca bonds") != std::string::npos) {
        EXPECT_EQ(line, std::to_string(6 * NATOMS) + " mca bonds");
        found = true;
      }
    EXPECT_TRUE(found);
  }

  // plain read_data: lammps-mca's read_data adds the fix MCA_BONDS keywords itself
  commands({"clear", "atom_style mca", "read_data " + data});
  EXPECT_EQ(lmp->atom->natoms, NATOMS);
  EXPECT_EQ(mismatches_with_rule(), 0);

  // x, v, omega, radius, image exact; rmass too: it goes through sphere's density column, and
  // atom_style mca writes the density whose product with the volume gives the mass back
  const Snapshot after = snapshot();
  for (size_t k = 0; k < before.values.size(); k++)
    EXPECT_EQ(after.values[k], before.values[k]) << "value " << k % Snapshot::NV;
  MPI_Barrier(MPI_COMM_WORLD);
  if (me == 0) std::remove(data.c_str());
}

/* ----------------------------------------------------------------------
   a full list refuses new entries instead of writing past its end
------------------------------------------------------------------------- */

TEST_F(AtomStyleMCA, FullBondListRefusesEntries)
{
  make_lattice("maxbond 4");
  AtomVecMCA *av = avec();
  ASSERT_EQ(av->maxbond(), 4);
  for (int i = 0; i < lmp->atom->nlocal; i++) {
    for (int m = 0; m < 4; m++) ASSERT_EQ(av->add_entry(i, 1000 + m, 1, 1.0), m);
    EXPECT_EQ(av->add_entry(i, 2000, 1, 1.0), -1);
    EXPECT_EQ(av->nentries(i), 4);
    EXPECT_EQ(av->find_entry(i, 1003), 3);
    EXPECT_EQ(av->find_entry(i, 2000), -1);
  }
  command("run 100 post no");    // migrations with full lists
  long long bad = 0;
  for (int i = 0; i < lmp->atom->nlocal; i++) {
    bad += av->nentries(i) != 4;
    for (int m = 0; m < av->nentries(i); m++) bad += av->entries(i)[m].partner != 1000 + m;
  }
  EXPECT_EQ(sum_all(bad), 0);
}
