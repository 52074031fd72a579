/* ----------------------------------------------------------------------
   The MCA force terms of src-mca/mca_force_terms.h on their own, without LAMMPS: each term
   against its defining property - forces as the negative gradient of their energies (central
   differences, error O(h^2): relative 1e-6 with h = 1e-5), dissipative terms with a power
   <= 0, the tangential terms blind to rigid rotation, momentum and angular momentum balance
   of a pair, the Coulomb cap.  Conventions of the header: n = (x_j - x_i)/r, forces on i.
------------------------------------------------------------------------- */

#include "mca_force_terms.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <array>
#include <random>
#include <vector>

using namespace LAMMPS_NS;
using MCA::Vec3;

namespace {

constexpr double H = 1e-5;               // central-difference step
constexpr double GRADIENT_TOL = 1e-6;    // relative, O(H^2) with unit-sized coefficients

Vec3 random_vector(std::mt19937 &rng, double scale = 1.0)
{
  std::uniform_real_distribution<double> u(-scale, scale);
  return Vec3(u(rng), u(rng), u(rng));
}

// -dE/dx_i of a function of the positions, by central differences
template <typename Energy> Vec3 minus_gradient(Energy energy, std::vector<Vec3> x, int i)
{
  Vec3 g;
  for (int d = 0; d < 3; d++) {
    const double keep = x[i][d];
    x[i][d] = keep + H;
    const double up = energy(x);
    x[i][d] = keep - H;
    const double down = energy(x);
    x[i][d] = keep;
    g[d] = -(up - down) / (2.0 * H);
  }
  return g;
}

}    // namespace

/* ----------------------------------------------------------------------
   Hooke bond: the force on i is -dE/dx_i of 1/2 k (r - r0)^2, attractive in tension
------------------------------------------------------------------------- */

TEST(MCAForceTerms, HookeForceIsEnergyGradient)
{
  const double k = 3.7, r0 = 1.05;
  std::mt19937 rng(1);
  for (int trial = 0; trial < 20; trial++) {
    std::vector<Vec3> x = {random_vector(rng), random_vector(rng)};
    auto energy = [&](const std::vector<Vec3> &p) {
      return MCA::hooke_energy(k, (p[1] - p[0]).norm(), r0);
    };
    const double r = (x[1] - x[0]).norm();
    const Vec3 n = (x[1] - x[0]) / r;
    const Vec3 f = MCA::hooke_force(k, r, r0, n);
    EXPECT_LT((f - minus_gradient(energy, x, 0)).norm(), GRADIENT_TOL * (1.0 + f.norm()));
    if (r > r0) {
      EXPECT_GT(f.dot(n), 0.0);    // stretched: i pulled towards j
    }
  }
}

/* ----------------------------------------------------------------------
   unbonded contact: repulsive while r < R_i + R_j, zero from the radius sum on
------------------------------------------------------------------------- */

TEST(MCAForceTerms, ContactOnlyRepels)
{
  const Vec3 n(0.0, 0.6, 0.8);
  EXPECT_EQ(MCA::contact_force(10.0, 1.0, 1.0, n).norm(), 0.0);
  EXPECT_EQ(MCA::contact_force(10.0, 1.3, 1.0, n).norm(), 0.0);
  const Vec3 f = MCA::contact_force(10.0, 0.9, 1.0, n);
  EXPECT_NEAR(f.dot(n), -1.0, 1e-15);    // k (r - radsum) along n: i pushed away from j
}

/* ----------------------------------------------------------------------
   normal dashpot and tangential viscous force dissipate: the power of a pair's forces,
   F_i . v_i + F_j . v_j = -F_i . dv, is -eta_n (dv.n)^2 and -(eta/r) |dv_t|^2
------------------------------------------------------------------------- */

TEST(MCAForceTerms, DampingPowerIsNegative)
{
  std::mt19937 rng(2);
  const double eta_n = 0.7, eta = 1.3;
  for (int trial = 0; trial < 50; trial++) {
    const Vec3 n = random_vector(rng).normalized(), dv = random_vector(rng);
    const Vec3 w_i = random_vector(rng), w_j = random_vector(rng);
    const double r = 0.8 + 0.1 * trial / 50.0, q_i = 0.3 * r, q_j = r - q_i;
    const Vec3 fn = MCA::normal_damping(eta_n, dv, n);
    EXPECT_NEAR(-fn.dot(dv), -eta_n * dv.dot(n) * dv.dot(n), 1e-14);
    const Vec3 dv_t = MCA::tangential_slip_velocity(dv, w_i, w_j, q_i, q_j, n);
    EXPECT_NEAR(dv_t.dot(n), 0.0, 1e-14);
    const Vec3 ft = MCA::viscous_force(eta, r, dv_t);
    // power of the tangential force with the spins: contact-point velocities
    const Vec3 torque_i = MCA::contact_torque(q_i, n, ft),
               torque_j = MCA::contact_torque(q_j, n, ft);
    const double power = -ft.dot(dv) + torque_i.dot(w_i) + torque_j.dot(w_j);
    EXPECT_NEAR(power, -(eta / r) * dv_t.squaredNorm(), 1e-13);
    EXPECT_LE(power, 1e-15);
  }
}

