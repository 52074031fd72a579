#!/usr/bin/env python3
"""Seepage-induced failure of examples/seepage: seepage_MATERIAL.dat (+ .geometry, VTK) ->
seepage.png (load, lift and bonds vs time), seepage_pressure.png (excess pore pressure
profiles), checks against theory.

Load: the upward hydrodynamic force on the layer per area, J (drag + pressure-gradient force
of fix lbe_d3q19 couple drag), against its submerged weight W' = (rho_s - rho_f) g V_s / A.
  cohesionless (sand): the layer heaves when J reaches W' (Terzaghi's critical hydraulic
    gradient, i_c = (rho_s/rho_f - 1)(1 - n)); then J stays at W' (fluidisation) while the
    layer rises.  Measured: J when the layer has risen 0.02 d (the heave's onset).
  bonded (clay): the tension at the base of the layer is J - W' (both act on its volume); the
    layer is bonded to the filter and laterally confined (periodic), so the base strains by
    (J - W') / M with M the layer's constrained modulus, measured here from the elastic lift of
    the layer's centre of mass, u = (J - W') L / (3 M) (uniform load, fixed base, free top).
    Bonds break at a strain (eps_max), so the base fails at the axial strain eps_t at which the
    calibration's direct tension test peaks (the file records it; sigma_t / E if not):
    J_f = W' + M eps_t.  The continuum value of M from the tension test's E, nu,
    E (1 - nu) / ((1 + nu)(1 - 2 nu)), is printed too (it is sensitive to nu near 0.4).
    Measured: the peak of J.
Darcy: before failure the superficial flux q (mean lattice velocity u*_z of the VTK output)
against Ergun's for the drag law as implemented (per-automaton drag, effective diameter
d sqrt(1 + s^2) for diameters uniform in d (1 +- s)) under the column's head gradient
rho_f a H / L_b (bed = filter + layer; tests/test_lbe_psm.cpp SeepageThroughABedLayer).
The Darcy flux is reported, not checked (README: cell-scale porosity fluctuations).
Usage: plot.py [seepage_clay.dat seepage_sand.dat ...] [--material FILE] [--check TOL]
"""
import argparse
import glob
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from lammps_mca.material import measured_tension, tension_peak_strain  # noqa: E402
from lammps_mca.vtk import read_pvti  # noqa: E402

parser = argparse.ArgumentParser()
parser.add_argument("data", nargs="*", default=None)
parser.add_argument("--material", default=os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                       "..", "..", "potentials", "soil.mca"))
parser.add_argument("--check", type=float, metavar="TOL",
                    help="exit 1 unless the heave / failure load is within TOL of its "
                    "reference")
args = parser.parse_args()
files = args.data or sorted(glob.glob("seepage_*.dat"))


calibrated = measured_tension    # E [Pa], nu, sigma_t [Pa] of NAME's tension test, or None


def geometry(path):
    text = open(path).read()
    num = r"([-+0-9.eE]+)"
    g = {}
    for key in ("filter from", "column", "dx", "dt", "nevery", "step0", "nu", "rho_f", "area",
                "weight", "d", "dspread", "porosity"):
        g[key] = float(re.search(rf"\b{key} {num}", text).group(1))
    g["material"] = re.search(r"material (\w+)", text).group(1)
    lo, hi = re.search(rf"from {num} to {num}", text).groups()
    g["layer"] = (float(lo), float(hi))
    return g


failures = []
fig, axes = plt.subplots(1, len(files), figsize=(5.5 * len(files), 4.2), squeeze=False)
pressure_fig, pressure_axes = plt.subplots(1, len(files), figsize=(4.5 * len(files), 4.5),
                                           squeeze=False)
