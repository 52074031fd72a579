/* ----------------------------------------------------------------------
   lammps-mca: fix lbe_d3q19, couple drag (see lbe_coupling_drag.h)
------------------------------------------------------------------------- */

#include "lbe_coupling_drag.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_lbe_d3q19.h"
#include "lbe_drag.h"
#include "mca_compat.h"
#include "modify.h"
#include "neighbor.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;

namespace {
constexpr double PI = 3.14159265358979323846;
}

/* ---------------------------------------------------------------------- */

LbeCouplingDrag::LbeCouplingDrag(LAMMPS *lmp, FixLbeD3Q19 &fix, bool pressure, bool displace,
                                 bool implicit, double drag_viscosity)
    : LbeCoupling(lmp, fix), pressure(pressure), displace(displace), implicit(implicit),
      drag_viscosity(drag_viscosity)
{
  fix.node_force.assign(3 * fix.nodes(), 0.0);
}

/* ----------------------------------------------------------------------
   the 8 nodes around an automaton lie within dx of it in each dimension (LAMMPS's brick
   communication takes ghosts by the distance per dimension); the pressure-gradient stencil
   of an automaton next to a wall reaches 1.5 dx; atoms drift skin/2
------------------------------------------------------------------------- */

void LbeCouplingDrag::check_setup()
{
  if (!comm->ghost_velocity)
    error->all(FLERR,
               "fix lbe_d3q19 couple drag requires ghost velocities: use comm_modify vel yes");
  const bool wall_gradient = pressure && fix.has_walls();
  const double needed = (wall_gradient ? 1.5 : 1.0) * fix.units.dx + 0.5 * neighbor->skin;
  if (comm->get_comm_cutoff() < needed)
    error->all(FLERR,
               "fix lbe_d3q19 couple drag: ghost cutoff {} is less than {}dx + skin/2 = "
               "{}{}; use comm_modify cutoff {}",
               comm->get_comm_cutoff(), wall_gradient ? "1.5 " : "", needed,
               wall_gradient ? " (pressure gradient next to a wall)" : "", needed);
  find_free_automata();
}

/* ----------------------------------------------------------------------
   implicit yes: the automata whose velocity answers their forces within a step - those a
   per-atom time integrator moves (fix nve/sphere, nve, nvt, ...) unless a fix prescribes their
   motion (move), joins them into bodies (rigid, poems) or holds them (setforce, freeze,
   aveforce); the others (a fixed bed, a filter layer, a tool) keep the explicit exchange.
   Forces that post_force fixes defined after this one add are not in v_pred
------------------------------------------------------------------------- */

void LbeCouplingDrag::find_free_automata()
{
  free_bits = held_bits = 0;
  if (!implicit) return;
  int self = 0;
  for (int k = 0; k < modify->nfix; k++) {
    const Fix *other = modify->fix[k];
    if (other == &fix) self = k;
    const std::string style = other->style;
    bool holds = false;
    for (const char *pattern : {"^move", "^rigid", "^poems", "^setforce", "^freeze", "^aveforce"})
      holds = holds || utils::strmatch(style, pattern);
    if (holds)
      held_bits |= other->groupbit;
    else if (other->time_integrate)
      free_bits |= other->groupbit;
  }
  for (int k = self + 1; k < modify->nfix; k++) {
    if (!(modify->fmask[k] & FixConst::POST_FORCE)) continue;
    int shared = 0, shared_any = 0;
    for (int i = 0; i < atom->nlocal && !shared; i++)
      shared = responds(i) && (atom->mask[i] & modify->fix[k]->groupbit);
    MPI_Allreduce(&shared, &shared_any, 1, MPI_INT, MPI_MAX, world);
    if (shared_any && comm->me == 0)
      error->warning(FLERR,
                     "fix lbe_d3q19 couple drag implicit yes: fix {} ({}) is defined after fix {} "
                     "and adds its forces later in each step, so the implicit drag does not "
                     "see them (a settling automaton would lag behind its terminal velocity); "
                     "define it before fix {}",
                     modify->fix[k]->id, modify->fix[k]->style, fix.id, fix.id);
  }
}

