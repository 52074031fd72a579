#!/usr/bin/env python3
"""Settlement and excess pore pressure of examples/consolidation against Terzaghi's series
solution of one-dimensional consolidation (single drainage, drained at the loaded row, held
row impermeable):
  U(T_v) = 1 - sum_m 2/M^2 exp(-M^2 T_v),  u(Z, T_v)/sigma = sum_m 2/M sin(M Z) exp(-M^2 T_v),
  M = (2m + 1) pi / 2, Z = depth below the drained boundary / H.
Writes consolidation.png (U against T_v, isochrones), prints the comparison.
Usage: plot.py [--check TOL_U TOL_P]: exit 1 if U at T_v = 0.1, 0.5, 1 (those reached) differs
from Terzaghi's by more than TOL_U (relative) or an isochrone at T_v = 0.1, 0.2, 0.5, 1 by more
than TOL_P sigma at any row."""
import math
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

TERMS = 200


def degree(tv):
    """Terzaghi's average degree of consolidation U(T_v)"""
    tv = np.asarray(tv, dtype=float)
    total = np.zeros_like(tv)
    for m in range(TERMS):
        big_m = (2 * m + 1) * math.pi / 2
        total += 2.0 / big_m**2 * np.exp(-big_m**2 * tv)
    return 1.0 - total


def excess(depth, tv):
    """Terzaghi's excess pore pressure / sigma at depth Z = z / H below the drained boundary"""
    depth = np.asarray(depth, dtype=float)
    if tv <= 0.0:
        return np.ones_like(depth)
    total = np.zeros_like(depth)
    for m in range(TERMS):
        big_m = (2 * m + 1) * math.pi / 2
        total += 2.0 / big_m * np.sin(big_m * depth) * math.exp(-big_m**2 * tv)
    return total


def geometry():
    text = open("consolidation.geometry").read()
    value = {k: float(re.search(k + r" ([0-9.eE+-]+)", text).group(1))
             for k in ("d", "layer", "sigma", "c_v")}
    value["rows"] = int(re.search(r"\((\d+) rows\)", text).group(1))
    return value


def profiles(rows, d):
    """{timestep: excess pore pressure per row against the loaded (top) row, bottom first}"""
    out, step, values = {}, None, []
    for line in open("consolidation.profile"):
        if line.startswith("#"):
            continue
        fields = line.split()
        if len(fields) == 3:
            if step is not None:
                out[step] = values
            step, values = int(fields[0]), []
        elif int(fields[2]) > 0:
            values.append(float(fields[3]))
    if step is not None:
        out[step] = values
    return {s: np.array(v[:rows]) - v[rows - 1] for s, v in out.items() if len(v) >= rows}


def main():
    args = sys.argv[1:]
    tol_u = tol_p = None
    if "--check" in args:
        at = args.index("--check")
        tol_u, tol_p = float(args[at + 1]), float(args[at + 2])
    g = geometry()
    data = np.loadtxt("consolidation.dat", comments="#")
    tv, u_deg, u_base = data[:, 0], data[:, 1], data[:, 3]
    H, d, rows = g["layer"], g["d"], g["rows"]
    # depth of each row's centre below the loaded row, over H
    depth = (rows - 1 - np.arange(rows)) * d / H
    prof = profiles(rows, d)
    steps = sorted(prof)
    dt_tv = tv[1] / 100 if len(tv) > 1 else 0.0    # T_v per step (fix print every 100 steps)
    failures = []

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4.2))
    grid = np.logspace(-3, math.log10(max(tv.max(), 1e-3)), 200)
    ax1.semilogx(grid, degree(grid), color="gray", label="Terzaghi")
    ax1.semilogx(tv[1:], u_deg[1:], color="tab:blue", label="MCA + lattice Boltzmann")
    ax1.set_xlabel("time factor T_v = c_v t / H^2")
    ax1.set_ylabel("degree of consolidation U = s / s_inf")
    ax1.invert_yaxis()
    ax1.legend()
    print("T_v     U (model)  U (Terzaghi)  difference")
    for target in (0.1, 0.5, 1.0):
        if tv.max() < target:
            continue
        model = float(np.interp(target, tv, u_deg))
        exact = float(degree(target))
        rel = model / exact - 1.0
        print(f"{target:4.1f}    {model:.4f}     {exact:.4f}        {100 * rel:+.1f} %")
        if tol_u is not None and not abs(rel) <= tol_u:
            failures.append(f"U at T_v = {target}: {100 * rel:+.1f} % (tolerance {100 * tol_u} %)")
    zz = np.linspace(0.0, 1.0, 100)
    print("T_v     largest |u - u_Terzaghi| / sigma over the rows")
    for target in (0.1, 0.2, 0.5, 1.0):
        near = [s for s in steps if abs(s * dt_tv - target) < 0.5 * dt_tv * 100]
        if not near or dt_tv == 0.0:
            continue
        s = near[0]
        model = prof[s] / g["sigma"]
        dev = float(np.abs(model - excess(depth, s * dt_tv)).max())
        print(f"{target:4.1f}    {dev:.4f}")
        ax2.plot(excess(zz, s * dt_tv), zz, color="gray")
        ax2.plot(model, depth, "o", color="tab:blue", ms=4)
        ax2.annotate(f"T_v = {target}", (float(excess(0.55, s * dt_tv)), 0.55), fontsize=8)
        if tol_p is not None and not dev <= tol_p:
            failures.append(f"isochrone at T_v = {target}: {dev:.3f} sigma (tolerance {tol_p})")
    ax2.set_xlabel("excess pore pressure / sigma")
    ax2.set_ylabel("depth below the drained boundary / H")
    ax2.invert_yaxis()
    ax2.set_title("isochrones: Terzaghi (lines), rows of automata (dots)", fontsize=9)
    fig.tight_layout()
    fig.savefig("consolidation.png", dpi=120)
    print(f"base excess pore pressure at the end: {u_base[-1]:.4f} sigma (T_v = {tv[-1]:.2f})")
    if failures:
        sys.exit("consolidation check failed: " + "; ".join(failures))


if __name__ == "__main__":
    main()
