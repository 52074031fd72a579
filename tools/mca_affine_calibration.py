#!/usr/bin/env python3
"""Affine (mean-field) estimate of MCA coefficients from a material's elastic targets.

Writes potentials/soil.mca.  For an isotropic packing of equal spheres (diameter d = r0,
volume fraction phi, Z bonds per automaton) strained affinely, doc/mca_theory.rst (elastic constants) gives
    C = n Z r0^2 / 2,  n = phi / (pi d^3 / 6),  S = pi d^2 / 4,  k_t = 2 g / r0,
    lambda = C [ (k - k_t)/15 + 2 chi S / (27 r0) ],   mu = C (2 k + 3 k_t) / 30.
We fix k_t = k/2 and solve for chi (Poisson ratio) and k (Young's modulus):
    x = lambda/mu = 2 nu / (1 - 2 nu),  mu = E (x + 1) / (3 x + 2).
Bonds aligned with a uniaxial tension break first, at eps_max ~ sigma_t / E.
Damping: 5 % of critical for a bonded pair, eta_n = 2 zeta sqrt(k m/2); eta = eta_n r0 (modes of
frequency w are damped at zeta w / w_pair, w_pair = sqrt(2 k / m): doc/pair_mca.rst, damping).
The affine estimate ignores non-affine relaxation, so real packings come out softer: treat
the numbers as a starting point and check them with a virtual test (examples/).
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lammps_mca.material import read_material  # noqa: E402

# name: (E [Pa], nu, tensile strength [Pa], bulk density [kg/m^3], friction mu, source note)
TARGETS = {
    "clay": (10.0e6, 0.40, 8.0e3, 1800.0, 0.40,
             "E within 5.9-13.8 MPa given for hard clay by Das (1994); sigma_t = q_u/6 with "
             "q_u = 50 kPa (medium clay, Terzaghi & Peck consistency scale) and the q_u/q_t ~ 6 "
             "reported for saturated clay ('Development of a new soil tensile strength test apparatus')"),
    "loam": (15.0e6, 0.30, 4.0e3, 1600.0, 0.53,
             "E between the clay and loose-sand ranges of Das (1994); sigma_t = q_u/12.5 with "
             "q_u = 50 kPa and the q_u/q_t ~ 12.5 reported for compacted Kanto loam "
             "('Development of a new soil tensile strength test apparatus')"),
    "sand": (20.0e6, 0.25, 1.0e2, 1700.0, 0.60,
             "E within 10.4-27.6 MPa given for loose sand by Das (1994); dry sand is "
             "cohesionless: sigma_t = 0.1 kPa only so that bonds, if created, break at once"),
}
DIAMETER = 5.0e-3    # automaton diameter [m], a modelling choice
PHI = 0.60           # volume fraction of the bonded packing
Z = 6.0              # bonds per automaton in that packing
ZETA = 0.05          # normal damping ratio of a bonded pair


def coefficients(E, nu, sigma_t, bulk_density, diameter=DIAMETER):
    r0 = diameter
    n = PHI / (math.pi * r0**3 / 6.0)
    C = n * Z * r0 * r0 / 2.0
    S = math.pi * r0 * r0 / 4.0
    x = 2.0 * nu / (1.0 - 2.0 * nu)
    mu_shear = E * (x + 1.0) / (3.0 * x + 2.0)
    k = 30.0 * mu_shear / (C * (2.0 + 1.5))            # k_t = k/2
    k_t = 0.5 * k
    chi = (x * mu_shear / C - (k - k_t) / 15.0) * 27.0 * r0 / (2.0 * S)
    if chi < 0.0:
        sys.exit(f"nu = {nu} is below what k_t = k/2 allows with chi >= 0")
    g = k_t * r0 / 2.0
    density = bulk_density / PHI                       # density of one automaton
    mass = density * math.pi * r0**3 / 6.0
    eta_n = 2.0 * ZETA * math.sqrt(k * mass / 2.0)
    return dict(k=k, eps_max=sigma_t / E, chi=chi, eta=eta_n * r0, g=g, eta_n=eta_n,
                density=density, diameter=r0)


def main(out):
    lines = [
        "# lammps-mca material file (pair_coeff * * file soil.mca MAT ...)   UNITS: si",
        "#   SI: k [N/m], eps_max [-], chi [Pa], eta [N s], g [N], mu [-], eta_n [N s/m],",
        "#   density [kg/m^3] and diameter [m] of one automaton (informational; set them with 'set').",
        "# Written by tools/mca_affine_calibration.py: the AFFINE ESTIMATE of doc/mca_theory.rst for",
        f"#   a packing with volume fraction {PHI}, {Z:g} bonds per automaton, d = {DIAMETER} m,",
        f"#   k_t = k/2, {ZETA:.0%} critical normal damping.  Real packings are softer than the affine",
        "#   estimate: check E and nu with a virtual test before relying on these numbers.",
        "# The targets are representative values chosen by the lammps-mca developers within",
        "#   published ranges, not measurements of a particular soil:",
        "#   Das, B.M. (1994) Principles of Foundation Engineering (typical moduli of elasticity);",
        "#   Terzaghi, K. & Peck, R.B. (1948) Soil Mechanics in Engineering Practice (consistency);",
        "#   'Development of a New Soil Tensile Strength Test Apparatus' (soil mechanics paper, title cited)",
        "#   (ratio of unconfined compressive to tensile strength).",
        "",
    ]
    for name, (E, nu, st, rho, mu, note) in TARGETS.items():
        c = coefficients(E, nu, st, rho)
        lines.append(f"# {name}: target E = {E/1e6:g} MPa, nu = {nu}, sigma_t = {st/1e3:g} kPa, "
                     f"bulk density {rho:g} kg/m^3, mu = {mu}")
        lines.append(f"#   {note}")
        lines.append(
            f"material {name} k {c['k']:.6g} eps_max {c['eps_max']:.6g} chi {c['chi']:.6g} "
            f"eta {c['eta']:.6g} g {c['g']:.6g} mu {mu} eta_n {c['eta_n']:.6g} "
            f"density {c['density']:.6g} diameter {c['diameter']:g}")
        lines.append("")
    lines.append("# contacts between different materials: the mixing rule of pair_style mca")
    lines.append("# (geometric means, the smaller eps_max) unless a 'mix A B key value ...' line is given")
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")


def affine_moduli(k, chi, g, d, phi, Z):
    """Young's modulus and Poisson ratio of the affine estimate for equal spheres (d = r0)."""
    n = phi / (math.pi * d**3 / 6.0)
    C = n * Z * d * d / 2.0
    S = math.pi * d * d / 4.0
    k_t = 2.0 * g / d
    lam = C * ((k - k_t) / 15.0 + 2.0 * chi * S / (27.0 * d))
    mu = C * (2.0 * k + 3.0 * k_t) / 30.0
    return mu * (3.0 * lam + 2.0 * mu) / (lam + mu), lam / (2.0 * (lam + mu))


def material_modulus(path, name, phi, Z):
    """Affine E of material NAME of a material file on a packing (phi, Z), e.g. fcc 0.7405 12."""
    try:
        v = read_material(path, name)
    except KeyError as error:
        sys.exit(error.args[0])
    return affine_moduli(v["k"], v.get("chi", 0.0), v.get("g", 0.0), v["diameter"], phi, Z)


if __name__ == "__main__":
    if len(sys.argv) == 6 and sys.argv[1] == "--modulus":    # --modulus FILE MAT PHI Z
        E, nu = material_modulus(sys.argv[2], sys.argv[3], float(sys.argv[4]), float(sys.argv[5]))
        print(f"{E:.6g} {nu:.6g}")
    else:
        main(sys.argv[1] if len(sys.argv) > 1 else "potentials/soil.mca")
