/* ----------------------------------------------------------------------
   lammps-mca: D3Q19 lattice Boltzmann pore fluid (fix lbe_d3q19)

   Split scheme of the source article (DESIGN.md sec. 2), per fluid step:
     halo exchange (x, then y with x halos, then z: edges arrive),
     pull streaming with halfway bounce-back at wall faces, then at every node
     BGK (or TRT) collision towards N^eq(rho, u), u from the streamed populations, and
     exact-difference forcing dN = N^eq(rho, u + F/rho) - N^eq(rho, u) (Kupershtokh 2004);
     the reported velocity is the half-step u* = (sum c N + F/2) / rho.
   Lattice units inside (dx = dt_fluid = 1, density in units of rho0).
------------------------------------------------------------------------- */

#include "fix_lbe_d3q19.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "input.h"
#include "memory.h"
#include "lbe_d3q19_lattice.h"
#include "mca_compat.h"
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
constexpr double RESTART_MAGIC = 19.0319;    // tags the fluid block of a restart file
}    // namespace

/* ---------------------------------------------------------------------- */

FixLbeD3Q19::FixLbeD3Q19(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg), dx(0.0), dt_fluid(0.0), tau(0.0), rho0(0.0), nu(0.0), collision_trt(0)
{
  if (domain->triclinic) error->all(FLERR, "fix lbe_d3q19 requires an orthogonal box");
  nevery = 1;
  body_accel[0] = body_accel[1] = body_accel[2] = 0.0;
  wall.fill(0);
  for (auto &u : wall_u) u.fill(0.0);

  int iarg = 3;
  auto value = [&](int k) {
    if (iarg + k >= narg)
      error->all(FLERR, "fix lbe_d3q19: keyword {} needs {} value(s)", arg[iarg], k);
    return utils::numeric(FLERR, arg[iarg + k], false, lmp);
  };
  while (iarg < narg) {
    const std::string kw = arg[iarg];
    if (kw == "dx" || kw == "rho" || kw == "nu") {
      const double v = value(1);
      if (!(v > 0.0)) error->all(FLERR, "fix lbe_d3q19: {} must be > 0, got {}", kw, arg[iarg + 1]);
      (kw == "dx" ? dx : kw == "rho" ? rho0 : nu) = v;
      iarg += 2;
    } else if (kw == "nevery") {
      if (iarg + 1 >= narg) error->all(FLERR, "fix lbe_d3q19: keyword nevery needs a value");
      nevery = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (nevery < 1) error->all(FLERR, "fix lbe_d3q19: nevery must be >= 1, got {}", nevery);
      iarg += 2;
    } else if (kw == "force") {
      // each component a number or v_name: an equal-style variable, evaluated every fluid step
      for (int d = 0; d < 3; d++) {
        if (iarg + 1 + d < narg && utils::strmatch(arg[iarg + 1 + d], "^v_"))
          body_var[d] = arg[iarg + 1 + d] + 2;
        else
          body_accel[d] = value(d + 1);
      }
      iarg += 4;
    } else if (kw == "wall") {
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
      iarg += 2;
      if (iarg < narg && strcmp(arg[iarg], "velocity") == 0) {
        for (int d = 0; d < 3; d++) wall_u[face][d] = value(d + 1);
        if (wall_u[face][face / 2] != 0.0)
          error->all(FLERR, "fix lbe_d3q19: wall {} may only move tangentially", face_names[face]);
        iarg += 4;
      }
    } else if (kw == "vtk") {
      if (iarg + 2 >= narg) error->all(FLERR, "fix lbe_d3q19: keyword vtk needs N and PREFIX");
      vtk_every = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (vtk_every < 1) error->all(FLERR, "fix lbe_d3q19: vtk N must be >= 1, got {}", vtk_every);
      vtk_prefix = arg[iarg + 2];
      iarg += 3;
    } else if (kw == "couple") {
      if (iarg + 1 >= narg)
        error->all(FLERR, "fix lbe_d3q19: keyword couple needs none, psm or drag");
      if (strcmp(arg[iarg + 1], "none") == 0)
        couple = COUPLE_NONE;
      else if (strcmp(arg[iarg + 1], "psm") == 0)
        couple = COUPLE_PSM;
      else if (strcmp(arg[iarg + 1], "drag") == 0)
        couple = COUPLE_DRAG;
      else
        error->all(FLERR, "fix lbe_d3q19: couple must be none, psm or drag, got {}", arg[iarg + 1]);
      iarg += 2;
    } else if (kw == "pressure" || kw == "displace") {
      if (iarg + 1 >= narg) error->all(FLERR, "fix lbe_d3q19: keyword {} needs yes or no", kw);
      int value = 0;
      if (strcmp(arg[iarg + 1], "yes") == 0)
        value = 1;
      else if (strcmp(arg[iarg + 1], "no") != 0)
        error->all(FLERR, "fix lbe_d3q19: {} must be yes or no, got {}", kw, arg[iarg + 1]);
      (kw == "pressure" ? drag_pressure : drag_displace) = value;
      drag_only_keyword = kw;
      iarg += 2;
    } else if (kw == "subcells") {
      if (iarg + 1 >= narg) error->all(FLERR, "fix lbe_d3q19: keyword subcells needs a value");
      psm_subcells = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (psm_subcells < 1 || psm_subcells > 32)
        error->all(FLERR, "fix lbe_d3q19: subcells must be between 1 and 32, got {}", psm_subcells);
      iarg += 2;
    } else if (kw == "collision") {
      if (iarg + 1 >= narg) error->all(FLERR, "fix lbe_d3q19: keyword collision needs bgk or trt");
      if (strcmp(arg[iarg + 1], "bgk") == 0)
        collision_trt = 0;
      else if (strcmp(arg[iarg + 1], "trt") == 0)
        collision_trt = 1;
      else
        error->all(FLERR, "fix lbe_d3q19: collision must be bgk or trt, got {}", arg[iarg + 1]);
      iarg += 2;
    } else {
      error->all(FLERR,
                 "fix lbe_d3q19: unknown keyword '{}' (allowed: dx rho nu nevery force wall "
                 "collision couple subcells pressure displace vtk)",
                 kw);
    }
  }
  if (dx == 0.0 || rho0 == 0.0 || nu == 0.0)
    error->all(FLERR, "fix lbe_d3q19: dx, rho and nu are required");
  if (!drag_only_keyword.empty() && couple != COUPLE_DRAG)
    error->all(FLERR,
               "fix lbe_d3q19: keyword {} applies to couple drag only (couple psm resolves the "
               "pressure on the automata's surfaces and moves the fluid out of the cells they "
               "enter)",
               drag_only_keyword);
  for (int d = 0; d < 3; d++)
    if (!domain->periodicity[d] && !(wall[2 * d] && wall[2 * d + 1]))
      error->all(FLERR, "fix lbe_d3q19: dimension {} is not periodic: name walls {} and {}",
                 "xyz"[d], face_names[2 * d], face_names[2 * d + 1]);

  vector_flag = 1;
  size_vector = 9;
  global_freq = nevery;
  extvector = 0;
  restart_global = 1;
  std::fill(totals, totals + 9, 0.0);
  if (couple != COUPLE_NONE) {
    if (!atom->radius_flag || !atom->omega_flag || !atom->torque_flag)
      error->all(FLERR,
                 "fix lbe_d3q19 couple {} requires atoms with radius, omega and torque "
                 "(atom_style mca or sphere)",
                 couple == COUPLE_PSM ? "psm" : "drag");
    peratom_flag = 1;
    size_peratom_cols = 6;
    peratom_freq = 1;
    comm_reverse = std::max(6, INTERP_WIDTH);
    comm_forward = 4;
    restart_peratom = 1;
    create_attribute = 1;
    grow_arrays(atom->nmax);
    atom->add_callback(Atom::GROW);
    atom->add_callback(Atom::RESTART);
  }

  // the fluid step is fixed when the fix is defined: populations carry lattice velocities
  dt_fluid = nevery * update->dt;
  tau = 0.5 + 3.0 * nu * dt_fluid / (dx * dx);
  if (tau <= 0.5)
    error->all(FLERR, "fix lbe_d3q19: tau = 1/2 + 3 nu nevery dt / dx^2 = {} must be > 1/2", tau);
  setup_lattice();
  initialize([this](const double *, double &rho, double *u) {
    rho = rho0;
    u[0] = u[1] = u[2] = 0.0;
  });
}

