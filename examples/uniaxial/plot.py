#!/usr/bin/env python3
"""Stress-strain curve of examples/uniaxial: stress_strain.dat -> stress_strain.png.

Prints the peak stress, the strain at the peak and Young's modulus from the initial slope
(least squares through the origin over the points below 40 % of the peak, before bonds break).
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

parser = argparse.ArgumentParser()
parser.add_argument("data", nargs="?", default="stress_strain.dat")
parser.add_argument("--check-modulus", nargs=2, type=float, metavar=("E", "TOL"),
                    help="exit 1 unless Young's modulus is within relative TOL of E [Pa]")
args = parser.parse_args()
data = np.loadtxt(args.data)
strain, stress, bonded = data[:, 0], data[:, 1], data[:, 2]
peak = int(np.argmax(stress))
elastic = (stress < 0.4 * stress[peak]) & (np.arange(len(stress)) < peak) & (bonded > 0.999)
young = float(np.sum(strain[elastic] * stress[elastic]) / np.sum(strain[elastic] ** 2))

fig, ax = plt.subplots(figsize=(6, 4))
ax.plot(100 * strain, stress / 1e3, color="tab:brown", label="axial stress")
ax.plot(100 * strain, young * strain / 1e3, "--", color="gray", label=f"E = {young/1e6:.1f} MPa")
ax.set_xlabel("axial strain [%]")
ax.set_ylabel("axial stress [kPa]")
ax.set_ylim(min(0.0, stress.min() / 1e3), 1.15 * stress[peak] / 1e3)
ax2 = ax.twinx()
ax2.plot(100 * strain, bonded, color="tab:blue", label="bonded fraction")
ax2.set_ylabel("fraction of bonds intact", color="tab:blue")
ax2.set_ylim(0, 1.05)
lines = ax.get_lines() + ax2.get_lines()
ax.legend(lines, [line.get_label() for line in lines], loc="center right")
ax.set_title("Uniaxial compression of bonded clay automata (pair_style mca)")
fig.tight_layout()
fig.savefig("stress_strain.png", dpi=120)
print(f"peak stress {stress[peak]/1e3:.1f} kPa at strain {100*strain[peak]:.3f} %, "
      f"E = {young/1e6:.2f} MPa, bonds intact at the end {100*bonded[-1]:.0f} %")
if args.check_modulus:
    expected, tol = args.check_modulus
    if abs(young - expected) > tol * expected:
        raise SystemExit(f"E = {young:.4g} Pa is not within {tol:.0%} of {expected:.4g} Pa")
    print(f"E within {tol:.0%} of the expected {expected/1e6:.1f} MPa")