bool LbeCouplingDrag::responds(int i) const
{
  return (atom->mask[i] & free_bits) && !(atom->mask[i] & held_bits);
}

/* ----------------------------------------------------------------------
   the 8 nodes around atom i (owned or ghost) and their weights: local node indices, -1 for
   nodes this rank does not own; false if it touches none of them for sure.  rates (value
   stencil only): the weights' rates of change v . grad w from the atom's velocity.  value
   (value stencil only): also keeps the weights per dimension and where the gradient stencil
   of a dimension has the same nodes (density_gradient)
------------------------------------------------------------------------- */

bool LbeCouplingDrag::stencil(int i, long *nodes, double *weights, int gradient_dim, double *rates,
                              Stencil *value) const
{
  const double dx = fix.units.dx;
  // ghost copies farther than 2 dx from this sub-domain touch none of its nodes (the gradient
  // stencil of an automaton next to a wall reaches 1.5 dx)
  for (int d = 0; d < 3; d++)
    if (atom->x[i][d] < domain->sublo[d] - 2.0 * dx || atom->x[i][d] > domain->subhi[d] + 2.0 * dx)
      return false;
  LbeDrag::Stencil1 st[3];
  for (int d = 0; d < 3; d++) {
    const double s = (atom->x[i][d] - domain->boxlo[d]) / dx;
    st[d] = d == gradient_dim ? LbeDrag::gradient1(s, domain->periodicity[d], fix.global_cells[d])
                              : LbeDrag::stencil1(s, domain->periodicity[d], fix.global_cells[d]);
    if (value) {
      const LbeDrag::Stencil1 g =
          LbeDrag::gradient1(s, domain->periodicity[d], fix.global_cells[d]);
      value->same_cell[d] = g.g[0] == st[d].g[0] && g.g[1] == st[d].g[1];
      value->axis[d][0] = st[d].w[0];
      value->axis[d][1] = st[d].w[1];
    }
  }
  int m = 0;
  for (int c = 0; c < 2; c++)
    for (int b = 0; b < 2; b++)
      for (int a = 0; a < 2; a++, m++) {
        const int l[3] = {st[0].g[a] - fix.lo[0], st[1].g[b] - fix.lo[1], st[2].g[c] - fix.lo[2]};
        const bool mine = l[0] >= 0 && l[0] < fix.n[0] && l[1] >= 0 && l[1] < fix.n[1] &&
                          l[2] >= 0 && l[2] < fix.n[2];
        nodes[m] = mine ? long(fix.node_index(l[0], l[1], l[2])) : -1;
        weights[m] = st[0].w[a] * st[1].w[b] * st[2].w[c];
        if (rates) {
          // d w / d x_d: the weight of the other two dimensions, -1/dx or +1/dx in this one
          const double *v = atom->v[i];
          rates[m] = ((a ? v[0] : -v[0]) * st[1].w[b] * st[2].w[c] +
                      (b ? v[1] : -v[1]) * st[0].w[a] * st[2].w[c] +
                      (c ? v[2] : -v[2]) * st[0].w[a] * st[1].w[b]) /
                     dx;
        }
      }
  return true;
}

/* ----------------------------------------------------------------------
   before the collision: porosity, drag coefficients, and the per-node beta and vbar
------------------------------------------------------------------------- */

void LbeCouplingDrag::map(bool first)
{
  build_stencils();
  porosity();
  interpolate();
  drag_coefficients(first);
  node_drag_inputs();
}

// this rank's part of the gradient of the density's trilinear interpolant along d at atom i
// (per dx): on the nodes of its value stencil (weights -1, +1 along d, the value weights
// across, multiplied in the same order as stencil() does), or next to a wall on the gradient
// stencil's own nodes
double LbeCouplingDrag::density_gradient(const Stencil &st, int i, int d) const
{
  const auto &rho_node = fix.node_density();
  double sum = 0.0;
  if (!st.same_cell[d]) {
    long nodes[8];
    double weights[8];
    stencil(i, nodes, weights, d);
    for (int m = 0; m < 8; m++)
      if (nodes[m] >= 0) sum += weights[m] * rho_node[nodes[m]];
    return sum;
  }
  int m = 0;
  for (int c = 0; c < 2; c++)
    for (int b = 0; b < 2; b++)
      for (int a = 0; a < 2; a++, m++) {
        if (st.nodes[m] < 0) continue;
        const int corner[3] = {a, b, c};
        double w[3];
        for (int e = 0; e < 3; e++)
          w[e] = e == d ? (corner[e] ? 1.0 : -1.0) : st.axis[e][corner[e]];
        sum += w[0] * w[1] * w[2] * rho_node[st.nodes[m]];
      }
  return sum;
}

