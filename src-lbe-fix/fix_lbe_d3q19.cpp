/* ----------------------------------------------------------------------
   lammps-mca: D3Q19 lattice Boltzmann pore fluid (fix lbe_d3q19)

   Split scheme per fluid step (doc/lbe_theory.rst):
     streaming in place in one population array (AA pattern: pull-push steps, with a halo
     exchange before and after, alternate with in-place steps), halfway bounce-back at wall
     faces, then at every node
     BGK (or TRT) collision towards N^eq(rho, u), u from the streamed populations, and
     exact-difference forcing dN = N^eq(rho, u + F/rho) - N^eq(rho, u) (Kupershtokh 2004);
     the reported velocity is the half-step u* = (sum c N + F/2) / rho.
   Lattice units inside (dx = dt_fluid = 1, density in units of rho0; LbeUnits converts).
   The coupling to the automata (couple psm|drag) is an LbeCoupling; this file drives it.
   Restart and VTK output: fix_lbe_d3q19_output.cpp.
------------------------------------------------------------------------- */

#include "fix_lbe_d3q19.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "mca_input.h"
#include "input.h"
#include "lbe_coupling_drag.h"
#include "lbe_coupling_psm.h"
#include "mca_compat.h"
#include "memory.h"
#include "modify.h"
#include "update.h"
#include "utils.h"
#include "variable.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using D3Q19::Q;

namespace {
// the row kernel and the row sums of the global vector, compiled for the vector units of the
// running CPU (AVX-512, AVX2, or the baseline of the build), chosen once at load time
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((flatten, target_clones("default", "arch=x86-64-v3", "arch=x86-64-v4")))
#endif
void collide_row_for_cpu(const D3Q19::Row &row, const double *accel, double force_scale,
                         D3Q19::Relaxation r, double *partial, double &umax2)
{
  D3Q19::collide_row(row, accel, force_scale, r);
  D3Q19::row_totals(row.nx, row.rho, row.ustar, partial, umax2);
}

const char *face_names[6] = {"xlo", "xhi", "ylo", "yhi", "zlo", "zhi"};
constexpr double TRT_MAGIC = 3.0 / 16.0;
}    // namespace

/* ---------------------------------------------------------------------- */

FixLbeD3Q19::FixLbeD3Q19(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg), tau(0.0)
{
  if (domain->triclinic) error->all(FLERR, "fix lbe_d3q19 requires an orthogonal box");
  nevery = 1;
  wall.fill(0);
  for (auto &u : wall_u) u.fill(0.0);
  parse_arguments(narg, arg);
  check_arguments();

  vector_flag = 1;
  size_vector = 9;
  global_freq = nevery;
  extvector = 0;
  restart_global = 1;
  std::fill(totals, totals + 9, 0.0);

  // the fluid step is fixed when the fix is defined: populations carry lattice velocities
  units.rho0 = rho0;
  units.dt = nevery * update->dt;
  tau = units.relaxation_time(nu);
  if (tau <= 0.5)
    error->all(FLERR, "fix lbe_d3q19: tau = 1/2 + 3 nu nevery dt / dx^2 = {} must be > 1/2", tau);
  setup_lattice();
  if (couple_mode != "none") create_coupling();
  initialize([this](const double *, double &rho, double *u) {
    rho = rho0;
    u[0] = u[1] = u[2] = 0.0;
  });
}

/* ---------------------------------------------------------------------- */

FixLbeD3Q19::~FixLbeD3Q19()
{
  if (coupling) {
    atom->delete_callback(id, Atom::GROW);
    atom->delete_callback(id, Atom::RESTART);
  }
  memory->destroy(hydro);
}

int FixLbeD3Q19::setmask()
{
  return POST_FORCE | END_OF_STEP;
}

/* ----------------------------------------------------------------------
   fix ID group lbe_d3q19 keyword value ... (doc/fix_lbe_d3q19.rst)
------------------------------------------------------------------------- */

void FixLbeD3Q19::parse_arguments(int narg, char **arg)
{
  int iarg = 3;
  while (iarg < narg) {
    int used = parse_fluid_keyword(iarg, narg, arg);
    if (!used) used = parse_wall_keyword(iarg, narg, arg);
    if (!used) used = parse_coupling_keyword(iarg, narg, arg);
    if (!used) used = parse_output_keyword(iarg, narg, arg);
    if (!used)
      error->all(
          FLERR,
          "fix lbe_d3q19: unknown keyword '{}' (allowed: dx rho nu nevery force wall "
          "collision mach_max guard couple subcells pressure displace implicit drag_viscosity vtk)",
          arg[iarg]);
    iarg += used;
  }
}

// a numeric value of keyword arg[iarg]: arg[iarg + k]
static double keyword_value(LAMMPS *lmp, int iarg, int k, int narg, char **arg)
{
  if (iarg + k >= narg)
    lmp->error->all(FLERR, "fix lbe_d3q19: keyword {} needs {} value(s)", arg[iarg], k);
  return MCAInput::finite_number(FLERR, fmt::format("fix lbe_d3q19: {}", arg[iarg]), arg[iarg + k],
                                 lmp);
}

// one of two words as the value of keyword arg[iarg]: 0 for first, 1 for second
static int keyword_choice(LAMMPS *lmp, int iarg, int narg, char **arg, const char *first,
                          const char *second)
{
  if (iarg + 1 >= narg)
    lmp->error->all(FLERR, "fix lbe_d3q19: keyword {} needs {} or {}", arg[iarg], first, second);
  if (strcmp(arg[iarg + 1], first) == 0) return 0;
  if (strcmp(arg[iarg + 1], second) != 0)
    lmp->error->all(FLERR, "fix lbe_d3q19: {} must be {} or {}, got {}", arg[iarg], first, second,
                    arg[iarg + 1]);
  return 1;
}

// yes/no value of keyword arg[iarg]
static int keyword_yes_no(LAMMPS *lmp, int iarg, int narg, char **arg)
{
  return 1 - keyword_choice(lmp, iarg, narg, arg, "yes", "no");
}