/* ---------------------------------------------------------------------- */

FixLbeD3Q19::~FixLbeD3Q19()
{
  if (couple != COUPLE_NONE) {
    atom->delete_callback(id, Atom::GROW);
    atom->delete_callback(id, Atom::RESTART);
  }
  memory->destroy(hydro);
}

int FixLbeD3Q19::setmask()
{
  return POST_FORCE;
}

/* ----------------------------------------------------------------------
   nodes per dimension; this rank owns the nodes whose centres lie in its sub-domain
------------------------------------------------------------------------- */

void FixLbeD3Q19::setup_lattice()
{
  if (comm->layout == Comm::LAYOUT_TILED)
    error->all(FLERR, "fix lbe_d3q19 requires comm_style brick (not tiled)");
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
  if (couple == COUPLE_PSM && double(n[0]) * n[1] * n[2] > double(UINT32_MAX))
    error->one(FLERR,
               "fix lbe_d3q19 couple psm: rank {} holds {} x {} x {} nodes, more than 2^32 - 1; "
               "use more ranks",
               comm->me, n[0], n[1], n[2]);
  // rows start on a cache line (the halo node i = -1 ends the line before), whole lines
  stride[0] = 1;
  stride[1] = D3Q19::LINE * (1 + (n[0] + D3Q19::LINE) / D3Q19::LINE);
  stride[2] = stride[1] * (n[1] + 2);
  ncell = stride[2] * (n[2] + 2);
  f.assign(size_t(Q) * ncell, 0.0);
  fnew.assign(size_t(Q) * ncell, 0.0);
  const size_t nodes = size_t(n[0]) * n[1] * n[2];
  rho_node.assign(nodes, 1.0);
  u_node.assign(3 * nodes, 0.0);
  node_force.assign(couple == COUPLE_DRAG ? 3 * nodes : 0, 0.0);
}