for n, path in enumerate(files):
    stem = path[:-4]
    g = geometry(stem + ".geometry")
    name = g["material"]
    data = np.loadtxt(path)
    t, drive, load, weight, lift, bonded = (data[:, k] for k in range(6))
    W = g["weight"]
    L = g["layer"][1] - g["layer"][0]              # layer thickness
    Lb = g["layer"][1] - g["filter from"]          # bed: filter + layer
    H = g["column"]
    dt_f = g["nevery"] * g["dt"]
    mu = g["rho_f"] * g["nu"]
    lines = [f"{name}: submerged weight W' = {W:.1f} Pa, layer {1e3 * L:.1f} mm, "
             f"porosity {g['porosity']:.3f}"]

    # Darcy flux before failure from the VTK output
    eps = g["porosity"]
    d_eff = g["d"] * math.sqrt(1.0 + g["dspread"] ** 2)
    k_ergun = eps**3 * d_eff**2 / (150.0 * (1.0 - eps) ** 2)
    darcy = []
    profiles = []
    for vtk in sorted(glob.glob(stem + ".*.pvti"), key=lambda f: int(f.split(".")[-2])):
        step = int(vtk.split(".")[-2])
        tv = (step - g["step0"]) * g["dt"]
        if tv <= 0:
            continue
        at = np.searchsorted(t, tv)
        if at >= len(t):
            continue
        shape, origin, spacing, density, velocity, _ = read_pvti(vtk)
        q = velocity[..., 2].mean()
        a = np.interp(tv, t, drive)
        if lift[at] < 0.02 and bonded[at] > 0.999 * bonded[1] and a > 0:
            darcy.append((tv, q, k_ergun * g["rho_f"] * a * H / (mu * Lb)))
        cs2 = (g["dx"] / dt_f) ** 2 / 3.0
        z = origin[2] + (np.arange(shape[2]) + 0.5) * spacing[2]
        p = cs2 * density.mean(axis=(0, 1))
        profiles.append((tv, z, p - np.interp(g["layer"][1], z, p)))
    if darcy:
        ratios = np.array([qm / qe for _, qm, qe in darcy])
        ratio = ratios[len(ratios) // 2:].mean()   # the later, larger-flux half
        lines.append(f"  Darcy flux before failure: {ratio:.3f} x Ergun (k = {k_ergun:.3g} m^2, "
                     f"mu = {mu:.3g} Pa s, {len(darcy)} VTK frames)")

    ax = axes[0][n]
    ax.plot(t, 1e-3 * load, color="tab:blue", label="seepage load J on the layer")
    ax.axhline(1e-3 * W, color="gray", ls="--", label="submerged weight W'")
    material = calibrated(args.material, name)
    risen = lift > 0.02
    if name == "sand" or material is None or not np.any(bonded > 0.5):
        if np.any(risen):
            onset = int(np.argmax(risen))
            J_heave = load[max(0, onset - 5):onset + 1].mean()
            i_c = W / (g["rho_f"] * 9.81 * L)
            lines.append(f"  heave: J when the layer has risen 0.02 d = {J_heave:.1f} Pa = "
                         f"{J_heave / W:.3f} W' at {1e3 * t[onset]:.1f} ms (Terzaghi: 1; critical "
                         f"hydraulic gradient i_c = W' / (rho_f g L) = {i_c:.2f}); mean J while "
                         f"rising {load[risen].mean() / W:.3f} W'")
            failures.append(("heave load", J_heave / W, 1.0))
        else:
            lines.append("  no heave: the layer did not rise 0.02 d")
            failures.append(("heave", math.inf, 1.0))
    else:
        E, nu_s, sigma_t = material
        peak = int(np.argmax(load))
        # elastic stage: lift vs load between 10 % and 60 % of the peak
        elastic = (load > 0.1 * load[peak]) & (load < 0.6 * load[peak]) & (t < t[peak])
        slope = np.polyfit(load[elastic] - W, lift[elastic] * g["d"], 1)[0]
        M = L / (3.0 * slope)
        M_continuum = E * (1 - nu_s) / ((1 + nu_s) * (1 - 2 * nu_s))
        eps_t = tension_peak_strain(args.material, name) or sigma_t / E
        J_f = W + M * eps_t
        lines.append(f"  constrained modulus from the elastic lift: M = {1e-6 * M:.2f} MPa "
                     f"(continuum E(1-nu)/((1+nu)(1-2nu)) = {1e-6 * M_continuum:.2f} MPa)")
        lines.append(f"  failure: peak J = {1e-3 * load[peak]:.2f} kPa at {1e3 * t[peak]:.1f} ms; "
                     f"strain criterion W' + M eps_t = {1e-3 * J_f:.2f} kPa (eps_t {eps_t:.3g}) "
                     f"({100 * (load[peak] / J_f - 1):+.1f} %); with the continuum M "
                     f"{1e-3 * (W + M_continuum * eps_t):.2f} kPa")
        failures.append(("failure load", load[peak] / J_f, 1.0))
        ax.axhline(1e-3 * J_f, color="tab:red", ls=":", label="W' + M eps_t")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("load per area [kPa]")
    ax.set_title(f"{name}: seepage-induced failure")
    right = ax.twinx()
    right.plot(t, lift, color="tab:green", label="lift of the layer [d]")
    if np.any(bonded > 0):
        right.plot(t, bonded, color="tab:orange", ls=":", label="bonded fraction")
    right.set_ylabel("lift [d], bonded fraction")
    handles = ax.get_legend_handles_labels()[0] + right.get_legend_handles_labels()[0]
    ax.legend(handles, [h.get_label() for h in handles], fontsize=7, loc="upper left")

    pax = pressure_axes[0][n]
    shown = profiles[:: max(1, len(profiles) // 6)]
    for k, (tv, z, p) in enumerate(shown):
        pax.plot(1e-3 * p, 1e3 * z, color=plt.cm.viridis(k / max(1, len(shown) - 1)),
                 label=f"t = {1e3 * tv:.0f} ms")
    pax.axhspan(1e3 * g["layer"][0], 1e3 * g["layer"][1], color="tan", alpha=0.3, label="layer")
    pax.axhspan(1e3 * g["filter from"], 1e3 * g["layer"][0], color="gray", alpha=0.3,
                label="filter")
    pax.set_xlabel("excess pore pressure [kPa]")
    pax.set_ylabel("z [mm]")
    pax.set_title(f"{name}: pore pressure (initial layer position)")
    pax.legend(fontsize=7)
    print("\n".join(lines))

fig.tight_layout()
fig.savefig("seepage.png", dpi=120)
pressure_fig.tight_layout()
pressure_fig.savefig("seepage_pressure.png", dpi=120)
print("wrote seepage.png, seepage_pressure.png")
if args.check is not None:
    bad = [(what, v) for what, v, ref in failures if not abs(v / ref - 1.0) <= args.check]
    for what, v in bad:
        print(f"check failed: {what} = {v:.3f} x reference (tolerance {args.check})")
    sys.exit(1 if bad else 0)