// dx rho nu nevery force collision mach_max guard
int FixLbeD3Q19::parse_fluid_keyword(int iarg, int narg, char **arg)
{
  const std::string kw = arg[iarg];
  if (kw == "dx" || kw == "rho" || kw == "nu") {
    const double v = keyword_value(lmp, iarg, 1, narg, arg);
    if (!(v > 0.0)) error->all(FLERR, "fix lbe_d3q19: {} must be > 0, got {}", kw, arg[iarg + 1]);
    (kw == "dx" ? units.dx : kw == "rho" ? rho0 : nu) = v;
    return 2;
  }
  if (kw == "nevery") {
    if (iarg + 1 >= narg) error->all(FLERR, "fix lbe_d3q19: keyword nevery needs a value");
    nevery = MCAInput::integer(FLERR, "fix lbe_d3q19: nevery", arg[iarg + 1], lmp);
    if (nevery < 1) error->all(FLERR, "fix lbe_d3q19: nevery must be >= 1, got {}", nevery);
    return 2;
  }
  if (kw == "force") {
    // each component a number or v_name: an equal-style variable, evaluated every fluid step
    for (int d = 0; d < 3; d++) {
      if (iarg + 1 + d < narg && utils::strmatch(arg[iarg + 1 + d], "^v_"))
        body_var[d] = arg[iarg + 1 + d] + 2;
      else
        body_accel[d] = keyword_value(lmp, iarg, d + 1, narg, arg);
    }
    return 4;
  }
  if (kw == "mach_max") {
    mach_max = keyword_value(lmp, iarg, 1, narg, arg);
    if (!(mach_max > 0.0) || !std::isfinite(mach_max))
      error->all(FLERR, "fix lbe_d3q19: mach_max must be a finite number > 0, got {}",
                 arg[iarg + 1]);
    return 2;
  }
  if (kw == "guard") {
    guard_warn = keyword_choice(lmp, iarg, narg, arg, "error", "warn");
    return 2;
  }
  if (kw == "collision") {
    collision_trt = keyword_choice(lmp, iarg, narg, arg, "bgk", "trt");
    return 2;
  }
  return 0;
}

// wall FACE [velocity vx vy vz]
int FixLbeD3Q19::parse_wall_keyword(int iarg, int narg, char **arg)
{
  if (strcmp(arg[iarg], "wall") != 0) return 0;
  if (iarg + 1 >= narg) error->all(FLERR, "fix lbe_d3q19: keyword wall needs a face");
  int face = -1;
  for (int k = 0; k < 6; k++)
    if (strcmp(arg[iarg + 1], face_names[k]) == 0) face = k;
  if (face < 0)
    error->all(FLERR, "fix lbe_d3q19: wall face must be xlo xhi ylo yhi zlo or zhi, got {}",
               arg[iarg + 1]);
  if (domain->periodicity[face / 2])
    error->all(FLERR, "fix lbe_d3q19: wall {} is on a periodic dimension (use boundary f or s)",
               face_names[face]);
  wall[face] = 1;
  if (iarg + 2 >= narg || strcmp(arg[iarg + 2], "velocity") != 0) return 2;
  for (int d = 0; d < 3; d++) wall_u[face][d] = keyword_value(lmp, iarg + 2, d + 1, narg, arg);
  if (wall_u[face][face / 2] != 0.0)
    error->all(FLERR, "fix lbe_d3q19: wall {} may only move tangentially", face_names[face]);
  return 6;
}

// couple none|psm|drag, pressure (psm, drag), subcells (psm), displace, implicit and
// drag_viscosity (drag)
int FixLbeD3Q19::parse_coupling_keyword(int iarg, int narg, char **arg)
{
  const std::string kw = arg[iarg];
  if (kw == "couple") {
    if (iarg + 1 >= narg)
      error->all(FLERR, "fix lbe_d3q19: keyword couple needs none, psm or drag");
    couple_mode = arg[iarg + 1];
    if (couple_mode != "none" && couple_mode != "psm" && couple_mode != "drag")
      error->all(FLERR, "fix lbe_d3q19: couple must be none, psm or drag, got {}", arg[iarg + 1]);
    return 2;
  }
  if (kw == "pressure") {
    couple_pressure = keyword_yes_no(lmp, iarg, narg, arg);
    pressure_given = true;
    return 2;
  }
  if (kw == "displace" || kw == "implicit") {
    (kw == "displace" ? drag_displace : drag_implicit) = keyword_yes_no(lmp, iarg, narg, arg);
    drag_only_keyword = kw;
    return 2;
  }
  if (kw == "drag_viscosity") {
    if (iarg + 1 >= narg) error->all(FLERR, "fix lbe_d3q19: keyword drag_viscosity needs a value");
    drag_viscosity =
        MCAInput::finite_number(FLERR, "fix lbe_d3q19: drag_viscosity", arg[iarg + 1], lmp);
    if (drag_viscosity <= 0.0)
      error->all(FLERR, "fix lbe_d3q19: drag_viscosity must be > 0, got {}", arg[iarg + 1]);
    drag_only_keyword = kw;
    return 2;
  }
  if (kw == "subcells") {
    if (iarg + 1 >= narg) error->all(FLERR, "fix lbe_d3q19: keyword subcells needs a value");
    psm_subcells = MCAInput::integer(FLERR, "fix lbe_d3q19: subcells", arg[iarg + 1], lmp);
    if (psm_subcells < 1 || psm_subcells > 32)
      error->all(FLERR, "fix lbe_d3q19: subcells must be between 1 and 32, got {}", psm_subcells);
    psm_only_keyword = "subcells";
    return 2;
  }
  return 0;
}

// vtk N PREFIX
int FixLbeD3Q19::parse_output_keyword(int iarg, int narg, char **arg)
{
  if (strcmp(arg[iarg], "vtk") != 0) return 0;
  if (iarg + 2 >= narg) error->all(FLERR, "fix lbe_d3q19: keyword vtk needs N and PREFIX");
  vtk_every = MCAInput::integer(FLERR, "fix lbe_d3q19: vtk N", arg[iarg + 1], lmp);
  if (vtk_every < 1) error->all(FLERR, "fix lbe_d3q19: vtk N must be >= 1, got {}", vtk_every);
  vtk_prefix = arg[iarg + 2];
  return 3;
}