// the automata's stencils of this fluid step (nothing here for atoms out of the group or
// touching none of this rank's nodes)
void LbeCouplingDrag::build_stencils()
{
  const int nall = atom->nlocal + atom->nghost;
  stencils.resize(nall);
  for (int i = 0; i < nall; i++) {
    Stencil &st = stencils[i];
    st.touches = (atom->mask[i] & fix.groupbit) &&
                 stencil(i, st.nodes, st.weights, -1, displace ? st.rates : nullptr, &st);
    // a ghost copy beyond half a cell of the sub-domain touches none of its nodes (unless a
    // gradient stencil next to a wall takes other nodes): nothing to do for it
    if (st.touches && std::all_of(st.nodes, st.nodes + 8, [](long n) { return n < 0; }))
      st.touches = !(st.same_cell[0] && st.same_cell[1] && st.same_cell[2]);
    if (!st.touches) std::fill(st.nodes, st.nodes + 8, -1L);
  }
}

// porosity of the owned nodes, and the fluid mass the automata displace into them over the
// fluid step, -rho0 d eps/dt dt_f = rho0 dt_f sum V_p v . grad w / dx^3 (lattice units)
void LbeCouplingDrag::porosity()
{
  const size_t nodes = fix.nodes();
  const double cell_volume = fix.units.cell_volume(), dt = fix.units.dt;
  std::vector<double> solid(nodes, 0.0);
  if (displace) source.assign(nodes, 0.0);
  for (size_t i = 0; i < stencils.size(); i++) {
    const Stencil &st = stencils[i];
    if (!st.touches) continue;
    const double r = atom->radius[i], volume = 4.0 / 3.0 * PI * r * r * r;
    for (int m = 0; m < 8; m++) {
      if (st.nodes[m] < 0) continue;
      solid[st.nodes[m]] += st.weights[m] * volume;
      if (displace) source[st.nodes[m]] += st.rates[m] * volume * dt / cell_volume;
    }
  }
  eps_node.resize(nodes);
  min_raw_porosity = 1.0;
  for (size_t node = 0; node < nodes; node++) {
    const double eps = 1.0 - solid[node] / cell_volume;
    min_raw_porosity = std::min(min_raw_porosity, eps);
    eps_node[node] = std::max(eps, 0.0);
  }
}

// eps, u* and grad rho at each automaton: partial sums over this rank's nodes, then to the
// owners
void LbeCouplingDrag::interpolate()
{
  const size_t nodes = fix.nodes();
  const double speed = fix.units.speed();
  const auto &u_node = fix.node_velocity();
  const auto &rho_node = fix.node_density();
  // per local and ghost atom (nall, not the arrays' capacity nmax: only these are read until
  // the fluid step's forces)
  interp.assign(size_t(INTERP_WIDTH) * stencils.size(), 0.0);
  for (size_t i = 0; i < stencils.size(); i++) {
    const Stencil &st = stencils[i];
    if (!st.touches) continue;
    double *at = &interp[size_t(INTERP_WIDTH) * i];
    for (int m = 0; m < 8; m++) {
      if (st.nodes[m] < 0) continue;
      at[0] += st.weights[m] * eps_node[st.nodes[m]];
      for (int d = 0; d < 3; d++)
        at[1 + d] += st.weights[m] * u_node[d * nodes + st.nodes[m]] * speed;
      at[7] += st.weights[m] * rho_node[st.nodes[m]];
    }
    if (!pressure) continue;
    for (int d = 0; d < 3; d++) at[4 + d] += density_gradient(st, int(i), d);
  }
  comm_stage = STAGE_INTERPOLATE;
  MCACompat::reverse_comm_fix(comm, &fix);
}

