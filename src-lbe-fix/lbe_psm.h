/* -*- c++ -*- ----------------------------------------------------------
   lammps-mca: D3Q19 lattice Boltzmann
   Partially saturated cells (Noble & Torczynski 1998), the resolved coupling of the fluid to
   moving solid spheres, in lattice units: the solid fraction of a lattice cell covered by a
   sphere, the weighting B(eps, tau), and the node correction that blends the fluid collision
   with a bounce-back of the non-equilibrium part relative to the solid velocity.
------------------------------------------------------------------------- */

#ifndef LMP_LBE_PSM_H
#define LMP_LBE_PSM_H

#include "lbe_d3q19_lattice.h"

#include <cmath>

namespace LAMMPS_NS {
namespace D3Q19 {

// Noble-Torczynski weighting: B = eps (tau - 1/2) / ((1 - eps) + (tau - 1/2)), 0 in fluid, 1 in
// fully covered cells
inline double psm_weight(double eps, double tau)
{
  const double t = tau - 0.5;
  return eps * t / ((1.0 - eps) + t);
}

// volume fraction of the unit cell centred at offset d (cell centre minus sphere centre, in
// lattice spacings) inside a sphere of radius R: exactly 0 or 1 when the cell lies wholly
// outside/inside, otherwise the fraction of k^3 sub-cell centres inside (error of a cut cell
// <~ 1/k; on the sphere's total volume the errors of the cut cells largely cancel)
inline double cell_solid_fraction(const double *d, double R, int k)
{
  constexpr double half_diagonal = 0.86602540378443865;    // sqrt(3)/2
  const double dist = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (dist >= R + half_diagonal) return 0.0;
  if (dist <= R - half_diagonal) return 1.0;
  const double h = 1.0 / k, R2 = R * R;
  int inside = 0;
  for (int a = 0; a < k; a++) {
    const double x = d[0] - 0.5 + (a + 0.5) * h;
    for (int b = 0; b < k; b++) {
      const double y = d[1] - 0.5 + (b + 0.5) * h;
      const double xy2 = x * x + y * y;
      for (int c = 0; c < k; c++) {
        const double z = d[2] - 0.5 + (c + 0.5) * h;
        if (xy2 + z * z < R2) inside++;
      }
    }
  }
  return double(inside) / (k * k * k);
}

// PSM correction of one node (Noble & Torczynski 1998, with the collision weighted by 1 - B):
//   N_q <- N_q - (1 - B) Omega_q^fluid + B Omega_q^s + dN_q (exact-difference forcing),
//   Omega_q^s = [N_qbar - N_qbar^eq(rho, u)] - [N_q - N_q^eq(rho, u_s)].
// fout holds the fluid-only result N_q - Omega_q^fluid + dN_q; this adds
// B (Omega_q^fluid + Omega_q^s) to it.  fin: pulled populations of the node (fin[q][i]).
// Returns in momentum the momentum the solid gave the fluid, sum_q c_q of the correction (mass
// is unchanged: sum_q of the correction is zero).
inline void psm_correct(const double *const *fin, double *const *fout, int i, Relaxation r,
                        double B, const double *us, double *momentum)
{
  double f[Q], rho, j[3];
  for (int q = 0; q < Q; q++) f[q] = fin[q][i];
  moments(f, rho, j);
  const double u[3] = {j[0] / rho, j[1] / rho, j[2] / rho};
  double feq[Q], feq_solid[Q];
  for (int q = 0; q < Q; q++) {
    feq[q] = equilibrium(q, rho, u);
    feq_solid[q] = equilibrium(q, rho, us);
  }
  momentum[0] = momentum[1] = momentum[2] = 0.0;
  auto add = [&](int q, double delta) {
    fout[q][i] += delta;
    for (int d = 0; d < 3; d++) momentum[d] += c[q][d] * delta;
  };
  // rest population: Omega^s_0 = feq_0(u_s) - feq_0(u)
  add(0, B * (r.plus * (f[0] - feq[0]) + feq_solid[0] - feq[0]));
  for (int q = 1; q < Q; q += 2) {
    const int qbar = q + 1;
    const double sym = 0.5 * (f[q] + f[qbar] - feq[q] - feq[qbar]);
    const double anti = 0.5 * (f[q] - f[qbar] - feq[q] + feq[qbar]);
    const double fluid_q = r.plus * sym + r.minus * anti;    // Omega^fluid_q
    const double fluid_qbar = r.plus * sym - r.minus * anti;
    const double solid_q = (f[qbar] - feq[qbar]) - (f[q] - feq_solid[q]);
    const double solid_qbar = (f[q] - feq[q]) - (f[qbar] - feq_solid[qbar]);
    add(q, B * (fluid_q + solid_q));
    add(qbar, B * (fluid_qbar + solid_qbar));
  }
}

}    // namespace D3Q19
}    // namespace LAMMPS_NS

#endif