// required keywords and combinations
void FixLbeD3Q19::check_arguments()
{
  if (units.dx == 0.0 || rho0 == 0.0 || nu == 0.0)
    error->all(FLERR, "fix lbe_d3q19: dx, rho and nu are required");
  // TRT puts the solid's surface where it is at any tau, to within a few % of drag (doc)
  if (collision_trt < 0) collision_trt = couple_mode == "psm" ? 1 : 0;
  if (!drag_only_keyword.empty() && couple_mode != "drag")
    error->all(FLERR, "fix lbe_d3q19: keyword {} applies to couple drag only ({})",
               drag_only_keyword,
               drag_only_keyword == "implicit" ? "the drag exchange of unresolved automata"
               : drag_only_keyword == "drag_viscosity"
                   ? "the drag law of unresolved automata"
                   : "couple psm moves the fluid out of the cells the automata enter");
  if (pressure_given && couple_mode == "none")
    error->all(FLERR, "fix lbe_d3q19: keyword pressure applies to couple psm or drag only (the "
                      "fluid's pressure on the automata)");
  if (!psm_only_keyword.empty() && couple_mode != "psm")
    error->all(FLERR,
               "fix lbe_d3q19: keyword {} applies to couple psm only (the sub-cells of the solid "
               "fraction of resolved automata)",
               psm_only_keyword);
  for (int d = 0; d < 3; d++)
    if (!domain->periodicity[d] && !(wall[2 * d] && wall[2 * d + 1]))
      error->all(FLERR, "fix lbe_d3q19: dimension {} is not periodic: name walls {} and {}",
                 "xyz"[d], face_names[2 * d], face_names[2 * d + 1]);
  if (couple_mode != "none" && (!atom->radius_flag || !atom->omega_flag || !atom->torque_flag))
    error->all(FLERR,
               "fix lbe_d3q19 couple {} requires atoms with radius, omega and torque "
               "(atom_style mca or sphere)",
               couple_mode);
}

/* ----------------------------------------------------------------------
   the coupling to the automata of the group, and the per-atom force array it fills
------------------------------------------------------------------------- */

void FixLbeD3Q19::create_coupling()
{
  if (couple_mode == "psm")
    coupling = std::make_unique<LbeCouplingPSM>(lmp, *this, psm_subcells, couple_pressure);
  else
    coupling = std::make_unique<LbeCouplingDrag>(lmp, *this, couple_pressure, drag_displace,
                                                 drag_implicit, drag_viscosity);
  peratom_flag = 1;
  size_peratom_cols = HYDRO_COLS;
  peratom_freq = 1;
  comm_reverse = std::max(6, coupling->comm_reverse_size());
  comm_forward = coupling->comm_forward_size();
  restart_peratom = 1;
  maxexchange = HYDRO_COLS;
  create_attribute = 1;
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
}

/* ----------------------------------------------------------------------
   nodes per dimension; this rank owns the nodes whose centres lie in its sub-domain
------------------------------------------------------------------------- */

void FixLbeD3Q19::setup_lattice()
{
  if (comm->layout == Comm::LAYOUT_TILED)
    error->all(FLERR, "fix lbe_d3q19 requires comm_style brick (not tiled)");
  const double dx = units.dx;
  for (int d = 0; d < 3; d++) {
    const double cells = domain->prd[d] / dx;
    global_cells[d] = int(std::lround(cells));
    if (global_cells[d] < 1 || std::fabs(cells - global_cells[d]) > 1e-8 * cells)
      error->all(FLERR,
                 "fix lbe_d3q19: box length {} in {} is not an integer number of dx = {} "
                 "(got {} cells)",
                 domain->prd[d], "xyz"[d], dx, cells);
    auto first_node = [&](double bound) {
      return int(std::ceil((bound - domain->boxlo[d]) / dx - 0.5 - 1e-9));
    };
    lo[d] = first_node(domain->sublo[d]);
    const int hi =
        (comm->myloc[d] == comm->procgrid[d] - 1) ? global_cells[d] : first_node(domain->subhi[d]);
    n[d] = hi - lo[d];
    if (n[d] < 1)
      error->one(FLERR,
                 "fix lbe_d3q19: sub-domain of rank {} holds no fluid node in {}; use "
                 "fewer ranks in that dimension",
                 comm->me, "xyz"[d]);
    sublo_seen[d] = domain->sublo[d];
    subhi_seen[d] = domain->subhi[d];
  }
  // rows start on a cache line, whole lines; the halo node i = -1 of a row is the last slot of
  // the row before, i = nx follows the row
  stride[0] = 1;
  stride[1] = D3Q19::LINE * ((n[0] + 2 + D3Q19::LINE - 1) / D3Q19::LINE);
  stride[2] = stride[1] * (n[1] + 2);
  ncell = D3Q19::LINE + stride[2] * (n[2] + 2);
  f.assign(size_t(Q) * ncell, 0.0);
  streamed = 0;
  fold_x = domain->periodicity[0] && comm->procgrid[0] == 1;
  const size_t nodes = size_t(n[0]) * n[1] * n[2];
  rho_node.assign(nodes, 1.0);
  u_node.assign(3 * nodes, 0.0);
}

/* ---------------------------------------------------------------------- */

void FixLbeD3Q19::initialize(const std::function<void(const double *, double &, double *)> &field)
{
  const double to_lattice = units.velocity_to_lattice();
  for (int k = 0; k < n[2]; k++)
    for (int j = 0; j < n[1]; j++)
      for (int i = 0; i < n[0]; i++) {
        const size_t node = node_index(i, j, k);
        double x[3];
        node_position(node, x);
        double rho = rho0, u[3] = {0.0, 0.0, 0.0};
        field(x, rho, u);
        const double rho_lat = rho / rho0;
        double u_lat[3];
        for (int d = 0; d < 3; d++) u_lat[d] = u[d] * to_lattice;
        // as the post-collision populations of a fluid step (streamed = 0)
        const int c = cell(i, j, k);
        for (int q = 0; q < Q; q++)
          f[size_t(D3Q19::opposite(q)) * ncell + c] = D3Q19::equilibrium(q, rho_lat, u_lat);
        rho_node[node] = rho_lat;
        for (int d = 0; d < 3; d++) u_node[d * rho_node.size() + node] = u_lat[d];
      }
  set_local_state();
}