// each owned automaton's drag coefficient C V_p (drag law at its interpolated porosity and
// slip) and pressure-gradient force, then both to its ghost copies
void LbeCouplingDrag::drag_coefficients(bool first)
{
  // the drag law's viscosity: the fluid's, or drag_viscosity (the soil's permeability, doc)
  const double mu = drag_viscosity > 0.0 ? drag_viscosity : fix.units.rho0 * fix.viscosity();
  // pressure gradient from grad rho (per dx, rho in units of rho0)
  const double pressure_scale = fix.units.pressure_gradient_from_lattice(D3Q19::CS2);
  const double dt_f = fix.units.dt;
  double **v = atom->v, **f = atom->f;
  const size_t nall = stencils.size();    // local + ghost, as interp
  cv.assign(nall, 0.0);
  fp.assign(3 * nall, 0.0);
  dv.assign(3 * nall, 0.0);
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & fix.groupbit)) continue;
    const double *at = &interp[size_t(INTERP_WIDTH) * i];
    const double eps = std::min(std::max(at[0], POROSITY_MIN), 1.0);
    double w2 = 0.0;
    for (int d = 0; d < 3; d++) {
      const double slip = at[1 + d] / eps - v[i][d];    // interstitial u* / eps
      w2 += slip * slip;
    }
    const double d_p = 2.0 * atom->radius[i], volume = PI / 6.0 * d_p * d_p * d_p;
    cv[i] = LbeDrag::gidaspow_coefficient(eps, fix.units.rho0, mu, d_p, std::sqrt(w2)) * volume;
    for (int d = 0; d < 3; d++) fp[3 * i + d] = -volume * pressure_scale * at[4 + d];
    pore_pressure(i, at[7]);
    if (!responds(i)) continue;
    // its response over the fluid step (header): c' = 2 m c / (2 m + c), v_pred = v +
    // F dt_f / (2 m), F its forces of this step so far (pair, earlier fixes) and the pressure
    // force
    const double m = atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]];
    cv[i] *= 2.0 * m / (2.0 * m + cv[i] * dt_f);
    for (int d = 0; d < 3; d++) dv[3 * i + d] = 0.5 * (f[i][d] + fp[3 * i + d]) * dt_f / m;
  }
  if (first) check_response();
  comm_stage = STAGE_DRAG_COEFFICIENT;
  MCACompat::forward_comm_fix(comm, &fix);
}

// per owned node: beta dt / rho0 and vbar (lattice units); body force on the fluid part and the
// reaction -w F_p / dx^3 of the pressure-gradient forces
void LbeCouplingDrag::node_drag_inputs()
{
  const size_t nodes = fix.nodes();
  const double cell_volume = fix.units.cell_volume(), speed = fix.units.speed();
  const double *body_accel = fix.body_acceleration();
  double **v = atom->v;
  std::vector<double> sum(nodes, 0.0), cv_v(3 * nodes, 0.0), reaction(3 * nodes, 0.0);
  for (size_t i = 0; i < stencils.size(); i++) {
    if (cv[i] == 0.0 || !stencils[i].touches) continue;
    const Stencil &st = stencils[i];
    for (int m = 0; m < 8; m++) {
      const long node = st.nodes[m];
      if (node < 0) continue;
      const double share = st.weights[m] * cv[i];
      sum[node] += share;
      for (int d = 0; d < 3; d++) {
        cv_v[d * nodes + node] += share * (v[i][d] + dv[3 * i + d]);
        reaction[d * nodes + node] -= st.weights[m] * fp[3 * i + d];
      }
    }
  }
  beta.assign(nodes, 0.0);
  vbar.assign(3 * nodes, 0.0);
  drag_out.assign(3 * nodes, 0.0);
  for (size_t node = 0; node < nodes; node++) {
    // -beta (u* / eps - vbar) = -(beta/eps) (u* - eps vbar): the kernel's form
    const double eps = std::max(eps_node[node], POROSITY_MIN);
    beta[node] = sum[node] / cell_volume * fix.units.dt / fix.units.rho0 / eps;
    for (int d = 0; d < 3; d++) {
      if (sum[node] > 0.0)
        vbar[d * nodes + node] = eps * cv_v[d * nodes + node] / sum[node] / speed;
      fix.node_force[d * nodes + node] = (eps_node[node] - 1.0) * fix.units.rho0 * body_accel[d] +
                                         reaction[d * nodes + node] / cell_volume;
    }
  }
  cv_sum.swap(sum);
}

