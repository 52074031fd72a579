#!/usr/bin/env python3
"""Seepage-induced failure of examples/seepage: seepage_MATERIAL.dat (+ .geometry, VTK) ->
seepage.png (load, lift and bonds vs time), seepage_pressure.png (excess pore pressure
profiles), checks against theory.

Load: the upward seepage force on the layer per area, J (the hydrodynamic force of fix
lbe_d3q19 couple drag, drag and -V grad p, plus the head gradient's force rho_f a V on the
solids), against its submerged weight W' = (rho_s - rho_f) g V_s / A.
  cohesionless (sand): Terzaghi's heave.  While the layer rests, the effective stress at its
    base (the force it presses the held filter with) falls as sigma' = W' - J; the heave's load
    J_c is where sigma' reaches zero (straight line through sigma' = 0.8 ... 0.2 W'), the
    critical hydraulic gradient i_c = (rho_s/rho_f - 1)(1 - n) = W' / (rho_f g L).  The
    hydraulic gradient at the heave is measured in the fluid: its excess pore pressure (over the
    drive's hydrostatic line) from the layer's base to the free fluid above it, against J, times
    J_c / W'.  Both are checked with --check-heave.
  bonded (clay): the tension at the base of the layer is J - W' (both act on its volume); the
    layer is bonded to the filter and laterally confined (periodic), so the base strains by
    (J - W') / M with M the layer's constrained modulus, measured here from the elastic lift of
    the layer's centre of mass, u = (J - W') L / (3 M) (uniform load, fixed base, free top).
    Bonds break at a strain (eps_max), so the base fails at the axial strain eps_t at which the
    calibration's direct tension test peaks (the file records it; sigma_t / E if not):
    J_f = W' + M eps_t.  The continuum value of M from the tension test's E, nu,
    E (1 - nu) / ((1 + nu)(1 - 2 nu)), is printed too (it is sensitive to nu near 0.4).
    Measured: the peak of J; checked with --check.
Darcy: before failure, the superficial flux relative to the skeleton, q - n v_s (q the mean
lattice velocity u*_z of the VTK output, v_s the layer's velocity), against Ergun's law (its
viscous and inertial terms) for the drag law as implemented (per-automaton drag, effective
diameters d sqrt(1 + s^2) and d (1 + s^2)/(1 + s^2/3) for diameters uniform in d (1 +- s)) at
the drag law's viscosity mu_d, under the layer's measured pressure gradient; checked with
--check (a random packing with ~4 automata per lattice cell passes ~10-20 % more than Ergun's
law at its mean porosity: the resistance is convex in the porosity, the fluid finds the
looser cells).
Usage: plot.py [seepage_clay.dat seepage_sand.dat ...] [--material FILE] [--check TOL]
              [--check-heave TOL]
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
                    help="exit 1 unless the bonded layer's failure load and the sand's Darcy "
                    "flux are within TOL of their references")
parser.add_argument("--check-heave", type=float, metavar="TOL",
                    help="exit 1 unless the sand's heave (seepage load at zero effective "
                    "stress, hydraulic gradient) is within TOL of Terzaghi's")
args = parser.parse_args()
files = args.data or sorted(glob.glob("seepage_*.dat"))


calibrated = measured_tension    # E [Pa], nu, sigma_t [Pa] of NAME's tension test, or None


def geometry(path):
    text = open(path).read()
    num = r"([-+0-9.eE]+)"
    g = {}
    for key in ("filter from", "column", "dx", "dt", "nevery", "step0", "nu", "rho_f", "area",
                "weight", "weight_mid", "K_soil", "mu_d", "d", "dspread", "porosity"):
        g[key] = float(re.search(rf"\b{key} {num}", text).group(1))
    g["planes"] = tuple(float(v) for v in re.search(rf"planes {num} {num}", text).groups())
    g["material"] = re.search(r"material (\w+)", text).group(1)
    lo, hi = re.search(rf"from {num} to {num}", text).groups()
    g["layer"] = (float(lo), float(hi))
    return g


failures = []        # (what, measured, reference) checked with --check TOL
heave_checks = []    # the same, with --check-heave TOL
fig, axes = plt.subplots(1, len(files), figsize=(5.5 * len(files), 4.2), squeeze=False)
pressure_fig, pressure_axes = plt.subplots(1, len(files), figsize=(4.5 * len(files), 4.5),
                                           squeeze=False)
for n, path in enumerate(files):
    stem = path[:-4]
    g = geometry(stem + ".geometry")
    name = g["material"]
    data = np.loadtxt(path)
    t, drive, load, weight, lift, bonded, sigma_base, du = (data[:, k] for k in range(8))
    W = g["weight"]
    L = g["layer"][1] - g["layer"][0]              # layer thickness
    dt_f = g["nevery"] * g["dt"]
    mu = g["mu_d"] if g["mu_d"] > 0 else g["rho_f"] * g["nu"]     # the drag law's viscosity
    lines = [f"{name}: submerged weight W' = {W:.1f} Pa, layer {1e3 * L:.1f} mm, "
             f"porosity {g['porosity']:.3f}"]

    # Darcy flux before failure from the VTK output
    eps = g["porosity"]
    s2 = g["dspread"] ** 2
    d_eff = g["d"] * math.sqrt(1.0 + s2)
    k_ergun = eps**3 * d_eff**2 / (150.0 * (1.0 - eps) ** 2)
    d_inertial = g["d"] * (1.0 + s2) / (1.0 + s2 / 3.0)   # <d^3>/<d^2>: the 1.75 term's sum

    def ergun_flux(gradient):
        """superficial flux under a pressure gradient by Ergun's law (its viscous and inertial
        terms; the drag law at porosity < 0.8)"""
        b = mu / k_ergun
        a = 1.75 * g["rho_f"] * (1.0 - eps) / (eps**3 * d_inertial)
        return 2.0 * gradient / (b + math.sqrt(b * b + 4.0 * a * gradient))

    cs2 = (g["dx"] / dt_f) ** 2 / 3.0                  # p = c_s^2 rho
    distinct = np.concatenate(([True], np.diff(t) > 0))   # the last print may repeat a step
    v_layer = np.gradient(lift[distinct] * g["d"], t[distinct])   # the skeleton's velocity
    profiles = []
    seepage_drops = []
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
        z = origin[2] + (np.arange(shape[2]) + 0.5) * spacing[2]
        p = cs2 * density.mean(axis=(0, 1))
        profiles.append((tv, z, p - np.interp(g["layer"][1], z, p)))
        # the seepage's drop of excess pore pressure (over the drive's hydrostatic line) from
        # the layer's base (the filter's top) to the free fluid a diameter above it, against
        # the seepage load on the layer at that time, before failure (bonds intact; without
        # bonds, the base still bearing)
        excess = p - g["rho_f"] * a * z
        bearing = bonded[at] > 0.999 * bonded[1] if bonded[1] > 0 else sigma_base[at] > 0.1 * W
        if lift[at] < 0.02 and bearing and a > 0:
            drop = np.interp(g["layer"][0], z, excess) - np.interp(g["layer"][1] + g["d"], z,
                                                                   excess)
            # the flux relative to the skeleton (which moves at the layer's velocity)
            v_s = np.interp(tv, t[distinct], v_layer)
            seepage_drops.append((tv, drop, np.interp(tv, t, load), q - eps * v_s))
    if seepage_drops:
        # Darcy: the flux through the skeleton against Ergun's under the layer's own measured
        # pressure gradient
        local = np.mean([q / ergun_flux(drop / L) for _, drop, _, q in seepage_drops])
        lines.append(f"  Darcy flux under the layer's measured gradient: {local:.3f} x Ergun's "
                     f"({len(seepage_drops)} VTK frames; hydraulic conductivity by Ergun at mu_d "
                     f"{1e3 * ergun_flux(g['rho_f'] * 9.81):.3g} mm/s, the soil's K_soil "
                     f"{1e3 * g['K_soil']:.3g} mm/s)")
        failures.append(("Darcy flux / Ergun's", local, 1.0))

    ax = axes[0][n]
    ax.plot(t, 1e-3 * load, color="tab:blue", label="seepage load J on the layer")
    ax.axhline(1e-3 * W, color="gray", ls="--", label="submerged weight W'")
    material = calibrated(args.material, name)
    risen = lift > 0.02
    if name == "sand" or material is None or not np.any(bonded > 0.5):
        # the heave's onset: the effective stress at the base, smoothed over 5 prints (the
        # cohesionless contacts rattle), reaches zero
        # Terzaghi: the effective stress at the base falls as sigma' = W' - J while the layer
        # rests (quasi-static); the heave's load J_c is where it reaches zero, extrapolated by a
        # straight line through the unloading between 0.8 and 0.2 W' (the base's contacts then
        # open gradually while the layer starts to move)
        i_c = W / (g["rho_f"] * 9.81 * L)
        resting = (sigma_base < 0.8 * W) & (sigma_base > 0.2 * W) & (t > 0.0)
        if np.count_nonzero(resting) >= 5:
            slope, J_c = np.polyfit(sigma_base[resting], load[resting], 1)
            du_slope, du_c = np.polyfit(sigma_base[resting], du[resting], 1)
            lines.append(f"  heave: the base's effective stress reaches zero at J_c = {J_c:.1f} Pa"
                         f" = {J_c / W:.3f} W' (quasi-static slope dJ/dsigma' {slope:.3f}, "
                         f"Terzaghi: -1); critical hydraulic gradient i_c = (rho_s/rho_f - 1)"
                         f"(1 - n) = W' / (rho_f g L) = {i_c:.3f}, measured J_c / (rho_f g L) = "
                         f"{J_c / (g['rho_f'] * 9.81 * L):.3f}")
            lines.append(f"  inside the layer (a fifth of it from each face): excess pore "
                         f"pressure drop at J_c {du_c:.1f} Pa = {du_c / g['weight_mid']:.3f} x "
                         f"the submerged weight between its planes")
            heave_checks.append(("heave: seepage load at zero effective stress", J_c / W, 1.0))
            if seepage_drops:
                ratio = np.mean([drop / J for _, drop, J, _ in seepage_drops])
                lines.append(f"  the fluid's excess pore pressure drop across the layer: "
                             f"{ratio:.3f} x J ({len(seepage_drops)} VTK frames while the base "
                             f"bears): hydraulic gradient at the heave {ratio * J_c / W:.3f} i_c")
                heave_checks.append(("heave: hydraulic gradient", ratio * J_c / W, 1.0))
        else:
            lines.append("  no heave: the base's effective stress did not fall below 0.2 W'")
            heave_checks.append(("heave", math.inf, 1.0))
        if np.any(risen):
            onset = int(np.argmax(risen))
            lines.append(f"  J when the layer has risen 0.02 d: "
                         f"{load[max(0, onset - 5):onset + 1].mean() / W:.3f} W' at "
                         f"{1e3 * t[onset]:.1f} ms; mean J while rising "
                         f"{load[risen].mean() / W:.3f} W'")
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
bad = []
for checks, tol in ((failures, args.check), (heave_checks, args.check_heave)):
    if tol is not None:
        bad += [(what, v, tol) for what, v, ref in checks if not abs(v / ref - 1.0) <= tol]
for what, v, tol in bad:
    print(f"check failed: {what} = {v:.3f} x reference (tolerance {tol})")
sys.exit(1 if bad else 0)