// the populations were set as those after an in-place step (initial field, restart): the next
// step is a pull-push step, and with fold_x its x halo is filled here, as an in-place step
// fills it
void FixLbeD3Q19::set_local_state()
{
  streamed = 0;
  if (!fold_x) return;
  for (int k = 0; k < n[2]; k++)
    for (int j = 0; j < n[1]; j++) fill_x_halo(j, k);
}

// centre of owned node `node` (physical coordinates)
void FixLbeD3Q19::node_position(size_t node, double *x) const
{
  const size_t idx[3] = {node % n[0], (node / n[0]) % n[1], node / (size_t(n[0]) * n[1])};
  for (int d = 0; d < 3; d++) x[d] = domain->boxlo[d] + (lo[d] + double(idx[d]) + 0.5) * units.dx;
}

bool FixLbeD3Q19::has_walls() const
{
  return std::any_of(wall.begin(), wall.end(), [](int w) { return w != 0; });
}

/* ---------------------------------------------------------------------- */

void FixLbeD3Q19::init()
{
  for (int d = 0; d < 3; d++) {
    if (body_var[d].empty()) continue;
    body_ivar[d] = input->variable->find(body_var[d].c_str());
    if (body_ivar[d] < 0)
      error->all(FLERR, "fix lbe_d3q19: variable {} for force {} does not exist", body_var[d],
                 "xyz"[d]);
    if (!input->variable->equalstyle(body_ivar[d]))
      error->all(FLERR, "fix lbe_d3q19: variable {} for force {} is not equal-style", body_var[d],
                 "xyz"[d]);
  }
  if (std::fabs(nevery * update->dt - units.dt) > 1e-12 * units.dt)
    error->all(FLERR,
               "fix lbe_d3q19: timestep changed since the fix was defined (fluid step {} "
               "!= nevery * dt = {}); define the fix after the timestep command",
               units.dt, nevery * update->dt);
  for (int d = 0; d < 3; d++)
    if (domain->sublo[d] != sublo_seen[d] || domain->subhi[d] != subhi_seen[d])
      error->all(FLERR, "fix lbe_d3q19: the box or its decomposition changed (fix balance, "
                        "change_box, processors); not supported");
  if (comm->layout == Comm::LAYOUT_TILED)
    error->all(FLERR, "fix lbe_d3q19 requires comm_style brick (not tiled)");
  if (comm->me == 0) {
    utils::logmesg(lmp,
                   "fix lbe_d3q19: {} x {} x {} nodes, dx = {}, fluid step = {}, tau = {:.6g} "
                   "({})\n",
                   global_cells[0], global_cells[1], global_cells[2], units.dx, units.dt, tau,
                   collision_trt ? "TRT, Lambda = 3/16" : "BGK");
    if (tau < 0.51)
      error->warning(FLERR, "fix lbe_d3q19: tau = {:.6g} is close to 1/2: expect instability", tau);
  }
}

/* ----------------------------------------------------------------------
   at every fluid step: the lattice belongs to the box and sub-domains it was laid out on;
   shrink-wrapped boundaries (s, m), fix deform or fix balance change them during a run
------------------------------------------------------------------------- */

void FixLbeD3Q19::check_box()
{
  int changed = 0, changed_any = 0;
  for (int d = 0; d < 3; d++)
    if (domain->sublo[d] != sublo_seen[d] || domain->subhi[d] != subhi_seen[d]) changed = 1;
  MPI_Allreduce(&changed, &changed_any, 1, MPI_INT, MPI_MAX, world);
  if (!changed_any || box_warned) return;
  const std::string message = fmt::format(
      "fix lbe_d3q19: the box or its decomposition changed during the run (step {}; box now "
      "{} {} {} to {} {} {}): the lattice keeps the box it was laid out on.  Shrink-wrapped "
      "boundaries (s, m), fix deform and fix balance change the box or the sub-domains; use "
      "boundary p or f on the fluid's box",
      update->ntimestep, domain->boxlo[0], domain->boxlo[1], domain->boxlo[2], domain->boxhi[0],
      domain->boxhi[1], domain->boxhi[2]);
  if (!guard_warn) error->all(FLERR, message);
  if (comm->me == 0) error->warning(FLERR, "{} (guard warn: the run goes on)", message);
  box_warned = 1;
}

/* ---------------------------------------------------------------------- */

void FixLbeD3Q19::setup(int /*vflag*/)
{
  time_fluid = time_coupling = 0.0;
  mach_warned = guard_warned = box_warned = 0;
  fluid_steps_at_setup = fluid_steps;
  vtk_due = 0;
  if (coupling) coupling->check_setup();    // here: the neighbor cutoffs are set after init()
  update_totals();
  if (coupling) apply_hydro();
}

/* ---------------------------------------------------------------------- */

// the fluid step uses the positions and (half-step) velocities of this step, the same for
// owned and ghost automata; its hydrodynamic forces act from this step on
void FixLbeD3Q19::post_force(int /*vflag*/)
{
  if (update->ntimestep % nevery == 0) step();
  if (coupling) apply_hydro();
}

// the hydrodynamic force and torque of the last fluid step on the owned automata of the group
void FixLbeD3Q19::apply_hydro()
{
  double **f = atom->f, **torque = atom->torque;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    for (int d = 0; d < 3; d++) {
      f[i][d] += hydro[i][d];
      torque[i][d] += hydro[i][3 + d];
    }
  }
}

// body acceleration components given as equal-style variables, at this fluid step
void FixLbeD3Q19::evaluate_body_force()
{
  if (body_ivar[0] < 0 && body_ivar[1] < 0 && body_ivar[2] < 0) return;
  modify->clearstep_compute();
  for (int d = 0; d < 3; d++)
    if (body_ivar[d] >= 0) body_accel[d] = input->variable->compute_equal(body_ivar[d]);
  modify->addstep_compute(update->ntimestep + nevery);
}

/* ----------------------------------------------------------------------
   one fluid step: the coupling maps the automata, the halo is filled, every row is streamed
   and collided, the coupling turns the momentum exchanged into forces on the automata
------------------------------------------------------------------------- */