/* ----------------------------------------------------------------------
   a pair rotating rigidly (v_j - v_i = w x r_ij, both spins w) has no slip
------------------------------------------------------------------------- */

TEST(MCAForceTerms, NoSlipUnderRigidRotation)
{
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; trial++) {
    const Vec3 w = random_vector(rng), rij = random_vector(rng);
    const double r = rij.norm(), q_i = 0.4 * r, q_j = r - q_i;
    const Vec3 n = rij / r, dv = w.cross(rij);
    EXPECT_LT(MCA::tangential_slip_velocity(dv, w, w, q_i, q_j, n).norm(), 1e-14);
  }
}

/* ----------------------------------------------------------------------
   the shear history follows the tangent plane with its magnitude kept; the shear spring
   g Gamma on the slip s = Gamma r_ref / 2 stores 1/2 (2 g / r_ref) |s|^2
------------------------------------------------------------------------- */

TEST(MCAForceTerms, ShearHistoryRotationAndSpring)
{
  std::mt19937 rng(4);
  for (int trial = 0; trial < 20; trial++) {
    Vec3 gamma = random_vector(rng);
    const double before = gamma.norm();
    const Vec3 n = random_vector(rng).normalized();
    MCA::rotate_history(gamma, n);
    EXPECT_NEAR(gamma.dot(n), 0.0, 1e-14);
    EXPECT_NEAR(gamma.norm(), before, 1e-14);
  }
  // the usual step: a history in the last tangent plane, the normal turned by a small angle
  // (normal part (gamma.n)^2/|gamma|^2 from 1e-12 to 1e-3); against the projection rescaled
  // to the old norm in long double, to a few units of round-off
  for (int trial = 0; trial < 40; trial++) {
    const Vec3 n_old = random_vector(rng).normalized();
    Vec3 gamma = random_vector(rng);
    gamma -= gamma.dot(n_old) * n_old;
    const double angle = std::pow(10.0, -6.0 + 4.5 * trial / 40.0);
    const Vec3 axis = n_old.cross(random_vector(rng)).normalized();
    const Vec3 n = (n_old + angle * axis).normalized();
    long double exact[3], exact_norm = 0.0L, before = 0.0L, normal = 0.0L;
    for (int d = 0; d < 3; d++) {
      before += (long double)gamma[d] * gamma[d];
      normal += (long double)gamma[d] * n[d];
    }
    for (int d = 0; d < 3; d++) {
      exact[d] = gamma[d] - normal * n[d];
      exact_norm += exact[d] * exact[d];
    }
    MCA::rotate_history(gamma, n);
    for (int d = 0; d < 3; d++)
      EXPECT_NEAR(gamma[d], double(exact[d] * std::sqrt(before / exact_norm)),
                  4e-16 * std::sqrt(double(before)))
          << "angle " << angle;
  }
  Vec3 zero = Vec3::Zero();
  MCA::rotate_history(zero, Vec3(1.0, 0.0, 0.0));
  EXPECT_EQ(zero.norm(), 0.0);

  // the spring as a function of the slip: F = -dE/ds on i when s is j's slip relative to i
  const double g = 2.5, r_ref = 1.1;
  const Vec3 dv_t(0.3, -0.2, 0.0), gamma = MCA::shear_angle_rate(r_ref, dv_t) * 0.01;
  const Vec3 s = gamma * r_ref / 2.0;
  EXPECT_LT((s - 0.01 * dv_t).norm(), 1e-16);    // Gamma integrates (2 / r_ref) dv_t
  const double e = MCA::shear_energy(g, r_ref, gamma);
  EXPECT_NEAR(e, 0.5 * (2.0 * g / r_ref) * s.squaredNorm(), 1e-16);
  EXPECT_LT((MCA::shear_force(g, gamma) - (2.0 * g / r_ref) * s).norm(), 1e-15);
}

/* ----------------------------------------------------------------------
   the volume force of bonded pairs is -grad of E_vol = sum_i 1/2 chi D M_i A_i xi_i^2 over
   a small bonded cluster with per-bond r0 and unequal radii (central, pairwise opposite)
------------------------------------------------------------------------- */