/* ----------------------------------------------------------------------
   the pore pressure at automaton i's centre from its interpolated lattice density rho (units
   of rho0): gauge p - p0 = c_s^2 rho0 (rho - 1) (dx/dt_f)^2, and its excess over the
   hydrostatic pressure of the fluid's body force g through p0 at the box centre c,
   p - p0 - rho0 g . (x - c)
------------------------------------------------------------------------- */

void LbeCouplingDrag::pore_pressure(int i, double rho)
{
  const double speed = fix.units.speed(), rho0 = fix.units.rho0;
  const double gauge = D3Q19::CS2 * rho0 * speed * speed * (rho - 1.0);
  const double *g = fix.body_acceleration();
  double hydrostatic = 0.0;
  for (int d = 0; d < 3; d++)
    hydrostatic += rho0 * g[d] * (atom->x[i][d] - 0.5 * (domain->boxlo[d] + domain->boxhi[d]));
  fix.hydro[i][6] = gauge;
  fix.hydro[i][7] = gauge - hydrostatic;
}

/* ----------------------------------------------------------------------
   first fluid step of a run, implicit no: the drag on the automata is explicit over a fluid
   step, so an automaton must not relax to the fluid velocity within one: response time
   m / (C V_p) from the drag law at its porosity (in dense beds Ergun's C is ~15 x Stokes's).
   implicit yes: the automata that move freely respond in the implicit solve; held ones do not
   move
------------------------------------------------------------------------- */

void LbeCouplingDrag::check_response()
{
  check_cell_filling();
  if (implicit) return;
  double shortest = 1e300;
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & fix.groupbit) && atom->rmass && cv[i] > 0.0)
      shortest = std::min(shortest, atom->rmass[i] / cv[i]);
  double global_shortest = 0.0;
  MPI_Allreduce(&shortest, &global_shortest, 1, MPI_DOUBLE, MPI_MIN, world);
  if (comm->me == 0 && global_shortest < fix.units.dt)
    error->warning(FLERR,
                   "fix lbe_d3q19 couple drag: automaton response time m / (C V_p) = {:.4g} (drag "
                   "law at its porosity) is shorter than the fluid step {:.4g}: the drag on it is "
                   "unstable; use implicit yes, a smaller nevery, or a tau closer to 1/2 "
                   "(C V_p dt_f / m scales as tau - 1/2)",
                   global_shortest, fix.units.dt);
}

/* ----------------------------------------------------------------------
   first fluid step of a run: the automata are points smaller than a lattice cell; automata of
   several dx spread more solid volume onto a node than its cell holds (porosity < 0, set to 0)
------------------------------------------------------------------------- */

void LbeCouplingDrag::check_cell_filling()
{
  double lowest = 0.0, largest = 0.0, largest_local = 0.0;
  MPI_Allreduce(&min_raw_porosity, &lowest, 1, MPI_DOUBLE, MPI_MIN, world);
  if (lowest >= 0.0) return;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & fix.groupbit) largest_local = std::max(largest_local, atom->radius[i]);
  MPI_Allreduce(&largest_local, &largest, 1, MPI_DOUBLE, MPI_MAX, world);
  const std::string message = fmt::format(
      "fix lbe_d3q19 couple drag: the automata spread more solid volume onto a fluid node than "
      "its cell holds (porosity {:.3g}, taken as 0; largest automaton diameter {:.3g} dx).  The "
      "drag coupling treats automata as smaller than a lattice cell: use dx >= the automaton "
      "diameter, or couple psm for automata that span several nodes",
      lowest, 2.0 * largest / fix.units.dx);
  if (!fix.guard_warns()) error->all(FLERR, message);
  if (comm->me == 0) error->warning(FLERR, "{} (guard warn: the run goes on)", message);
}

/* ---------------------------------------------------------------------- */