void FixLbeD3Q19::step()
{
  check_box();
  const double t0 = MPI_Wtime();
  evaluate_body_force();
  if (coupling) coupling->map(fluid_steps == fluid_steps_at_setup);
  const double t1 = MPI_Wtime();
  // a pull-push step reads its neighbours' populations and writes into them: the halo is
  // filled before and sent back to its owners after; an in-place step touches its nodes only
  const bool pull_push = !streamed;
  if (pull_push) exchange_halo(false, fold_x);
  stream_collide();    // also sums the global vector, and the hydrodynamic forces
  if (pull_push) {
    exchange_halo(true, fold_x);
    store_wall_pushes();
  }
  const double t2 = MPI_Wtime();
  if (coupling) {
    coupling->forces();
    sum_hydro_force();
  }
  time_fluid += t2 - t1;
  time_coupling += (t1 - t0) + (MPI_Wtime() - t2);
  fluid_steps++;
  if (vtk_every && fluid_steps % vtk_every == 0) vtk_due = 1;
  check_fluid();
}

// VTK output of a fluid step at the end of its MD step: the automata's velocities then are those
// of the step's end, as dumps and thermo output see them
void FixLbeD3Q19::end_of_step()
{
  if (!vtk_due) return;
  vtk_due = 0;
  write_vtk();
}

/* ----------------------------------------------------------------------
   the global vector is summed over all ranks every fluid step: a NaN anywhere reaches the mass
   or momentum, and every rank sees the same numbers (error->all is collective)
------------------------------------------------------------------------- */

void FixLbeD3Q19::check_fluid()
{
  const double mach = totals[5];
  bool finite = std::isfinite(mach);
  for (int k = 0; k < 5; k++) finite = finite && std::isfinite(totals[k]);
  if (!finite || mach > mach_max) {
    const std::string what =
        finite ? fmt::format("the lattice Mach number {:.3g} exceeds mach_max {:g}", mach, mach_max)
               : fmt::format("the fluid is no longer finite (mass {}, momentum {} {} {})",
                             totals[0], totals[1], totals[2], totals[3]);
    const std::string message = fmt::format(
        "fix lbe_d3q19: {} at step {}: the fluid is unstable; check tau = {:.6g} (stable well "
        "above 1/2), the body force, the fluid step and the speeds of the automata",
        what, update->ntimestep, tau);
    if (!guard_warn) error->all(FLERR, message);
    if (!guard_warned && comm->me == 0)
      error->warning(FLERR, "{} (guard warn: the run goes on; warned once per run)", message);
    guard_warned = 1;
    return;
  }
  if (mach > 0.1 * std::sqrt(3.0) && !mach_warned) {
    if (comm->me == 0)
      error->warning(FLERR,
                     "fix lbe_d3q19: lattice Mach number {:.3g} (u dt/dx = {:.3g} > 0.1; warned "
                     "once per run)",
                     mach, mach / std::sqrt(3.0));
    mach_warned = 1;
  }
}

// global vector 7-9: the hydrodynamic force on all automata of the group
void FixLbeD3Q19::sum_hydro_force()
{
  double local[3] = {0.0, 0.0, 0.0};
  for (int i = 0; i < atom->nlocal; i++)
    for (int d = 0; d < 3; d++) local[d] += hydro[i][d];
  MPI_Allreduce(local, &totals[6], 3, MPI_DOUBLE, MPI_SUM, world);
}

/* ----------------------------------------------------------------------
   cost split of the run: fluid step (halo exchange, stream-collide incl. the PSM node
   corrections and the implicit drag) and coupling (mapping the automata, their forces and
   the per-atom communication), slowest rank
------------------------------------------------------------------------- */

void FixLbeD3Q19::post_run()
{
  const double mine[2] = {time_fluid, time_coupling};
  double slowest[2];
  MPI_Allreduce(mine, slowest, 2, MPI_DOUBLE, MPI_MAX, world);
  if (comm->me == 0)
    utils::logmesg(lmp, "fix lbe_d3q19: {} fluid steps, fluid {:.4g} s, coupling {:.4g} s\n",
                   fluid_steps - fluid_steps_at_setup, slowest[0], slowest[1]);
}

/* ----------------------------------------------------------------------
   the one-node halo.  Forward (before a pull-push step): the halo receives the populations
   its nodes send into this rank's nodes, from the neighbouring ranks (or this rank, if
   periodic and alone in a dimension): x planes first, then y planes including the x halo,
   then z planes including both, so that edge populations arrive.  Reverse (after it): the
   populations this rank's nodes pushed into the halo go to the nodes they belong to, z planes
   first (including the x and y halos), then y (including the x halo), then x.  Either way 5 of
   the 19 populations cross each face.
------------------------------------------------------------------------- */

