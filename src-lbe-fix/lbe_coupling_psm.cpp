/* ----------------------------------------------------------------------
   lammps-mca: fix lbe_d3q19, couple psm (see lbe_coupling_psm.h)
------------------------------------------------------------------------- */

#include "lbe_coupling_psm.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_lbe_d3q19.h"
#include "mca_compat.h"
#include "neighbor.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

LbeCouplingPSM::LbeCouplingPSM(LAMMPS *lmp, FixLbeD3Q19 &fix, int subcells, bool buoyancy)
    : LbeCoupling(lmp, fix), subcells(subcells), buoyancy(buoyancy)
{
  if (double(fix.n[0]) * fix.n[1] * fix.n[2] > double(UINT32_MAX))
    error->one(FLERR,
               "fix lbe_d3q19 couple psm: rank {} holds {} x {} x {} nodes, more than 2^32 - 1; "
               "use more ranks",
               comm->me, fix.n[0], fix.n[1], fix.n[2]);
}

/* ----------------------------------------------------------------------
   an owned node's cell reaches dx/2 beyond its centre, which lies in the sub-domain: a sphere
   covering it is within R + dx/2 of the sub-domain in each dimension (LAMMPS's brick
   communication takes ghosts by the distance per dimension); atoms drift skin/2
------------------------------------------------------------------------- */

void LbeCouplingPSM::check_setup()
{
  if (!comm->ghost_velocity)
    error->all(FLERR,
               "fix lbe_d3q19 couple psm requires ghost velocities: use comm_modify vel yes");
  const double needed = max_group_radius() + 0.5 * fix.units.dx + 0.5 * neighbor->skin;
  if (comm->get_comm_cutoff() < needed)
    error->all(FLERR,
               "fix lbe_d3q19 couple psm: ghost cutoff {} is less than the largest radius + "
               "dx/2 + skin/2 = {}; use comm_modify cutoff {}",
               comm->get_comm_cutoff(), needed, needed);
}

/* ----------------------------------------------------------------------
   the covered cells of every automaton, grouped by node, and each covered node's weight and
   solid velocity; the hydrodynamic forces of this fluid step start from zero
------------------------------------------------------------------------- */

void LbeCouplingPSM::map(bool /*first*/)
{
  clear_hydro();
  const int nall = atom->nlocal + atom->nghost;
  covers_by_atom.clear();
  for (int i = 0; i < nall; i++)
    if (atom->mask[i] & fix.groupbit) cover_cells(i);
  group_covers_by_node();
  solid_nodes.clear();
  for (size_t m = 0; m < covers.size();) solid_nodes.push_back(solid_node(m));
  next_solid = 0;
}

// the owned cells automaton i covers, with the fraction of each inside it (sub-cell counts)
void LbeCouplingPSM::cover_cells(int i)
{
  const double dx = fix.units.dx;
  const double R = atom->radius[i] / dx;
  const double full = double(subcells) * subcells * subcells;
  int first[3], last[3];
  double centre[3];    // sphere centre in lattice units, node g at g + 1/2
  for (int d = 0; d < 3; d++) {
    // the cells [g, g + 1) that the sphere reaches
    centre[d] = (atom->x[i][d] - domain->boxlo[d]) / dx;
    first[d] = std::max(fix.lo[d], int(std::floor(centre[d] - R)));
    last[d] = std::min(fix.lo[d] + fix.n[d] - 1, int(std::ceil(centre[d] + R)) - 1);
    if (first[d] > last[d]) return;
  }
  sphere_counts.count(centre, R, subcells, first, last);
  for (int gz = first[2]; gz <= last[2]; gz++)
    for (int gy = first[1]; gy <= last[1]; gy++)
      for (int gx = first[0]; gx <= last[0]; gx++) {
        const int inside = sphere_counts.at(gx - first[0], gy - first[1], gz - first[2]);
        if (inside == 0) continue;
        const size_t node = fix.node_index(gx - fix.lo[0], gy - fix.lo[1], gz - fix.lo[2]);
        covers_by_atom.push_back({std::uint32_t(node), i, inside / full});
      }
}

// covers grouped by node, atoms in increasing index within a node (a stable counting sort), so
// the sums over a node's covers are in a fixed order
void LbeCouplingPSM::group_covers_by_node()
{
  const size_t nodes = fix.nodes();
  node_first_cover.assign(nodes + 1, 0);
  for (const Cover &cv : covers_by_atom) node_first_cover[cv.node + 1]++;
  for (size_t node = 0; node < nodes; node++) node_first_cover[node + 1] += node_first_cover[node];
  covers.resize(covers_by_atom.size());
  for (const Cover &cv : covers_by_atom) covers[node_first_cover[cv.node]++] = cv;
}