TEST(MCAForceTerms, VolumeForceIsEnergyGradient)
{
  std::mt19937 rng(5);
  const int N = 5;
  const double chi = 4.0;
  std::vector<Vec3> x;
  std::vector<double> radius;
  for (int i = 0; i < N; i++) {
    x.push_back(Vec3(i * 1.0, 0.2 * (i % 2), 0.0) + random_vector(rng, 0.05));
    radius.push_back(0.45 + 0.03 * i);
  }
  struct Bond {
    int i, j;
    double r0;
  };
  std::vector<Bond> bonds = {{0, 1, 0.0}, {1, 2, 0.0}, {2, 3, 0.0},
                             {3, 4, 0.0}, {0, 2, 0.0}, {1, 3, 0.0}};
  for (Bond &b : bonds) b.r0 = (x[b.j] - x[b.i]).norm() * (1.0 + 0.02 * (b.i + b.j % 3));
  auto strains = [&](const std::vector<Vec3> &p, std::vector<double> &sum, std::vector<int> &m) {
    sum.assign(N, 0.0);
    m.assign(N, 0);
    for (const Bond &b : bonds) {
      const double e = MCA::bond_strain((p[b.j] - p[b.i]).norm(), b.r0);
      sum[b.i] += e, sum[b.j] += e, m[b.i]++, m[b.j]++;
    }
  };
  auto energy = [&](const std::vector<Vec3> &p) {
    std::vector<double> sum;
    std::vector<int> m;
    strains(p, sum, m);
    double e = 0.0;
    for (int i = 0; i < N; i++)
      e += MCA::volume_energy(chi, MCA::volume_scale(radius[i]), sum[i], m[i]);
    return e;
  };
  std::vector<double> sum;
  std::vector<int> m;
  strains(x, sum, m);
  std::vector<Vec3> force(N, Vec3::Zero());
  for (const Bond &b : bonds) {
    const Vec3 rij = x[b.j] - x[b.i];
    const Vec3 n = rij / rij.norm();
    const double pa_i =
        MCA::automaton_pressure(chi, sum[b.i], m[b.i]) * MCA::volume_scale(radius[b.i]);
    const double pa_j =
        MCA::automaton_pressure(chi, sum[b.j], m[b.j]) * MCA::volume_scale(radius[b.j]);
    const Vec3 f = MCA::volume_force(pa_i, pa_j, b.r0, n);
    force[b.i] += f;
    force[b.j] -= f;
  }
  Vec3 total = Vec3::Zero();
  for (int i = 0; i < N; i++) {
    const Vec3 expected = minus_gradient(energy, x, i);
    EXPECT_LT((force[i] - expected).norm(), GRADIENT_TOL * (1.0 + expected.norm())) << "atom " << i;
    total += force[i];
  }
  EXPECT_LT(total.norm(), 1e-14);
  EXPECT_EQ(MCA::automaton_pressure(chi, 0.3, 0), 0.0);    // no bonds: no pressure
  EXPECT_EQ(MCA::volume_energy(chi, 1.0, 0.3, 0), 0.0);
}

/* ----------------------------------------------------------------------
   a pair's tangential force and its two torques conserve angular momentum:
   x_i x F + x_j x (-F) + M_i + M_j = 0 with lever arms q_i + q_j = r
------------------------------------------------------------------------- */

TEST(MCAForceTerms, TorquesConserveAngularMomentum)
{
  std::mt19937 rng(6);
  for (int trial = 0; trial < 20; trial++) {
    const Vec3 xi = random_vector(rng), xj = xi + random_vector(rng);
    const double r = (xj - xi).norm(), q_i = r * 0.3 / 0.8, q_j = r - q_i;
    const Vec3 n = (xj - xi) / r;
    Vec3 ft = random_vector(rng);
    ft -= ft.dot(n) * n;
    const Vec3 fn = 0.7 * n;
    const Vec3 L = xi.cross(fn + ft) + xj.cross(-(fn + ft)) + MCA::contact_torque(q_i, n, ft) +
                   MCA::contact_torque(q_j, n, ft);
    EXPECT_LT(L.norm(), 1e-14);
  }
}

/* ----------------------------------------------------------------------
   Coulomb cap: a sliding contact carries mu |F_n| exactly, and its history is reset to the
   elastic part of the capped force; a sticking one is left alone
------------------------------------------------------------------------- */

TEST(MCAForceTerms, CoulombCap)
{
  const double mu = 0.5, g = 4.0, fn = 2.0;
  const Vec3 f_viscous(0.1, 0.0, 0.0);
  Vec3 gamma(0.0, 1.0, 0.0);
  Vec3 ft = f_viscous + MCA::shear_force(g, gamma);    // |ft| ~ 4 > mu fn = 1
  EXPECT_TRUE(MCA::coulomb_cap(mu, fn, g, f_viscous, gamma, ft));
  EXPECT_NEAR(ft.norm(), mu * fn, 1e-15);
  EXPECT_LT((f_viscous + MCA::shear_force(g, gamma) - ft).norm(), 1e-15);

  Vec3 small_gamma(0.0, 0.1, 0.0);
  Vec3 ft_small = MCA::shear_force(g, small_gamma);    // 0.4 < 1
  const Vec3 kept = ft_small;
  EXPECT_FALSE(MCA::coulomb_cap(mu, fn, g, Vec3::Zero(), small_gamma, ft_small));
  EXPECT_EQ((ft_small - kept).norm(), 0.0);
}