void FixLbeD3Q19::exchange_halo(bool reverse, bool skip_x)
{
  std::vector<double> &send = halo_send, &recv = halo_recv;    // kept: no page faults per step
  for (int pass = 0; pass < 3; pass++) {
    const int d = reverse ? 2 - pass : pass;
    if (d == 0 && skip_x) continue;    // copied in the row loop (fill_x_halo, return_x_halo)
    int range_lo[3], range_hi[3];      // ranges of the other two dimensions, halos included below d
    for (int e = 0; e < 3; e++) {
      range_lo[e] = (e < d) ? -1 : 0;
      range_hi[e] = (e < d) ? n[e] : n[e] - 1;
    }
    const bool at_lo = comm->myloc[d] == 0, at_hi = comm->myloc[d] == comm->procgrid[d] - 1;
    const bool periodic = domain->periodicity[d];
    for (int dir = 0; dir < 2; dir++) {
      // dir 0: a plane goes up to the neighbour above, dir 1: down.  Forward: the last plane
      // into the receiver's lower halo (dir 0), populations stored in the slots of c_d = -1
      // (the opposite slot of those heading up); reverse: the upper halo plane, populations
      // pushed up (c_d = +1), into the receiver's first plane
      const int up = dir == 0 ? 1 : -1;
      const int send_plane = reverse ? (up > 0 ? n[d] : -1) : (up > 0 ? n[d] - 1 : 0);
      const int recv_plane = reverse ? (up > 0 ? 0 : n[d] - 1) : (up > 0 ? -1 : n[d]);
      const int slot_c = reverse ? up : -up;
      const int to = (up > 0 ? (at_hi && !periodic) : (at_lo && !periodic))
                         ? MPI_PROC_NULL
                         : comm->procneigh[d][up > 0 ? 1 : 0];
      const int from = (up > 0 ? (at_lo && !periodic) : (at_hi && !periodic))
                           ? MPI_PROC_NULL
                           : comm->procneigh[d][up > 0 ? 0 : 1];
      if (to == MPI_PROC_NULL && from == MPI_PROC_NULL) continue;    // walls on both sides
      int crossing[Q], ncrossing = 0;
      for (int q = 0; q < Q; q++)
        if (D3Q19::c[q][d] == slot_c) crossing[ncrossing++] = q;
      auto for_plane = [&](int plane, auto &&visit) {
        int idx[3];
        const int e1 = d == 0 ? 1 : 0, e2 = d == 2 ? 1 : 2;    // inner: the smaller stride
        idx[d] = plane;
        for (int m = 0; m < ncrossing; m++) {
          double *fq = &f[size_t(crossing[m]) * ncell];
          for (idx[e2] = range_lo[e2]; idx[e2] <= range_hi[e2]; idx[e2]++)
            for (idx[e1] = range_lo[e1]; idx[e1] <= range_hi[e1]; idx[e1]++)
              visit(fq[cell(idx[0], idx[1], idx[2])]);
        }
      };
      if (periodic && comm->procgrid[d] == 1) {
        // this rank is its own neighbour: copy the plane directly
        const long shift = long(recv_plane - send_plane) * stride[d];
        for_plane(send_plane, [&](double &value) { (&value)[shift] = value; });
        continue;
      }
      send.clear();
      for_plane(send_plane, [&](double &value) { send.push_back(value); });
      recv.assign(send.size(), 0.0);
      MPI_Sendrecv(send.data(), int(send.size()), MPI_DOUBLE, to, 0, recv.data(), int(recv.size()),
                   MPI_DOUBLE, from, 0, world, MPI_STATUS_IGNORE);
      if (from == MPI_PROC_NULL) continue;
      size_t m = 0;
      for_plane(recv_plane, [&](double &value) { value = recv[m++]; });
    }
  }
}

/* ----------------------------------------------------------------------
   One fluid step, streaming in place in the single population array (AA pattern, Bailey et al.
   2009), alternating two kinds of step that each read and write the same 19 values per node:
   - pull-push (streamed = 0 before): node x pulls N_q from slot qbar of x - c_q (the neighbours'
     post-collision populations), collides and pushes N*_q into slot q of x + c_q;
   - in place (streamed = 1 before): node x reads N_q from its slot q, collides and stores N*_q
     in its slot qbar.
   Both are the pull step of two arrays (stream, then collide) value for value.  Halfway
   bounce-back at wall faces (moving walls: Ladd's momentum term 2 w_q rho0 c_q.u_w / c_s^2):
   a population pushed into a wall is stored in its node's opposite slot, where both kinds of
   step read the reflected population, and the term is added there.  Collision with EDM
   forcing; the couplings see the row's pulled and post-collision populations.
------------------------------------------------------------------------- */

void FixLbeD3Q19::stream_collide()
{
  const D3Q19::Relaxation relax = collision_trt ? D3Q19::trt(tau, TRT_MAGIC) : D3Q19::bgk(tau);
  const double accel_lat[3] = {units.acceleration_to_lattice(body_accel[0]),
                               units.acceleration_to_lattice(body_accel[1]),
                               units.acceleration_to_lattice(body_accel[2])};
  const double force_to_lattice = units.force_density_to_lattice();
  const int nx = n[0];
  const size_t nodes = rho_node.size();
  // the collision writes each post-collision population over the pre-collision one it
  // replaces (the same place in f: lines just read, in cache), or, for a coupling that reads
  // the pre-collision populations after it, into a row buffer copied to f after the coupling.
  // Buffers that stay in cache: read populations of wall rows (Q nx), the post-collision
  // populations if buffered (Q nx), rho and u* (4 nx), streamed to rho_node and u_node
  const bool buffered = coupling && coupling->reads_pre_collision();
  row_buffer.resize(size_t(2 * Q + 4) * nx);
  double *buffer = row_buffer.data();
  double *out_buffer = buffer + size_t(Q) * nx, *field_buffer = out_buffer + size_t(Q) * nx;
  double partial[5] = {0.0, 0.0, 0.0, 0.0, 0.0}, umax2 = 0.0;

  D3Q19::Row row;
  row.nx = nx;
  for (int d = 0; d < 3; d++) row.ustar[d] = field_buffer + size_t(d + 1) * nx;
  row.rho = field_buffer;
  for (int k = 0; k < n[2]; k++)
    for (int j = 0; j < n[1]; j++) {
      const size_t node0 = node_index(0, j, k);
      if (fold_x && streamed) return_x_halo(j, k);
      gather_row(row, j, k, buffer);
      for (int q = 0; q < Q; q++)
        row.fout[q] = buffered ? out_buffer + size_t(q) * nx : destination(q, j, k);
      if (coupling) coupling->prepare_row(row, node0);
      collide_row_for_cpu(row, accel_lat, force_to_lattice, relax, partial, umax2);
      if (coupling) coupling->finish_row(row, relax, node0);
      if (buffered)
        for (int q = 0; q < Q; q++) std::copy(row.fout[q], row.fout[q] + nx, destination(q, j, k));
      push_row_into_walls(row, j, k);
      if (fold_x && streamed) fill_x_halo(j, k);
      D3Q19::stream_copy(&rho_node[node0], row.rho, nx);
      for (int d = 0; d < 3; d++) D3Q19::stream_copy(&u_node[d * nodes + node0], row.ustar[d], nx);
    }
  D3Q19::store_fence();
  streamed = !streamed;
  reduce_totals(partial, umax2);
}

