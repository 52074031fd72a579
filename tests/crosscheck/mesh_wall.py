#!/usr/bin/env python3
"""Cross-check of fix mca/mesh against LIGGGHTS 3.8 (fix mesh/surface + fix wall/gran model
hooke/stiffness tangential history): a sphere hitting a flat STL plate of two triangles at an
angle, inside a triangle and on the shared diagonal, sticking and sliding, with and without
damping; against the linear spring-dashpot restitution as well.

Each case runs mesh_wall.{mca,liggghts}.in with the same -var values in a temporary directory
(the plate written there) and compares the final velocity and spin.  Tolerances: the normal
law is the same in both codes (v_z to 1e-8: round-off of 4000 steps); the tangential force's
lever arm is the contact point's distance R - delta in fix mca/mesh and the radius in
LIGGGHTS, so the tangential outcomes differ by up to delta_max / R = 7e-5 (tolerance 2e-4);
the restitution against exp(-zeta pi / sqrt(1 - zeta^2)) to 1e-3 (the dashpot acts on
half-step velocities, contact on and off within a step: O(zeta w0 dt)); sticking with
kt = 2/7 kn against the exact reversal of the slip, dv_x = -(4/7) v_x (2e-4, lever arm).

usage: mesh_wall.py --lmp-mca PATH --liggghts PATH [--table FILE.rst] [--keep DIR]
Exit status 0 when every comparison is within its tolerance, 1 otherwise.
"""

import argparse
import math
import os
import shutil
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from lammps_mca.run import lammps_command, run_lammps  # noqa: E402
from lammps_mca.table import write_table  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
R, RHO, KN = 1.0e-3, 2500.0, 2.0e7
MASS = 4.0 / 3.0 * math.pi * R**3 * RHO
KT = 2.0 / 7.0 * KN
TOL_NORMAL, TOL_TANGENTIAL, TOL_ANALYTIC = 1e-8, 2e-4, 1e-3

PLATE = """solid plate
facet normal 0 0 1
 outer loop
  vertex -5e-3 -5e-3 0
  vertex 5e-3 -5e-3 0
  vertex 5e-3 5e-3 0
 endloop
endfacet
facet normal 0 0 1
 outer loop
  vertex -5e-3 -5e-3 0
  vertex 5e-3 5e-3 0
  vertex -5e-3 5e-3 0
 endloop
endfacet
endsolid plate
"""


def dashpot_for_restitution(e):
    zeta = -math.log(e) / math.sqrt(math.pi**2 + math.log(e)**2)
    return 2.0 * zeta * math.sqrt(KN * MASS)


# name, (x0, y0), c, mu, vx: the plate's diagonal runs through (0, 0)
CASES = [
    ("inside, sticking", (1e-3, -2e-3), 0.0, 0.5, 0.05),
    ("shared edge, sticking", (0.0, 0.0), 0.0, 0.5, 0.05),
    ("inside, sliding, e = 0.6", (1e-3, -2e-3), dashpot_for_restitution(0.6), 0.1, 0.1),
    ("shared edge, sliding, e = 0.6", (0.0, 0.0), dashpot_for_restitution(0.6), 0.1, 0.1),
]


def run_case(args, workdir, code, x0, y0, c, mu, vx):
    exe = args.lmp_mca if code == "mca" else args.liggghts
    out = f"mesh.{code}.txt"
    variables = {"R": R, "rho": RHO, "kn": KN, "c": c, "kt": KT, "mu": mu, "x0": x0, "y0": y0,
                 "vx": vx, "vz": -0.1, "out": out}
    cmd = lammps_command(exe, os.path.join(HERE, f"mesh_wall.{code}.in"), f"log.{code}",
                         variables)
    if code == "liggghts":    # it writes to the screen while reading a mesh (see its input)
        cmd = [a for a in cmd if a not in ("-screen", "none")]
    run_lammps(cmd, workdir, log=f"log.{code}", timeout=300, expect=[out])
    return [float(v) for v in open(os.path.join(workdir, out)).read().split()]


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--lmp-mca", required=True)
    p.add_argument("--liggghts", required=True)
    p.add_argument("--table")
    p.add_argument("--keep")
    args = p.parse_args()
    workdir = args.keep or tempfile.mkdtemp(prefix="mesh_wall.")
    os.makedirs(workdir, exist_ok=True)
    with open(os.path.join(workdir, "plate.stl"), "w") as f:
        f.write(PLATE)
    rows, failed = [], []

    def check(name, what, mca, ref, tol, scale=None):
        err = abs(mca - ref) / (abs(scale) if scale else abs(ref))
        rows.append((name, what, f"{mca:.8g}", f"{ref:.8g}", f"{err:.1e}", f"{tol:g}"))
        if not err <= tol:
            failed.append(f"{name}: {what} {mca} vs {ref} (relative {err:.2e} > {tol:g})")

    for name, (x0, y0), c, mu, vx in CASES:
        mca = run_case(args, workdir, "mca", x0, y0, c, mu, vx)
        lig = run_case(args, workdir, "liggghts", x0, y0, c, mu, vx)
        zeta = c / (2.0 * math.sqrt(KN * MASS))
        e = math.exp(-zeta * math.pi / math.sqrt(1.0 - zeta**2))
        check(name, "v_z / v0 vs analytic e", mca[3] / 0.1, e, TOL_ANALYTIC)
        check(name, "v_z vs LIGGGHTS", mca[3], lig[3], TOL_NORMAL)
        if c == 0.0:
            # sticking on a wall with kt = 2/7 kn: the slip's effective mass 2m/7 oscillates
            # at the normal frequency, so the slip reverses exactly: dv_x = -(4/7) v_x
            check(name, "dv_x vs analytic -4/7 v_x", mca[2] - vx, -4.0 / 7.0 * vx,
                  TOL_TANGENTIAL)
        check(name, "dv_x vs LIGGGHTS", mca[2] - vx, lig[2] - vx, TOL_TANGENTIAL)
        check(name, "w_y vs LIGGGHTS", mca[4], lig[4], TOL_TANGENTIAL)

    head = ("case", "observable", "fix mca/mesh", "reference", "rel. diff", "tolerance")
    write_table(sys.stdout, head, rows, False)
    if args.table:
        with open(args.table, "w") as fp:
            write_table(fp, head, rows, True)
    if not args.keep:
        shutil.rmtree(workdir)
    for f in failed:
        print("FAIL:", f)
    print("mesh_wall: all within tolerance" if not failed else f"mesh_wall: {len(failed)} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