// the covered node whose covers start at covers[m]; m moves past them
LbeCouplingPSM::SolidNode LbeCouplingPSM::solid_node(size_t &m) const
{
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  const double to_lattice = fix.units.velocity_to_lattice();
  SolidNode s{covers[m].node, int(m), 0, 0.0, 0.0, {0.0, 0.0, 0.0}};
  double xnode[3];
  fix.node_position(s.node, xnode);
  for (; m < covers.size() && covers[m].node == s.node; m++, s.count++) {
    const Cover &cv = covers[m];
    const double *X = x[cv.atom], *w = omega[cv.atom];
    const double r[3] = {xnode[0] - X[0], xnode[1] - X[1], xnode[2] - X[2]};
    // rigid-body velocity of the automaton at the node: v + w x r
    const double vs[3] = {v[cv.atom][0] + w[1] * r[2] - w[2] * r[1],
                          v[cv.atom][1] + w[2] * r[0] - w[0] * r[2],
                          v[cv.atom][2] + w[0] * r[1] - w[1] * r[0]};
    for (int d = 0; d < 3; d++) s.us[d] += cv.eps * vs[d] * to_lattice;
    s.eps_sum += cv.eps;
  }
  for (double &u : s.us) u /= s.eps_sum;
  s.B = D3Q19::psm_weight(std::min(s.eps_sum, 1.0), fix.tau);
  return s;
}

/* ----------------------------------------------------------------------
   after the fluid collision of a row: the PSM correction of its covered nodes, and the
   reaction on the covering automata (force from lattice momentum per fluid step).  With
   buoyancy the covered share of the node's body force rho a is the reaction of the automata's
   buoyancy: they get -min(eps, 1) rho a (Archimedes, summed over the cells an automaton covers)
------------------------------------------------------------------------- */

void LbeCouplingPSM::finish_row(const D3Q19::Row &row, D3Q19::Relaxation relax, size_t node0)
{
  const double force_scale = fix.units.force_from_lattice();
  double accel[3];
  for (int d = 0; d < 3; d++)
    accel[d] = fix.units.acceleration_to_lattice(fix.body_acceleration()[d]);
  const double lift = buoyancy ? 1.0 : 0.0;
  for (; next_solid < solid_nodes.size() && solid_nodes[next_solid].node < node0 + size_t(row.nx);
       next_solid++) {
    const SolidNode &s = solid_nodes[next_solid];
    const int i = int(s.node - node0);
    // the correction drives j / rho to u_s - a/2: the fluid's physical velocity
    // u* = (j + F/2) / rho then equals the solid's (EDM forcing)
    const double target[3] = {s.us[0] - 0.5 * accel[0], s.us[1] - 0.5 * accel[1],
                              s.us[2] - 0.5 * accel[2]};
    double to_fluid[3];
    D3Q19::psm_correct(row.fin, row.fout, i, relax, s.B, target, to_fluid);
    // the automata get -to_fluid, and with buoyancy -min(eps, 1) rho a
    const double solid_weight = lift * std::min(s.eps_sum, 1.0) * row.rho[i];
    const double to_solid[3] = {-to_fluid[0] - solid_weight * accel[0],
                                -to_fluid[1] - solid_weight * accel[1],
                                -to_fluid[2] - solid_weight * accel[2]};
    add_to_covers(s, to_solid, force_scale);
  }
}

// the lattice momentum per fluid step the covers of node s receive, shared by their eps, as
// force and torque about each automaton's centre
void LbeCouplingPSM::add_to_covers(const SolidNode &s, const double *momentum, double force_scale)
{
  double **x = atom->x;
  double xnode[3];
  fix.node_position(s.node, xnode);
  for (int m = s.first; m < s.first + s.count; m++) {
    const Cover &cv = covers[m];
    const double share = force_scale * cv.eps / s.eps_sum;
    const double F[3] = {share * momentum[0], share * momentum[1], share * momentum[2]};
    const double *X = x[cv.atom];
    const double r[3] = {xnode[0] - X[0], xnode[1] - X[1], xnode[2] - X[2]};
    double *h = fix.hydro[cv.atom];
    for (int d = 0; d < 3; d++) h[d] += F[d];
    h[3] += r[1] * F[2] - r[2] * F[1];
    h[4] += r[2] * F[0] - r[0] * F[2];
    h[5] += r[0] * F[1] - r[1] * F[0];
  }
}

/* ---------------------------------------------------------------------- */

void LbeCouplingPSM::forces()
{
  MCACompat::reverse_comm_fix(comm, &fix);
}

/* ---------------------------------------------------------------------- */

double LbeCouplingPSM::memory_usage() const
{
  return double(covers.capacity() + covers_by_atom.capacity()) * sizeof(Cover) +
         double(node_first_cover.capacity()) * sizeof(size_t) +
         double(solid_nodes.capacity()) * sizeof(SolidNode);
}