/* ----------------------------------------------------------------------
   the x halo of row (j, k), x periodic on one rank (fold_x), in the in-place step while the
   row is in cache.  return_x_halo before the row is read: the populations the last pull-push
   step pushed through an x face of the lattice (into the halo node at the row's other end)
   move into the row, except those whose source would lie beyond a y or z wall (their slot
   holds the wall's population).  fill_x_halo after the row is written: the populations that
   the next pull-push step pulls through an x face, into the halo
------------------------------------------------------------------------- */

void FixLbeD3Q19::return_x_halo(int j, int k)
{
  const int nx = n[0];
  const bool check_walls = wall_row(j, k);
  for (int end = 0; end < 2; end++) {
    const int i = end == 0 ? 0 : nx - 1, halo = end == 0 ? nx : -1, heading = end == 0 ? 1 : -1;
    const int g[3] = {lo[0] + i, lo[1] + j, lo[2] + k};
    const int c = cell(i, j, k), ch = cell(halo, j, k);
    for (int q = 1; q < Q; q++) {
      if (D3Q19::c[q][0] != heading || (check_walls && wall_crossed(g, q) >= 0)) continue;
      f[size_t(q) * ncell + c] = f[size_t(q) * ncell + ch];
    }
  }
}

void FixLbeD3Q19::fill_x_halo(int j, int k)
{
  const int nx = n[0];
  for (int q = 1; q < Q; q++) {
    if (D3Q19::c[q][0] == 0) continue;
    // the state after this step: N*_p of node x in slot pbar; pulled through the lower face
    // (c_p,x = +1) from the halo node -1, the image of nx - 1
    const bool lower = D3Q19::c[q][0] == -1;
    double *fq = &f[size_t(q) * ncell];
    fq[cell(lower ? -1 : nx, j, k)] = fq[cell(lower ? nx - 1 : 0, j, k)];
  }
}

bool FixLbeD3Q19::wall_row(int j, int k) const
{
  const int gy = lo[1] + j, gz = lo[2] + k;
  return (wall[2] && gy == 0) || (wall[3] && gy == global_cells[1] - 1) || (wall[4] && gz == 0) ||
         (wall[5] && gz == global_cells[2] - 1);
}
bool FixLbeD3Q19::wall_x_lo() const
{
  return wall[0] && lo[0] == 0;
}
bool FixLbeD3Q19::wall_x_hi() const
{
  return wall[1] && lo[0] + n[0] == global_cells[0];
}

// visit(i) for the nodes of row (j, k) next to a wall face: all of a row at a y or z wall, the
// ends at x walls
template <typename Visit> void FixLbeD3Q19::for_wall_nodes(int j, int k, Visit &&visit) const
{
  const int nx = n[0];
  if (wall_row(j, k)) {
    for (int i = 0; i < nx; i++) visit(i);
    return;
  }
  if (wall_x_lo()) visit(0);
  if (wall_x_hi()) visit(nx - 1);
}

/* ----------------------------------------------------------------------
   the pre-collision populations of row (j, k): N_q of node x from slot qbar of x - c_q
   (pull-push) or slot q of x (in place); in a wall row they are copied to wall_buffer (Q nx)
   and those that come through a wall face replaced by bounce-back
------------------------------------------------------------------------- */

void FixLbeD3Q19::gather_row(D3Q19::Row &row, int j, int k, double *wall_buffer) const
{
  const int nx = n[0], c0 = cell(0, j, k);
  for (int q = 0; q < Q; q++)
    row.fin[q] = streamed ? &f[size_t(q) * ncell + c0]
                          : &f[size_t(D3Q19::opposite(q)) * ncell + c0 - offset(q)];
  if (!(wall_row(j, k) || wall_x_lo() || wall_x_hi())) return;
  for (int q = 0; q < Q; q++) {
    std::copy(row.fin[q], row.fin[q] + nx, wall_buffer + size_t(q) * nx);
    row.fin[q] = wall_buffer + size_t(q) * nx;
  }
  for_wall_nodes(j, k, [&](int i) { bounce_back(wall_buffer, i, j, k); });
}

// where N*_q of row (j, k) goes: slot q of x + c_q (pull-push) or slot qbar of x (in place);
// the same place as the pre-collision population the row read from f last (the AA pattern)
double *FixLbeD3Q19::destination(int q, int j, int k)
{
  const int c0 = cell(0, j, k);
  return streamed ? &f[size_t(D3Q19::opposite(q)) * ncell + c0]
                  : &f[size_t(q) * ncell + c0 + offset(q)];
}

// pull-push step: the populations of row (j, k) pushed into wall faces
void FixLbeD3Q19::push_row_into_walls(const D3Q19::Row &row, int j, int k)
{
  if (streamed) return;
  for_wall_nodes(j, k, [&](int i) { push_into_walls(row, i, j, k); });
}

// the wall face that population q of the node at global index g came through (from beyond
// it, g - c_q outside the lattice), or -1
int FixLbeD3Q19::wall_crossed(const int *g, int q) const
{
  for (int d = 0; d < 3; d++) {
    const int src = g[d] - D3Q19::c[q][d];
    if (src < 0 && wall[2 * d]) return 2 * d;
    if (src >= global_cells[d] && wall[2 * d + 1]) return 2 * d + 1;
  }
  return -1;
}

/* ----------------------------------------------------------------------
   halfway bounce-back at wall faces for local node (i, j, k) of the current row: a population
   that would stream in from beyond a wall face is the node's own opposite post-collision
   population reflected there (in the slot of the incoming direction, both kinds of step), plus
   2 w rho0 c.u_wall / c_s^2 for a moving wall (Ladd 1994)
------------------------------------------------------------------------- */

void FixLbeD3Q19::bounce_back(double *fin, int i, int j, int k) const
{
  const int nx = n[0];
  const int g[3] = {lo[0] + i, lo[1] + j, lo[2] + k};
  const int c = cell(i, j, k);
  const double velocity_to_lattice = units.velocity_to_lattice();
  for (int q = 1; q < Q; q++) {
    const int face = wall_crossed(g, q);
    if (face < 0) continue;
    double cu = 0.0;
    for (int d = 0; d < 3; d++) cu += D3Q19::c[q][d] * wall_u[face][d] * velocity_to_lattice;
    fin[size_t(q) * nx + i] = f[size_t(q) * ncell + c] + 2.0 * D3Q19::w[q] * cu / D3Q19::CS2;
  }
}

