#!/usr/bin/env python3
"""Drained triaxial tests of examples/triaxial: triaxial_*.dat -> triaxial.png, triaxial_fit.txt.

For each material the peak deviator stress q_f of each test (the largest q of the run) and
its confining pressure sigma_3 give the major principal stress at failure sigma_1 = sigma_3 +
q_f; a least-squares line sigma_1 = q_u + K_p sigma_3 through them is the Mohr-Coulomb
envelope: sin(phi) = (K_p - 1)/(K_p + 1), c = q_u (1 - sin(phi)) / (2 cos(phi)).  Plots the
stress-strain and volumetric-strain curves and the Mohr circles at failure with the envelope.
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from lammps_mca.triaxial import mohr_coulomb, peak, tensile_strength  # noqa: E402

parser = argparse.ArgumentParser()
parser.add_argument("--clay", nargs="*", default=[], help="data files of the clay tests")
parser.add_argument("--sand", nargs="*", default=[], help="data files of the sand tests")
parser.add_argument("--clay-tension", help="data file of a clay test in uniaxial tension "
                    "(sigma_3 = 0, negative strain rate): its tensile strength and q_u/sigma_t")
parser.add_argument("--check-clay", nargs=4, type=float, metavar=("C", "PHI", "TOL_C", "TOL_PHI"),
                    help="exit 1 unless the clay's c [Pa] is within relative TOL_C of C and its "
                    "phi [deg] within TOL_PHI of PHI")
parser.add_argument("--check-clay-ratio", type=float, metavar="RATIO",
                    help="exit 1 unless the clay's q_u (the test at sigma_3 = 0) is at least "
                    "RATIO times its tensile strength (--clay-tension)")
parser.add_argument("--clay-slow", help="data file of the unconfined clay test at a lower "
                    "loading rate")
parser.add_argument("--check-rate", type=float, metavar="TOL",
                    help="fail unless the two unconfined clay strengths agree to TOL (relative)")
parser.add_argument("--check-sand", nargs=3, type=float, metavar=("PHI_LO", "PHI_HI", "C_MAX"),
                    help="exit 1 unless the sand's phi, of the straight fit and of the c' = 0 "
                    "fit, is within [PHI_LO, PHI_HI] deg and the straight fit's c below C_MAX [Pa]")
args = parser.parse_args()


def analyse(paths):
    tests = [peak(path) for path in paths]
    sigma3 = np.array([t["sigma3"] for t in tests])
    sigma1 = sigma3 + np.array([t["q_f"] for t in tests])
    fit = mohr_coulomb(sigma3, sigma1 - sigma3)
    if fit is None:    # one confining pressure: no envelope
        return dict(tests=tests, phi=None, c=None, q_u=None, kp=None)
    kp, q_u, phi, c = fit["kp"], fit["q_u"], fit["phi"], fit["c"]
    # cohesionless reading (c' = 0, as for sands): sigma_1 = K_p sigma_3 fitted through the
    # origin, and each test's secant angle sin(phi_s) = (sigma_1 - sigma_3)/(sigma_1 + sigma_3)
    kp0 = float(np.sum(sigma1 * sigma3) / np.sum(sigma3 * sigma3)) if np.any(sigma3 > 0) else None
    phi0 = np.degrees(np.arcsin((kp0 - 1.0) / (kp0 + 1.0))) if kp0 else None
    secant = [np.degrees(np.arcsin((s1 - s3) / (s1 + s3))) if s3 > 0 else None
              for s1, s3 in zip(sigma1, sigma3)]
    return dict(tests=tests, phi=phi, c=c, q_u=q_u, kp=kp, kp0=kp0, phi0=phi0, secant=secant)


materials = {name: analyse(paths) for name, paths in (("clay", args.clay), ("sand", args.sand))
             if paths}
lines = []
for name, m in materials.items():
    for t in m["tests"]:
        lines.append(f"{name}: sigma_3 = {t['sigma3'] / 1e3:7.2f} kPa  q_f = {t['q_f'] / 1e3:7.2f} "
                     f"kPa at axial strain {100 * t['eps_f']:.2f} %, bonded fraction "
                     f"{t['bonded_f']:.3f}  ({t['path']})")
    if m["phi"] is not None:
        lines.append(f"{name}: Mohr-Coulomb fit c = {m['c'] / 1e3:.2f} kPa, phi = "
                     f"{m['phi']:.1f} deg (sigma_1 = {m['q_u'] / 1e3:.2f} kPa + {m['kp']:.3f} "
                     "sigma_3)")
        if name == "sand":
            angles = " / ".join(f"{a:.1f}" for a in m["secant"] if a is not None)
            lines.append(f"{name}: c' = 0 fit phi = {m['phi0']:.1f} deg (sigma_1 = {m['kp0']:.3f} "
                         f"sigma_3); secant angles {angles} deg with rising sigma_3 (a curved "
                         "envelope: the straight fit's intercept c)")
# peak deviator stresses of the unconfined clay tests (sigma_3 = 0)
unconfined = [t["q_f"] for t in materials.get("clay", {"tests": []})["tests"]
              if t["sigma3"] == 0.0]
tensile = None
if args.clay_tension:
    tensile, strain_t = tensile_strength(args.clay_tension)
    ratio = f", q_u/sigma_t = {unconfined[0] / tensile:.2f}" if unconfined else ""
    lines.append(f"clay: tensile strength {tensile / 1e3:.2f} kPa at strain "
                 f"{100 * strain_t:.3f} %{ratio}")
slow_strength = None
if args.clay_slow:
    slow = np.loadtxt(args.clay_slow)
    slow_strength = slow[:, 1].max()
    change = f", {100 * (slow_strength / unconfined[0] - 1):+.1f} % against the unconfined " \
             "test above" if unconfined else ""
    lines.append(f"clay, slower loading: q_u = {slow_strength / 1e3:.2f} kPa at strain "
                 f"{100 * slow[np.argmax(slow[:, 1]), 0]:.2f} %{change}")
print("\n".join(lines))
with open("triaxial_fit.txt", "w") as out:
    out.write("\n".join(lines) + "\n")

fig, axes = plt.subplots(len(materials), 3, figsize=(14, 4.2 * len(materials)), squeeze=False)
for row, (name, m) in zip(axes, materials.items()):
    smax = 0.0
    for t in m["tests"]:
        label = f"$\\sigma_3$ = {t['sigma3'] / 1e3:g} kPa"
        row[0].plot(100 * t["eps_a"], t["q"] / 1e3, label=label)
        # (an unconfined specimen falls apart after its peak: its lateral gauges then diverge)
        row[1].plot(100 * t["eps_a"], np.clip(100 * t["eps_v"], -10.0, 10.0), label=label)
        centre, radius = t["sigma3"] + 0.5 * t["q_f"], 0.5 * t["q_f"]
        angle = np.linspace(0.0, np.pi, 200)
        row[2].plot((centre + radius * np.cos(angle)) / 1e3, radius * np.sin(angle) / 1e3)
        smax = max(smax, centre + radius)
    if m["phi"] is not None:
        sigma_n = np.linspace(0.0, smax, 50)
        row[2].plot(sigma_n / 1e3, (m["c"] + sigma_n * np.tan(np.radians(m["phi"]))) / 1e3,
                    "k--", label=f"c = {m['c'] / 1e3:.1f} kPa, $\\phi$ = {m['phi']:.1f}$^\\circ$")
        if name == "sand":
            row[2].plot(sigma_n / 1e3, sigma_n * np.tan(np.radians(m["phi0"])) / 1e3, "k:",
                        label=f"c' = 0, $\\phi$ = {m['phi0']:.1f}$^\\circ$")
        row[2].legend(loc="upper left")
    row[0].set(xlabel="axial strain [%]", ylabel="deviator stress q [kPa]", title=name)
    row[1].set(xlabel="axial strain [%]",
               ylabel="volumetric strain [%] (compression > 0; clipped at 10 %)")
    row[2].set(xlabel="normal stress [kPa]", ylabel="shear stress [kPa]", aspect="equal",
               title="Mohr circles at the peak")
    row[0].legend()
fig.tight_layout()
fig.savefig("triaxial.png", dpi=100)

failed = []
if args.check_clay and "clay" in materials:
    c, phi, tol_c, tol_phi = args.check_clay
    m = materials["clay"]
    if m["phi"] is None or abs(m["c"] - c) > tol_c * c or abs(m["phi"] - phi) > tol_phi:
        failed.append(f"clay c {m['c']:.0f} Pa, phi {m['phi']:.1f} deg: expected {c:.0f} Pa "
                      f"(+-{100 * tol_c:g} %), {phi:g} deg (+-{tol_phi:g})")
if args.check_clay_ratio and "clay" in materials:
    if not unconfined or tensile is None or unconfined[0] < args.check_clay_ratio * tensile:
        failed.append(f"clay q_u {unconfined} Pa, sigma_t {tensile} Pa: expected "
                      f"q_u >= {args.check_clay_ratio:g} sigma_t")
if args.check_rate:
    if not unconfined or slow_strength is None or \
            abs(slow_strength / unconfined[0] - 1.0) > args.check_rate:
        failed.append(f"clay q_u {unconfined} Pa at the two rates ({slow_strength} Pa slower): "
                      f"expected within {100 * args.check_rate:g} %")
if args.check_sand and "sand" in materials:
    lo, hi, c_max = args.check_sand
    m = materials["sand"]
    if m["phi"] is None or not lo <= m["phi"] <= hi or m["c"] > c_max or \
            not lo <= m["phi0"] <= hi:
        failed.append(f"sand phi {m['phi']:.1f} deg, c {m['c']:.0f} Pa, c' = 0 phi "
                      f"{m['phi0']:.1f} deg: expected both phi in [{lo:g}, {hi:g}], "
                      f"c <= {c_max:g} Pa")
for message in failed:
    print("CHECK FAILED:", message)
raise SystemExit(1 if failed else 0)
