#!/usr/bin/env python3
"""Stress-strain curves of examples/uniaxial: stress_strain*.dat -> stress_strain.png.

For each file (one loading rate each) prints the peak stress, the strain at the peak, and
Young's modulus and Poisson ratio from the extensometers on the middle half of the specimen
(least squares over the points before any bond breaks, after 10 % of that range: the platen
speeds up smoothly at first).  Young's modulus from the platen displacement is printed too: it
includes the constraint of the glued ends.
"""
import argparse
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

parser = argparse.ArgumentParser()
parser.add_argument("data", nargs="*", default=["stress_strain_0.15.dat"])
parser.add_argument("--check-modulus", nargs=2, type=float, metavar=("E", "TOL"),
                    help="exit 1 unless the extensometer modulus of the first file is within "
                    "relative TOL of E [Pa]")
parser.add_argument("--check-tension-modulus", nargs=3, metavar=("FILE", "NAME", "TOL"),
                    help="the same against the free-specimen modulus that material file FILE "
                    "records for NAME (its virtual tension test, tools/mca_calibrate.py)")
parser.add_argument("--check-poisson", nargs=2, type=float, metavar=("NU", "TOL"),
                    help="exit 1 unless its Poisson ratio is within TOL of NU")
args = parser.parse_args()
if args.check_tension_modulus:
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
    from lammps_mca.material import measured_tension  # noqa: E402
    path, name, tol = args.check_tension_modulus
    recorded = measured_tension(path, name)
    if recorded is None:
        parser.error(f"--check-tension-modulus: {path} records no tension test for {name}")
    args.check_modulus = (recorded[0], float(tol))


def analyse(path):
    data = np.loadtxt(path)
    rate = re.search(r"stress_strain_(.+)\.dat$", path)
    strain, stress, bonded, gauge, lateral = (data[:, i] for i in range(5))
    first_break = np.argmax(bonded < 1.0) if (bonded < 1.0).any() else len(bonded)
    elastic = (np.arange(len(stress)) < first_break) & (strain > 0.1 * strain[first_break - 1])
    young = np.polyfit(gauge[elastic], stress[elastic], 1)[0]
    poisson = np.polyfit(gauge[elastic], lateral[elastic], 1)[0]
    young_platen = np.polyfit(strain[elastic], stress[elastic], 1)[0]
    peak = int(np.argmax(stress))
    return dict(strain=strain, stress=stress, bonded=bonded, E=young, nu=poisson,
                E_platen=young_platen, peak=stress[peak], strain_peak=strain[peak],
                rate=rate.group(1) if rate else "?")


runs = [analyse(path) for path in args.data]
fig, ax = plt.subplots(figsize=(6.5, 4.2))
ax2 = ax.twinx()
colors = ["tab:brown", "tab:orange", "tab:red", "tab:purple"]
for run, color in zip(runs, colors):
    label = f"{run['rate']}/s: peak {run['peak']/1e3:.1f} kPa"
    ax.plot(100 * run["strain"], run["stress"] / 1e3, color=color, label=label)
    ax2.plot(100 * run["strain"], run["bonded"], ":", color=color)
    print(f"rate {run['rate']}/s: peak stress {run['peak']/1e3:.2f} kPa at strain "
          f"{100*run['strain_peak']:.3f} %, E = {run['E']/1e6:.2f} MPa and nu = {run['nu']:.3f} "
          f"(extensometers), E = {run['E_platen']/1e6:.2f} MPa (platens), bonds intact at the "
          f"end {100*run['bonded'][-1]:.0f} %")
first = runs[0]
ax.plot(100 * first["strain"], first["E_platen"] * first["strain"] / 1e3, "--", color="gray",
        label=f"platen slope {first['E_platen']/1e6:.1f} MPa")
ax.set_xlabel("axial strain (platens) [%]")
ax.set_ylabel("axial stress [kPa]")
ax.set_ylim(min(0.0, min(r["stress"].min() for r in runs) / 1e3),
            1.15 * max(r["peak"] for r in runs) / 1e3)
ax2.set_ylabel("fraction of bonds intact (dotted)")
ax2.set_ylim(0, 1.05)
ax.legend(loc="upper right")
ax.set_title("Uniaxial compression of bonded clay automata (pair_style mca)")
fig.tight_layout()
fig.savefig("stress_strain.png", dpi=120)
if args.check_modulus:
    expected, tol = args.check_modulus
    if abs(first["E"] - expected) > tol * expected:
        raise SystemExit(f"E = {first['E']:.4g} Pa is not within {tol:.0%} of {expected:.4g} Pa")
    print(f"E within {tol:.0%} of the expected {expected/1e6:.1f} MPa")
if args.check_poisson:
    expected, tol = args.check_poisson
    if abs(first["nu"] - expected) > tol:
        raise SystemExit(f"nu = {first['nu']:.3f} is not within {tol} of {expected}")
    print(f"nu within {tol} of the expected {expected}")