/* ---------------------------------------------------------------------- */

void FixLbeD3Q19::initialize(const std::function<void(const double *, double &, double *)> &field)
{
  const double to_lattice = dt_fluid / dx;
  for (int k = 0; k < n[2]; k++)
    for (int j = 0; j < n[1]; j++)
      for (int i = 0; i < n[0]; i++) {
        const double x[3] = {domain->boxlo[0] + (lo[0] + i + 0.5) * dx,
                             domain->boxlo[1] + (lo[1] + j + 0.5) * dx,
                             domain->boxlo[2] + (lo[2] + k + 0.5) * dx};
        double rho = rho0, u[3] = {0.0, 0.0, 0.0};
        field(x, rho, u);
        const double rho_lat = rho / rho0;
        double u_lat[3];
        for (int d = 0; d < 3; d++) u_lat[d] = u[d] * to_lattice;
        const int c = cell(i, j, k);
        for (int q = 0; q < Q; q++)
          f[size_t(q) * ncell + c] = D3Q19::equilibrium(q, rho_lat, u_lat);
        const size_t node = (size_t(k) * n[1] + j) * n[0] + i;
        rho_node[node] = rho_lat;
        for (int d = 0; d < 3; d++) u_node[d * rho_node.size() + node] = u_lat[d];
      }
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
  if (std::fabs(nevery * update->dt - dt_fluid) > 1e-12 * dt_fluid)
    error->all(FLERR,
               "fix lbe_d3q19: timestep changed since the fix was defined (fluid step {} "
               "!= nevery * dt = {}); define the fix after the timestep command",
               dt_fluid, nevery * update->dt);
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
                   global_cells[0], global_cells[1], global_cells[2], dx, dt_fluid, tau,
                   collision_trt ? "TRT, Lambda = 3/16" : "BGK");
    if (tau < 0.51)
      error->warning(FLERR, "fix lbe_d3q19: tau = {:.6g} is close to 1/2: expect instability", tau);
  }
}

