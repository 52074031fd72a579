/* -*- c++ -*- ----------------------------------------------------------
   lammps-mca: D3Q19 lattice Boltzmann
   Unresolved coupling: the drag law for automata smaller than a lattice cell and the
   trilinear stencil that interpolates fluid fields to an automaton and spreads its volume and
   its reaction force back onto the same nodes (same weights both ways: momentum balances).
------------------------------------------------------------------------- */

#ifndef LMP_LBE_DRAG_H
#define LMP_LBE_DRAG_H

#include <algorithm>
#include <cmath>

namespace LAMMPS_NS {
namespace LbeDrag {

// Gidaspow (1994): Ergun (1952) below porosity 0.8, Wen & Yu (1966) above, as the coefficient
// C of the drag F = C V_p (u - v) on one particle of diameter d (C = beta / (1 - eps), beta the
// momentum exchange coefficient per unit volume of the mixture); u - v interstitial, |u - v| = w.
//   eps < 0.8:  C = 150 (1 - eps) mu / (eps d^2) + 1.75 rho w / d
//   eps >= 0.8: C = 3/4 C_D eps rho w / d eps^-2.65, C_D = 24/Re (1 + 0.15 Re^0.687) (Re < 1000)
//               or 0.44, Re = eps rho d w / mu (single sphere, eps -> 1: Schiller-Naumann)
inline double gidaspow_coefficient(double eps, double rho, double mu, double d, double w)
{
  if (eps < 0.8) return 150.0 * (1.0 - eps) * mu / (eps * d * d) + 1.75 * rho * w / d;
  const double Re = eps * rho * d * w / mu;
  const double swarm = std::pow(eps, -2.65);
  if (Re < 1000.0)    // 3/4 (24/Re) eps rho w / d written without dividing by w
    return 18.0 * mu / (d * d) * (1.0 + 0.15 * std::pow(Re, 0.687)) * swarm;
  return 0.75 * 0.44 * eps * rho * w / d * swarm;
}

// trilinear stencil of a point at lattice coordinate s (node g sits at g + 1/2) in one
// dimension: nodes g0 and g0 + 1 with weights 1 - t, t; in a dimension with walls (not
// periodic, N nodes) a node outside 0..N-1 is replaced by the nearest inside one
struct Stencil1 {
  int g[2];
  double w[2];
};
inline Stencil1 stencil1(double s, bool periodic, int N)
{
  const double t0 = s - 0.5;
  const int g0 = int(std::floor(t0));
  const double t = t0 - g0;
  Stencil1 st{{g0, g0 + 1}, {1.0 - t, t}};
  if (!periodic)
    for (int &g : st.g) g = std::min(std::max(g, 0), N - 1);
  return st;
}

// derivative stencil in one dimension (per lattice spacing): nodes g0, g0 + 1 of the cell the
// point lies in, weights -1, +1; next to a wall (not periodic) the cell is shifted inside, so
// a point within half a spacing of the wall takes the gradient of the first interior cell
inline Stencil1 gradient1(double s, bool periodic, int N)
{
  int g0 = int(std::floor(s - 0.5));
  if (!periodic) g0 = std::min(std::max(g0, 0), N - 2);
  if (N < 2 && !periodic) return {{0, 0}, {0.0, 0.0}};    // one node: no gradient
  return {{g0, g0 + 1}, {-1.0, 1.0}};
}

}    // namespace LbeDrag
}    // namespace LAMMPS_NS

#endif
