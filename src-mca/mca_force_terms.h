/* -*- c++ -*- ----------------------------------------------------------
   lammps-mca: Movable Cellular Automata for LAMMPS

   The MCA pair interaction term by term (doc/mca_theory.rst), as small functions
   on plain data so that unit tests can call each one alone.  Convention:
   n = (x_j - x_i)/r points from i to j; every force returned is the force on i
   (the force on j is its negative); dv = v_j - v_i.
------------------------------------------------------------------------- */

#ifndef LMP_MCA_FORCE_TERMS_H
#define LMP_MCA_FORCE_TERMS_H

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace LAMMPS_NS {
namespace MCA {

using Vec3 = Eigen::Vector3d;

// Hooke central force of a bond: k (r - r0) n, attractive in tension
inline Vec3 hooke_force(double k, double r, double r0, const Vec3 &n)
{
  return k * (r - r0) * n;
}
inline double hooke_energy(double k, double r, double r0)
{
  return 0.5 * k * (r - r0) * (r - r0);
}

// unbonded contact: repulsive only, defined by the radius sum: min(0, k (r - Ri - Rj)) n
inline Vec3 contact_force(double k, double r, double radsum, const Vec3 &n)
{
  return std::min(0.0, k * (r - radsum)) * n;
}

// linear normal dashpot: eta_n ((v_j - v_i).n) n
inline Vec3 normal_damping(double eta_n, const Vec3 &dv, const Vec3 &n)
{
  return eta_n * dv.dot(n) * n;
}

// tangential velocity of j's surface relative to i's at the contact point:
// dv - (q_i w_i + q_j w_j) x n, projected on the tangent plane (q_i, q_j: lever arms)
inline Vec3 tangential_slip_velocity(const Vec3 &dv, const Vec3 &w_i, const Vec3 &w_j, double q_i,
                                     double q_j, const Vec3 &n)
{
  const Vec3 slip = dv - (q_i * w_i + q_j * w_j).cross(n);
  return slip - slip.dot(n) * n;
}

// tangential viscous force (eta / r) dv_t; sign fixed so that its power is <= 0
inline Vec3 viscous_force(double eta, double r, const Vec3 &dv_t)
{
  return (eta / r) * dv_t;
}

// keep the shear-angle history in the current tangent plane with unchanged magnitude
inline void rotate_history(Vec3 &gamma, const Vec3 &n)
{
  const double before = gamma.norm();
  if (before == 0.0) return;
  gamma -= gamma.dot(n) * n;
  const double after = gamma.norm();
  gamma = (after > 0.0) ? Vec3(gamma * (before / after)) : Vec3::Zero();
}

// shear-angle rate dGamma/dt = (2/r_ref) dv_t: the article's w_i + w_j - 2 w_ij for equal
// radii, with the pair's reference length r_ref (bond: r0, contact: R_i + R_j) in place of
// the current r, so that the shear spring below is exactly conservative
inline Vec3 shear_angle_rate(double r_ref, const Vec3 &dv_t)
{
  return (2.0 / r_ref) * dv_t;
}

// shear force g Gamma: a tangential spring of stiffness 2g/r_ref on the slip s = Gamma r_ref/2
inline Vec3 shear_force(double g, const Vec3 &gamma)
{
  return g * gamma;
}
inline double shear_energy(double g, double r_ref, const Vec3 &gamma)
{
  return 0.25 * g * r_ref * gamma.squaredNorm();
}

// volume strain of one bond: (r - r0) / r0; xi_i = sum / (D M_i), D = 3
inline double bond_strain(double r, double r0)
{
  return (r - r0) / r0;
}
constexpr double DIMENSION = 3.0;
constexpr double PI = 3.14159265358979323846;

// per-atom volume scale A_i = 2 pi R_i^3 (= S r0 for equal spheres, S = pi R^2, r0 = 2R)
inline double volume_scale(double radius)
{
  return 2.0 * PI * radius * radius * radius;
}

// pressure of automaton i: P_i = -chi xi_i, xi_i = strain_sum / (D M_i); 0 without bonds
inline double automaton_pressure(double chi, double strain_sum, int nbonded)
{
  return nbonded > 0 ? -chi * strain_sum / (DIMENSION * nbonded) : 0.0;
}

// energy-consistent volume force of a bonded pair: -(P_i A_i + P_j A_j) / r0 n
inline Vec3 volume_force(double PA_i, double PA_j, double r0, const Vec3 &n)
{
  return -(PA_i + PA_j) / r0 * n;
}
// E_vol,i = 1/2 chi D M_i A_i xi_i^2
inline double volume_energy(double chi, double area_i, double strain_sum, int nbonded)
{
  if (nbonded == 0 || chi == 0.0) return 0.0;
  const double xi = strain_sum / (DIMENSION * nbonded);
  return 0.5 * chi * DIMENSION * nbonded * area_i * xi * xi;
}

// stiffnesses of the relative rotation of a pair: a bond bends like an elastic cylinder of
// radius R (k_b = bend k R^2 / 4: E I / L with k = E S / L, I = S R^2 / 4) and twists with
// k_t = twist (2 g / r0) R^2 / 2 (G J / L with the shear stiffness 2 g / r0 = G S / L,
// J = S R^2 / 2); a contact's rolling spring is k_r = 2.25 k mu_r^2 R*^2 (Ai et al. 2011)
inline double bending_stiffness(double bend, double k, double R2)
{
  return 0.25 * bend * k * R2;
}
inline double twisting_stiffness(double twist, double g, double r0, double R2)
{
  return twist * (2.0 * g / r0) * R2 * 0.5;
}
inline double rolling_stiffness(double mu_r, double k, double reff)
{
  return 2.25 * k * mu_r * mu_r * reff * reff;
}

// rolling friction of a contact (elastic-plastic spring, Ai et al. 2011): the tangential part of
// the relative rotation (dw = w_j - w_i, rate over dt) is integrated into `rolling`, kept in
// the tangent plane, and loads k_r = rolling_stiffness(mu_r, k, reff) up to the cap
// mu_r reff |F_n|, where it slides (the history reset to the capped couple); returns the
// couple on i
inline Vec3 rolling_friction_couple(double mu_r, double k, double reff, double fn, const Vec3 &dw,
                                    const Vec3 &n, double dt, Vec3 &rolling)
{
  rotate_history(rolling, n);
  rolling += (dw - dw.dot(n) * n) * dt;
  const double k_roll = rolling_stiffness(mu_r, k, reff);
  Vec3 couple = k_roll * rolling;
  const double cap = mu_r * reff * fn, moment = couple.norm();
  if (moment > cap) {
    couple *= cap / moment;
    rolling = couple / k_roll;
  }
  return couple;
}

// mean stress, second invariant J2 of the deviator and von Mises stress sqrt(3 J2) of a
// symmetric tensor (xx yy zz xy xz yz)
inline double mean_stress(const double *s)
{
  return (s[0] + s[1] + s[2]) / 3.0;
}
inline double deviator_J2(const double *s)
{
  const double m = mean_stress(s);
  const double dxx = s[0] - m, dyy = s[1] - m, dzz = s[2] - m;
  return 0.5 * (dxx * dxx + dyy * dyy + dzz * dzz) + s[3] * s[3] + s[4] * s[4] + s[5] * s[5];
}
inline double von_mises_stress(const double *s)
{
  return std::sqrt(3.0 * deviator_J2(s));
}

// largest and smallest principal stresses of a symmetric tensor (xx yy zz xy xz yz): the
// eigenvalues of the 3x3 matrix in closed form (trigonometric solution of its characteristic
// cubic in terms of the deviator's invariants J2 and J3)
inline void principal_stress_range(const double *s, double &s_max, double &s_min)
{
  const double m = mean_stress(s), J2 = deviator_J2(s);
  const double dxx = s[0] - m, dyy = s[1] - m, dzz = s[2] - m;
  if (J2 <= 0.0) {
    s_max = s_min = m;
    return;
  }
  const double J3 = dxx * (dyy * dzz - s[5] * s[5]) - s[3] * (s[3] * dzz - s[5] * s[4]) +
                    s[4] * (s[3] * s[5] - dyy * s[4]);
  // Lode angle theta in [0, pi/3]: cos(3 theta) = (3 sqrt(3) / 2) J3 / J2^(3/2)
  const double c3 = std::max(-1.0, std::min(1.0, 1.5 * std::sqrt(3.0) * J3 / (J2 * std::sqrt(J2))));
  const double theta = std::acos(c3) / 3.0, radius = 2.0 * std::sqrt(J2 / 3.0);
  s_max = m + radius * std::cos(theta);
  s_min = m + radius * std::cos(theta + 2.0 * PI / 3.0);
}

// Mohr-Coulomb envelope with a tension cut-off, principal stresses s_max >= s_min (tension
// positive): failure when s_max >= sigma_t, or when the largest shear stress (s_max - s_min)/2
// reaches c cos(phi) - sin(phi) (s_max + s_min)/2 (uniaxial compressive strength
// 2 c cos(phi) / (1 - sin(phi))); cos(phi) and sin(phi) given
inline bool mohr_coulomb_exceeded(double s_max, double s_min, double sigma_t, double cohesion,
                                  double cos_phi, double sin_phi)
{
  if (s_max >= sigma_t) return true;
  return 0.5 * (s_max - s_min) >= cohesion * cos_phi - sin_phi * 0.5 * (s_max + s_min);
}

// true when no principal stresses with this mean stress and deviator invariant J2 can meet
// the Mohr-Coulomb envelope with cut-off: for any Lode angle s_max <= m + 2 sqrt(J2/3),
// (s_max - s_min)/2 <= sqrt(J2) and (s_max + s_min)/2 <= m + sqrt(J2/3)/2 (a cheap test before
// the principal stresses)
inline bool mohr_coulomb_surely_safe(double mean, double J2, double sigma_t, double cohesion,
                                     double cos_phi, double sin_phi)
{
  const double root = std::sqrt(J2), third = std::sqrt(J2 / 3.0);
  return mean + 2.0 * third < sigma_t && root < cohesion * cos_phi - sin_phi * (mean + 0.5 * third);
}

// torque on the automaton with lever arm q from tangential force f_t on i: q n x f_t
inline Vec3 contact_torque(double q, const Vec3 &n, const Vec3 &f_t)
{
  return q * n.cross(f_t);
}

// Coulomb cap |F_t| <= mu |F_n| on the total tangential force (elastic + viscous), as
// LAMMPS gran/hooke/history; when sliding, the history is reset to the elastic part of
// the capped force.  Returns true if the contact slides.
inline bool coulomb_cap(double mu, double fn_magnitude, double g, const Vec3 &f_viscous,
                        Vec3 &gamma, Vec3 &f_tangential)
{
  const double cap = mu * fn_magnitude;
  const double ft = f_tangential.norm();
  if (ft <= cap || ft == 0.0) return false;
  f_tangential *= cap / ft;
  if (g > 0.0) gamma = (f_tangential - f_viscous) / g;
  return true;
}

}    // namespace MCA
}    // namespace LAMMPS_NS

#endif