// pull-push step: the post-collision population N*_qbar of node (i, j, k) heading into a wall
// face (the reflected N_q comes through it) stays at the node, in slot q.  Stored after the
// reverse halo exchange (store_wall_pushes): the halo it receives carries that slot too, from
// a node that would lie beyond the wall
void FixLbeD3Q19::push_into_walls(const D3Q19::Row &row, int i, int j, int k)
{
  const int g[3] = {lo[0] + i, lo[1] + j, lo[2] + k};
  const int c = cell(i, j, k);
  for (int q = 1; q < Q; q++)
    if (wall_crossed(g, q) >= 0)
      wall_pushes.emplace_back(size_t(q) * ncell + c, row.fout[D3Q19::opposite(q)][i]);
}

void FixLbeD3Q19::store_wall_pushes()
{
  for (const auto &push : wall_pushes) f[push.first] = push.second;
  wall_pushes.clear();
}

// N*_q of owned node (i, j, k) after the last fluid step, in either state of f.  With
// streamed = 1 it is where the node pushed it: slot q of x + c_q, a halo node too (the reverse
// exchange sends copies, and no rank writes a slot whose population comes from a node of
// another rank), or, pushed into a wall, slot qbar of x
double FixLbeD3Q19::post_collision(int i, int j, int k, int q) const
{
  const int c = cell(i, j, k);
  if (!streamed) return f[size_t(D3Q19::opposite(q)) * ncell + c];
  const int g[3] = {lo[0] + i, lo[1] + j, lo[2] + k};
  if (q != 0 && wall_crossed(g, D3Q19::opposite(q)) >= 0)
    return f[size_t(D3Q19::opposite(q)) * ncell + c];
  return f[size_t(q) * ncell + c + offset(q)];
}

/* ----------------------------------------------------------------------
   global vector: mass, momentum (x y z), kinetic energy, largest lattice Mach number
------------------------------------------------------------------------- */

void FixLbeD3Q19::update_totals()
{
  double partial[5] = {0.0, 0.0, 0.0, 0.0, 0.0}, umax2 = 0.0;
  const size_t nodes = rho_node.size();
  const double *ustar[3] = {&u_node[0], &u_node[nodes], &u_node[2 * nodes]};
  D3Q19::row_totals(int(nodes), rho_node.data(), ustar, partial, umax2);
  reduce_totals(partial, umax2);
}

void FixLbeD3Q19::reduce_totals(const double *partial, double umax2)
{
  double global[5];
  MPI_Allreduce(partial, global, 5, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&umax2, &totals[5], 1, MPI_DOUBLE, MPI_MAX, world);
  const double cell_mass = units.cell_mass(), speed = units.speed();
  totals[0] = global[0] * cell_mass;
  for (int d = 0; d < 3; d++) totals[1 + d] = global[1 + d] * cell_mass * speed;
  totals[4] = global[4] * cell_mass * speed * speed;
  totals[5] = std::sqrt(3.0 * totals[5]);
}

double FixLbeD3Q19::compute_vector(int i)
{
  return totals[i];
}

/* ----------------------------------------------------------------------
   per-atom hydrodynamic force and torque: migration, restart; per-atom communication is the
   coupling's
------------------------------------------------------------------------- */

void FixLbeD3Q19::grow_arrays(int nmax)
{
  memory->grow(hydro, nmax, HYDRO_COLS, "lbe_d3q19:hydro");
  for (int i = hydro_rows; i < nmax; i++) set_arrays(i);    // no force until the first step
  hydro_rows = std::max(hydro_rows, nmax);
  array_atom = hydro;
}

void FixLbeD3Q19::set_arrays(int i)
{
  for (int d = 0; d < HYDRO_COLS; d++) hydro[i][d] = 0.0;
}

void FixLbeD3Q19::copy_arrays(int i, int j, int /*delflag*/)
{
  for (int d = 0; d < HYDRO_COLS; d++) hydro[j][d] = hydro[i][d];
}

int FixLbeD3Q19::pack_exchange(int i, double *buf)
{
  for (int d = 0; d < HYDRO_COLS; d++) buf[d] = hydro[i][d];
  return HYDRO_COLS;
}

int FixLbeD3Q19::unpack_exchange(int nlocal, double *buf)
{
  for (int d = 0; d < HYDRO_COLS; d++) hydro[nlocal][d] = buf[d];
  return HYDRO_COLS;
}

int FixLbeD3Q19::pack_restart(int i, double *buf)
{
  buf[0] = 1 + HYDRO_COLS;    // LAMMPS convention: the count of values, itself included
  for (int d = 0; d < HYDRO_COLS; d++) buf[1 + d] = hydro[i][d];
  return 1 + HYDRO_COLS;
}

// restart files of earlier versions carry the 6 force and torque columns only
void FixLbeD3Q19::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;    // skip the values of the fixes stored before this one
  for (int k = 0; k < nth; k++) m += static_cast<int>(extra[nlocal][m]);
  const int stored = std::min(static_cast<int>(extra[nlocal][m]) - 1, int(HYDRO_COLS));
  m++;
  for (int d = 0; d < HYDRO_COLS; d++) hydro[nlocal][d] = d < stored ? extra[nlocal][m++] : 0.0;
}

int FixLbeD3Q19::maxsize_restart()
{
  return 1 + HYDRO_COLS;
}

int FixLbeD3Q19::size_restart(int /*i*/)
{
  return 1 + HYDRO_COLS;
}

int FixLbeD3Q19::pack_reverse_comm(int count, int first, double *buf)
{
  return coupling->pack_reverse_comm(count, first, buf);
}

void FixLbeD3Q19::unpack_reverse_comm(int count, int *list, double *buf)
{
  coupling->unpack_reverse_comm(count, list, buf);
}

int FixLbeD3Q19::pack_forward_comm(int count, int *list, double *buf, int /*pbc_flag*/,
                                   int * /*pbc*/)
{
  return coupling->pack_forward_comm(count, list, buf);
}

void FixLbeD3Q19::unpack_forward_comm(int count, int first, double *buf)
{
  coupling->unpack_forward_comm(count, first, buf);
}