void LbeCouplingDrag::prepare_row(D3Q19::Row &row, size_t node0)
{
  const size_t nodes = fix.nodes();
  row.beta = &beta[node0];
  if (displace) row.source = &source[node0];
  for (int d = 0; d < 3; d++) {
    row.force[d] = &fix.node_force[d * nodes + node0];
    row.vbar[d] = &vbar[d * nodes + node0];
    row.drag[d] = &drag_out[d * nodes + node0];
  }
}

/* ----------------------------------------------------------------------
   after the collision: each automaton's share of the drag its nodes applied (force from
   lattice units), partial sums reversed to the owners, plus its pressure-gradient force
------------------------------------------------------------------------- */

void LbeCouplingDrag::forces()
{
  const size_t nodes = fix.nodes();
  const double force_scale = fix.units.force_from_lattice();
  clear_hydro();
  for (size_t i = 0; i < stencils.size(); i++) {
    if (cv[i] == 0.0 || !stencils[i].touches) continue;
    const Stencil &st = stencils[i];
    double *h = fix.hydro[i];
    for (int m = 0; m < 8; m++) {
      const long node = st.nodes[m];
      if (node < 0 || cv_sum[node] <= 0.0) continue;
      const double share = -force_scale * st.weights[m] * cv[i] / cv_sum[node];
      for (int d = 0; d < 3; d++) h[d] += share * drag_out[d * nodes + node];
    }
  }
  comm_stage = STAGE_HYDRO;
  MCACompat::reverse_comm_fix(comm, &fix);
  // the pressure-gradient force, computed by the owner
  for (int i = 0; i < atom->nlocal; i++)
    for (int d = 0; d < 3; d++) fix.hydro[i][d] += fp[3 * i + d];
}

/* ----------------------------------------------------------------------
   reverse: the interpolation sums eps, u*, grad rho (STAGE_INTERPOLATE) or the hydrodynamic
   force and torque (STAGE_HYDRO); forward: C V_p and the pressure-gradient force
------------------------------------------------------------------------- */

int LbeCouplingDrag::pack_reverse_comm(int count, int first, double *buf)
{
  if (comm_stage != STAGE_INTERPOLATE) return LbeCoupling::pack_reverse_comm(count, first, buf);
  const double *at = &interp[size_t(INTERP_WIDTH) * first];
  for (int k = 0; k < INTERP_WIDTH * count; k++) buf[k] = at[k];
  return INTERP_WIDTH * count;
}

void LbeCouplingDrag::unpack_reverse_comm(int count, int *list, double *buf)
{
  if (comm_stage != STAGE_INTERPOLATE) {
    LbeCoupling::unpack_reverse_comm(count, list, buf);
    return;
  }
  int m = 0;
  for (int k = 0; k < count; k++) {
    double *at = &interp[size_t(INTERP_WIDTH) * list[k]];
    for (int d = 0; d < INTERP_WIDTH; d++) at[d] += buf[m++];
  }
}

int LbeCouplingDrag::pack_forward_comm(int count, int *list, double *buf)
{
  int m = 0;
  for (int k = 0; k < count; k++) {
    buf[m++] = cv[list[k]];
    for (int d = 0; d < 3; d++) buf[m++] = fp[3 * size_t(list[k]) + d];
    for (int d = 0; d < 3; d++) buf[m++] = dv[3 * size_t(list[k]) + d];
  }
  return m;
}

void LbeCouplingDrag::unpack_forward_comm(int count, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + count; i++) {
    cv[i] = buf[m++];
    for (int d = 0; d < 3; d++) fp[3 * size_t(i) + d] = buf[m++];
    for (int d = 0; d < 3; d++) dv[3 * size_t(i) + d] = buf[m++];
  }
}

/* ---------------------------------------------------------------------- */

double LbeCouplingDrag::memory_usage() const
{
  const size_t doubles = cv.capacity() + fp.capacity() + dv.capacity() + interp.capacity() +
                         eps_node.capacity() + cv_sum.capacity() + beta.capacity() +
                         vbar.capacity() + drag_out.capacity() + source.capacity();
  return double(doubles) * sizeof(double) + double(stencils.capacity()) * sizeof(Stencil);
}