/* ---------------------------------------------------------------------- */

void FixLbeD3Q19::setup(int /*vflag*/)
{
  time_fluid = time_coupling = 0.0;
  fluid_steps_at_setup = fluid_steps;
  if (couple) check_coupling();    // here: the neighbor cutoffs are set after fix init()
  update_totals();
  if (couple) apply_hydro();
}

/* ---------------------------------------------------------------------- */

// the fluid step uses the positions and (half-step) velocities of this step, the same for
// owned and ghost automata; its hydrodynamic forces act from this step on
void FixLbeD3Q19::post_force(int /*vflag*/)
{
  if (update->ntimestep % nevery == 0) step();
  if (couple) apply_hydro();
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

void FixLbeD3Q19::step()
{
  const double t0 = MPI_Wtime();
  evaluate_body_force();
  if (couple == COUPLE_PSM) map_solids();
  if (couple == COUPLE_DRAG) couple_drag_setup();
  const double t1 = MPI_Wtime();
  exchange_halo();
  stream_collide();    // also sums the global vector, and the hydrodynamic forces
  std::swap(f, fnew);
  const double t2 = MPI_Wtime();
  if (couple == COUPLE_DRAG) couple_drag_forces();
  if (couple) {
    if (couple == COUPLE_PSM) {
      comm_stage = STAGE_HYDRO;
      MCACompat::reverse_comm_fix(comm, this);
    }
    double local[3] = {0.0, 0.0, 0.0};
    for (int i = 0; i < atom->nlocal; i++)
      for (int d = 0; d < 3; d++) local[d] += hydro[i][d];
    MPI_Allreduce(local, &totals[6], 3, MPI_DOUBLE, MPI_SUM, world);
  }
  time_fluid += t2 - t1;
  time_coupling += (t1 - t0) + (MPI_Wtime() - t2);
  fluid_steps++;
  if (vtk_every && fluid_steps % vtk_every == 0) write_vtk();
  if (totals[5] > 0.1 * std::sqrt(3.0) && comm->me == 0)
    error->warning(FLERR, "fix lbe_d3q19: lattice Mach number {:.3g} (u dt/dx = {:.3g} > 0.1)",
                   totals[5], totals[5] / std::sqrt(3.0));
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
   fill the one-node halo from the neighbouring ranks (or this rank, if periodic and alone in a
   dimension): x planes first, then y planes including the x halo, then z planes including
   both, so that edge and corner populations arrive
------------------------------------------------------------------------- */

void FixLbeD3Q19::exchange_halo()
{
  std::vector<double> &send = halo_send, &recv = halo_recv;    // kept: no page faults per step
  for (int d = 0; d < 3; d++) {
    int range_lo[3], range_hi[3];    // ranges of the other two dimensions, halos included below d
    for (int e = 0; e < 3; e++) {
      range_lo[e] = (e < d) ? -1 : 0;
      range_hi[e] = (e < d) ? n[e] : n[e] - 1;
    }
    const bool at_lo = comm->myloc[d] == 0, at_hi = comm->myloc[d] == comm->procgrid[d] - 1;
    const bool periodic = domain->periodicity[d];
    for (int dir = 0; dir < 2; dir++) {
      // dir 0: send my last plane up, receive into my lower halo; dir 1: the opposite
      const int send_plane = dir == 0 ? n[d] - 1 : 0, recv_plane = dir == 0 ? -1 : n[d];
      const int to = (dir == 0 ? (at_hi && !periodic) : (at_lo && !periodic))
                         ? MPI_PROC_NULL
                         : comm->procneigh[d][dir == 0 ? 1 : 0];
      const int from = (dir == 0 ? (at_lo && !periodic) : (at_hi && !periodic))
                           ? MPI_PROC_NULL
                           : comm->procneigh[d][dir == 0 ? 0 : 1];
      // only the populations heading into the receiver's halo side are read from it by the
      // pull step: those with c_d = +1 (sent up) or -1 (sent down), 5 of the 19
      const int heading = dir == 0 ? 1 : -1;
      int crossing[Q], ncrossing = 0;
      for (int q = 0; q < Q; q++)
        if (D3Q19::c[q][d] == heading) crossing[ncrossing++] = q;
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
        // this rank is its own neighbour: copy the plane into the halo directly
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
   pull streaming, halfway bounce-back at wall faces (moving walls: Ladd's momentum term
   2 w_q rho0 c_q.u_w / c_s^2), collision with EDM forcing; fnew receives the result
------------------------------------------------------------------------- */

void FixLbeD3Q19::stream_collide()
{
  const D3Q19::Relaxation relax = collision_trt ? D3Q19::trt(tau, TRT_MAGIC) : D3Q19::bgk(tau);
  const double accel_lat[3] = {body_accel[0] * dt_fluid * dt_fluid / dx,
                               body_accel[1] * dt_fluid * dt_fluid / dx,
                               body_accel[2] * dt_fluid * dt_fluid / dx};
  const double force_to_lattice = dt_fluid * dt_fluid / (rho0 * dx);
  int offset[Q];
  for (int q = 0; q < Q; q++)
    offset[q] =
        D3Q19::c[q][0] * stride[0] + D3Q19::c[q][1] * stride[1] + D3Q19::c[q][2] * stride[2];
  const int nx = n[0];
  const size_t nodes = rho_node.size();
  // the row is computed in a buffer that stays in cache: pulled populations of wall rows
  // (Q nx), post-collision populations (Q nx), rho and u* (4 nx); then streamed to fnew,
  // rho_node and u_node
  row_buffer.resize(size_t(2 * Q + 4) * nx + D3Q19::LINE);    // + the last line of stream_row
  double *buffer = row_buffer.data();
  double *out_buffer = buffer + size_t(Q) * nx, *field_buffer = out_buffer + size_t(Q) * nx;
  const bool wall_x_lo = wall[0] && lo[0] == 0,
             wall_x_hi = wall[1] && lo[0] + nx == global_cells[0];
  double partial[5] = {0.0, 0.0, 0.0, 0.0, 0.0}, umax2 = 0.0;

  size_t next_solid = 0;    // solid_nodes are sorted by node, as the rows run
  D3Q19::Row row;
  row.nx = nx;
  for (int q = 0; q < Q; q++) row.fout[q] = out_buffer + size_t(q) * nx;
  for (int d = 0; d < 3; d++) row.ustar[d] = field_buffer + size_t(d + 1) * nx;
  row.rho = field_buffer;
  for (int k = 0; k < n[2]; k++)
    for (int j = 0; j < n[1]; j++) {
      const int c0 = cell(0, j, k);
      const size_t node0 = (size_t(k) * n[1] + j) * nx;
      // pull streaming: direction q of node c comes from node c - c_q
      for (int q = 0; q < Q; q++) row.fin[q] = &f[size_t(q) * ncell + c0 - offset[q]];
      // populations that would come through a wall face come from bounce-back instead, in a
      // copy of the row
      const int gy = lo[1] + j, gz = lo[2] + k;
      const bool wall_row = (wall[2] && gy == 0) || (wall[3] && gy == global_cells[1] - 1) ||
                            (wall[4] && gz == 0) || (wall[5] && gz == global_cells[2] - 1);
      if (wall_row || wall_x_lo || wall_x_hi) {
        for (int q = 0; q < Q; q++) {
          std::copy(row.fin[q], row.fin[q] + nx, buffer + size_t(q) * nx);
          row.fin[q] = buffer + size_t(q) * nx;
        }
        if (wall_row) {
          for (int i = 0; i < nx; i++) bounce_back(buffer, i, j, k);
        } else {
          if (wall_x_lo) bounce_back(buffer, 0, j, k);
          if (wall_x_hi) bounce_back(buffer, nx - 1, j, k);
        }
      }
      if (couple == COUPLE_DRAG) {
        row.beta = &drag_beta[node0];
        if (drag_displace) row.source = &drag_source[node0];
        for (int d = 0; d < 3; d++) {
          // only couple drag sets per-node forces (the pure fluid skips reading zeros)
          row.force[d] = &node_force[d * nodes + node0];
          row.vbar[d] = &drag_vbar[d * nodes + node0];
          row.drag[d] = &drag_out[d * nodes + node0];
        }
      }
      collide_row_for_cpu(row, accel_lat, force_to_lattice, relax, partial, umax2);
      if (couple == COUPLE_PSM) correct_solid_nodes(row, relax, node0, next_solid);
      for (int q = 0; q < Q; q++) D3Q19::stream_row(&fnew[size_t(q) * ncell + c0], row.fout[q], nx);
      D3Q19::stream_copy(&rho_node[node0], row.rho, nx);
      for (int d = 0; d < 3; d++) D3Q19::stream_copy(&u_node[d * nodes + node0], row.ustar[d], nx);
    }
  D3Q19::store_fence();
  reduce_totals(partial, umax2);
}

/* ----------------------------------------------------------------------
   halfway bounce-back at wall faces for local node (i, j, k) of the current row: a population
   that would stream in from beyond a wall face is the node's own opposite population
   reflected there, plus 2 w rho0 c.u_wall / c_s^2 for a moving wall (Ladd 1994)
------------------------------------------------------------------------- */

void FixLbeD3Q19::bounce_back(double *fin, int i, int j, int k) const
{
  const int nx = n[0];
  const int g[3] = {lo[0] + i, lo[1] + j, lo[2] + k};
  const int c = cell(i, j, k);
  const double velocity_to_lattice = dt_fluid / dx;
  for (int q = 1; q < Q; q++) {
    int face = -1;
    for (int d = 0; d < 3 && face < 0; d++) {
      const int src = g[d] - D3Q19::c[q][d];
      if (src < 0 && wall[2 * d]) face = 2 * d;
      if (src >= global_cells[d] && wall[2 * d + 1]) face = 2 * d + 1;
    }
    if (face < 0) continue;
    double cu = 0.0;
    for (int d = 0; d < 3; d++) cu += D3Q19::c[q][d] * wall_u[face][d] * velocity_to_lattice;
    fin[size_t(q) * nx + i] =
        f[size_t(D3Q19::opposite(q)) * ncell + c] + 2.0 * D3Q19::w[q] * cu / D3Q19::CS2;
  }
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
  const double cell_mass = rho0 * dx * dx * dx, speed = dx / dt_fluid;
  totals[0] = global[0] * cell_mass;
  for (int d = 0; d < 3; d++) totals[1 + d] = global[1 + d] * cell_mass * speed;
  totals[4] = global[4] * cell_mass * speed * speed;
  totals[5] = std::sqrt(3.0 * totals[5]);
}

double FixLbeD3Q19::compute_vector(int i)
{
  return totals[i];
}

/* ---------------------------------------------------------------------- */

double FixLbeD3Q19::density(int i, int j, int k) const
{
  return rho_node[(size_t(k) * n[1] + j) * n[0] + i] * rho0;
}

std::array<double, 3> FixLbeD3Q19::velocity(int i, int j, int k) const
{
  const size_t node = (size_t(k) * n[1] + j) * n[0] + i, nodes = rho_node.size();
  const double s = dx / dt_fluid;
  return {u_node[node] * s, u_node[nodes + node] * s, u_node[2 * nodes + node] * s};
}

/* ----------------------------------------------------------------------
   restart: all populations (and the output fields) gathered on rank 0, global node order
------------------------------------------------------------------------- */

void FixLbeD3Q19::gather_global(std::vector<double> &global)
{
  constexpr int PER_NODE = Q + 4;    // populations, rho, u*
  std::vector<double> mine;
  mine.reserve(size_t(PER_NODE) * rho_node.size());
  for (int k = 0; k < n[2]; k++)
    for (int j = 0; j < n[1]; j++)
      for (int i = 0; i < n[0]; i++) {
        const int c = cell(i, j, k);
        const size_t node = (size_t(k) * n[1] + j) * n[0] + i;
        for (int q = 0; q < Q; q++) mine.push_back(f[size_t(q) * ncell + c]);
        mine.push_back(rho_node[node]);
        for (int d = 0; d < 3; d++) mine.push_back(u_node[d * rho_node.size() + node]);
      }
  int block[6] = {lo[0], lo[1], lo[2], n[0], n[1], n[2]};
  std::vector<int> blocks(6 * comm->nprocs), counts(comm->nprocs), displs(comm->nprocs);
  MPI_Gather(block, 6, MPI_INT, blocks.data(), 6, MPI_INT, 0, world);
  int count = int(mine.size());
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, world);
  std::vector<double> all;
  if (comm->me == 0) {
    for (int p = 0, off = 0; p < comm->nprocs; p++) displs[p] = off, off += counts[p];
    all.resize(displs.back() + counts.back());
  }
  MPI_Gatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE,
              0, world);
  if (comm->me != 0) return;
  global.assign(size_t(PER_NODE) * global_cells[0] * global_cells[1] * global_cells[2], 0.0);
  for (int p = 0; p < comm->nprocs; p++) {
    const int *b = &blocks[6 * p];
    size_t m = displs[p];
    for (int k = 0; k < b[5]; k++)
      for (int j = 0; j < b[4]; j++)
        for (int i = 0; i < b[3]; i++) {
          const size_t gnode =
              (size_t(b[2] + k) * global_cells[1] + b[1] + j) * global_cells[0] + b[0] + i;
          std::copy(&all[m], &all[m] + PER_NODE, &global[PER_NODE * gnode]);
          m += PER_NODE;
        }
  }
}

void FixLbeD3Q19::write_restart(FILE *fp)
{
  std::vector<double> global;
  gather_global(global);
  if (comm->me != 0) return;
  const double header[5] = {RESTART_MAGIC, double(global_cells[0]), double(global_cells[1]),
                            double(global_cells[2]), double(collision_trt)};
  const size_t n_values = 5 + global.size();
  if (n_values * sizeof(double) > size_t(MAXSMALLINT))
    error->one(FLERR, "fix lbe_d3q19: fluid too large for a restart file ({} values)", n_values);
  int size = int(n_values * sizeof(double));
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(header, sizeof(double), 5, fp);
  fwrite(global.data(), sizeof(double), global.size(), fp);
}

void FixLbeD3Q19::restart(char *buf)
{
  constexpr int PER_NODE = Q + 4;
  const auto *values = reinterpret_cast<const double *>(buf);
  if (values[0] != RESTART_MAGIC)
    error->all(FLERR, "fix lbe_d3q19: restart file does not hold lbe_d3q19 fluid data");
  for (int d = 0; d < 3; d++)
    if (int(values[1 + d]) != global_cells[d])
      error->all(FLERR, "fix lbe_d3q19: restart file has {} x {} x {} nodes, this fix {} x {} x {}",
                 int(values[1]), int(values[2]), int(values[3]), global_cells[0], global_cells[1],
                 global_cells[2]);
  const double *global = values + 5;
  for (int k = 0; k < n[2]; k++)
    for (int j = 0; j < n[1]; j++)
      for (int i = 0; i < n[0]; i++) {
        const size_t gnode =
            (size_t(lo[2] + k) * global_cells[1] + lo[1] + j) * global_cells[0] + lo[0] + i;
        const double *v = global + PER_NODE * gnode;
        const int c = cell(i, j, k);
        const size_t node = (size_t(k) * n[1] + j) * n[0] + i;
        for (int q = 0; q < Q; q++) f[size_t(q) * ncell + c] = v[q];
        rho_node[node] = v[Q];
        for (int d = 0; d < 3; d++) u_node[d * rho_node.size() + node] = v[Q + 1 + d];
      }
}

/* ---------------------------------------------------------------------- */

double FixLbeD3Q19::memory_usage()
{
  return double(f.size() + fnew.size() + rho_node.size() + u_node.size() + node_force.size() +
                drag_cv.size() + drag_fp.size() + drag_interp.size() + drag_eps.size() +
                drag_cv_sum.size() + drag_beta.size() + drag_vbar.size() + drag_out.size() +
                drag_source.size()) *
             sizeof(double) +
         double(hydro_rows) * 6 * sizeof(double);
}

/* ----------------------------------------------------------------------
   VTK XML image data: one piece per rank (PREFIX.STEP.RANK.vti) and the parallel header
   PREFIX.STEP.pvti, cell data density and velocity u* in physical units
------------------------------------------------------------------------- */

void FixLbeD3Q19::write_vtk()
{
  const std::string base = vtk_prefix + "." + std::to_string(update->ntimestep);
  auto extent = [&](const int *first, const int *count) {
    return fmt::format("{} {} {} {} {} {}", first[0], first[0] + count[0], first[1],
                       first[1] + count[1], first[2], first[2] + count[2]);
  };
  const int zero[3] = {0, 0, 0};
  const std::string whole = extent(zero, global_cells);
  const std::string geometry =
      fmt::format("Origin=\"{} {} {}\" Spacing=\"{} {} {}\"", domain->boxlo[0], domain->boxlo[1],
                  domain->boxlo[2], dx, dx, dx);
  const std::string piece_file = base + "." + std::to_string(comm->me) + ".vti";
  FILE *fp = fopen(piece_file.c_str(), "w");
  if (!fp) error->one(FLERR, "fix lbe_d3q19: cannot write VTK file {}", piece_file);
  fprintf(fp, "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"0.1\">\n");
  fprintf(fp, "<ImageData WholeExtent=\"%s\" %s>\n<Piece Extent=\"%s\">\n<CellData>\n",
          whole.c_str(), geometry.c_str(), extent(lo, n).c_str());
  fprintf(fp, "<DataArray type=\"Float64\" Name=\"density\" format=\"ascii\">\n");
  for (size_t node = 0; node < rho_node.size(); node++)
    fprintf(fp, "%.10g\n", rho_node[node] * rho0);
  fprintf(fp, "</DataArray>\n<DataArray type=\"Float64\" Name=\"velocity\" "
              "NumberOfComponents=\"3\" format=\"ascii\">\n");
  const double speed = dx / dt_fluid;
  for (size_t node = 0; node < rho_node.size(); node++)
    fprintf(fp, "%.10g %.10g %.10g\n", u_node[node] * speed, u_node[rho_node.size() + node] * speed,
            u_node[2 * rho_node.size() + node] * speed);
  fprintf(fp, "</DataArray>\n</CellData>\n</Piece>\n</ImageData>\n</VTKFile>\n");
  fclose(fp);

  int block[6] = {lo[0], lo[1], lo[2], n[0], n[1], n[2]};
  std::vector<int> blocks(6 * comm->nprocs);
  MPI_Gather(block, 6, MPI_INT, blocks.data(), 6, MPI_INT, 0, world);
  if (comm->me != 0) return;
  const std::string header = base + ".pvti";
  fp = fopen(header.c_str(), "w");
  if (!fp) error->one(FLERR, "fix lbe_d3q19: cannot write VTK file {}", header);
  fprintf(fp, "<?xml version=\"1.0\"?>\n<VTKFile type=\"PImageData\" version=\"0.1\">\n");
  fprintf(fp, "<PImageData WholeExtent=\"%s\" GhostLevel=\"0\" %s>\n<PCellData>\n", whole.c_str(),
          geometry.c_str());
  fprintf(fp, "<PDataArray type=\"Float64\" Name=\"density\"/>\n<PDataArray type=\"Float64\" "
              "Name=\"velocity\" NumberOfComponents=\"3\"/>\n</PCellData>\n");
  const std::string stem = base.substr(base.find_last_of('/') + 1);
  for (int p = 0; p < comm->nprocs; p++)
    fprintf(fp, "<Piece Extent=\"%s\" Source=\"%s.%d.vti\"/>\n",
            extent(&blocks[6 * p], &blocks[6 * p + 3]).c_str(), stem.c_str(), p);
  fprintf(fp, "</PImageData>\n</VTKFile>\n");
  fclose(fp);
}