/* ----------------------------------------------------------------------
   principal stresses in closed form against Eigen's iterative symmetric eigensolver, on random
   tensors and on degenerate ones (isotropic; two equal eigenvalues, where the Lode angle is at
   the end of its range); the Mohr-Coulomb envelope's uniaxial strengths
------------------------------------------------------------------------- */

TEST(MCAForceTerms, PrincipalStressRange)
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto check = [](const double *s) {
    Eigen::Matrix3d m;
    m << s[0], s[3], s[4], s[3], s[1], s[5], s[4], s[5], s[2];
    const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(m).eigenvalues();
    double s_max, s_min;
    MCA::principal_stress_range(s, s_max, s_min);
    const double scale = ev.cwiseAbs().maxCoeff();
    EXPECT_NEAR(s_max, ev[2], 1e-7 * scale);    // acos near its ends: ~sqrt(eps) relative
    EXPECT_NEAR(s_min, ev[0], 1e-7 * scale);
  };
  for (int trial = 0; trial < 1000; trial++) {
    double s[6];
    for (double &v : s) v = u(rng);
    check(s);
  }
  const double isotropic[6] = {-2, -2, -2, 0, 0, 0}, axial[6] = {3, 1, 1, 0, 0, 0},
               rotated_axial[6] = {2, 2, 1, 1, 0, 0};
  check(isotropic);
  check(axial);
  check(rotated_axial);
}

TEST(MCAForceTerms, MohrCoulombUniaxialStrengths)
{
  const double c = 10.0, phi = 30.0 * MCA::PI / 180.0, sigma_t = 4.0;
  // uniaxial compression (principal stresses 0, 0, -q): q_u = 2 c cos(phi) / (1 - sin(phi))
  const double q_u = 2.0 * c * std::cos(phi) / (1.0 - std::sin(phi));
  EXPECT_FALSE(MCA::mohr_coulomb_exceeded(0.0, -q_u * (1.0 - 1e-12), sigma_t, c, std::cos(phi),
                                          std::sin(phi)));
  EXPECT_TRUE(MCA::mohr_coulomb_exceeded(0.0, -q_u * (1.0 + 1e-12), sigma_t, c, std::cos(phi),
                                         std::sin(phi)));
  // uniaxial tension: the cut-off
  EXPECT_FALSE(MCA::mohr_coulomb_exceeded(sigma_t * (1.0 - 1e-12), 0.0, sigma_t, c, std::cos(phi),
                                          std::sin(phi)));
  EXPECT_TRUE(MCA::mohr_coulomb_exceeded(sigma_t, 0.0, sigma_t, c, std::cos(phi), std::sin(phi)));
  // triaxial compression at confinement p: sigma_1 = q_u + p (1 + sin phi)/(1 - sin phi)
  const double p = 7.0, sigma_1 = q_u + p * (1.0 + std::sin(phi)) / (1.0 - std::sin(phi));
  EXPECT_FALSE(MCA::mohr_coulomb_exceeded(-p, -sigma_1 * (1.0 - 1e-12), sigma_t, c, std::cos(phi),
                                          std::sin(phi)));
  EXPECT_TRUE(MCA::mohr_coulomb_exceeded(-p, -sigma_1 * (1.0 + 1e-12), sigma_t, c, std::cos(phi),
                                         std::sin(phi)));
}

// the invariant bounds never call a stress state safe that meets the envelope, and call most
// many states inside it safe (else they would save nothing)
TEST(MCAForceTerms, MohrCoulombSafeBoundIsConservative)
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double sigma_t = 0.4, c = 1.0, phi = 25.0 * MCA::PI / 180.0;
  int safe = 0, inside = 0;
  for (int trial = 0; trial < 20000; trial++) {
    double s[6];
    for (double &v : s) v = 0.5 * u(rng);
    double s_max, s_min;
    MCA::principal_stress_range(s, s_max, s_min);
    const bool exceeded =
        MCA::mohr_coulomb_exceeded(s_max, s_min, sigma_t, c, std::cos(phi), std::sin(phi));
    const bool surely_safe = MCA::mohr_coulomb_surely_safe(
        MCA::mean_stress(s), MCA::deviator_J2(s), sigma_t, c, std::cos(phi), std::sin(phi));
    ASSERT_FALSE(surely_safe && exceeded) << "trial " << trial;
    safe += surely_safe;
    inside += !exceeded;
  }
  EXPECT_GT(inside, 1000);
  EXPECT_GT(safe, inside / 4);
}
