#!/usr/bin/env python3
"""Check the VTK collection of fix lbe_d3q19 with automata (tests/cli/lbe_vtk_automata.in, both
parts run): PREFIX.pvd lists every output of both runs (steps 10, 20, ..., 60 at time = step dt,
the fluid as part 0 and the automata as part 1); each fluid pvti tiles the box (read_pvti); each
automata pvtp holds every automaton once, with the position, velocity, radius, type,
hydrodynamic force and pore pressure of the dump written at the same step (to the 10 digits of
the VTK file).  With "uncoupled" (couple none: no per-atom array) the automata carry id, type,
radius and velocity only.  Usage: check_vtk_automata.py PREFIX NATOMS [uncoupled]"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "tools"))
from lammps_mca.vtk import read_pvd, read_pvti, read_pvtp  # noqa: E402

prefix, natoms = sys.argv[1], int(sys.argv[2])
coupled = len(sys.argv) < 4 or sys.argv[3] != "uncoupled"
entries = read_pvd(prefix + ".pvd")
steps = list(range(10, 61, 10))
expected = [(float(s), part) for s in steps for part in (0, 1)]
if [(t, p) for t, p, _ in entries] != expected:
    sys.exit(f"collection entries {[(t, p) for t, p, _ in entries]}, expected {expected}")
for time, part, path in entries:
    step = int(time)
    if part == 0:
        shape = read_pvti(path)[0]
        if shape != (8, 8, 8):
            sys.exit(f"{path}: {shape} cells, expected (8, 8, 8)")
        continue
    vtk = read_pvtp(path)
    dump = np.loadtxt(f"{prefix}.dump.{step}", skiprows=9)
    dump = dump[np.argsort(dump[:, 0])]
    order = np.argsort(vtk["id"])
    if len(order) != natoms or not np.array_equal(vtk["id"][order], dump[:, 0]):
        sys.exit(f"{path}: automata {sorted(vtk['id'])}, expected ids {dump[:, 0]}")
    columns = dict(type=dump[:, 1], radius=dump[:, 2], velocity=dump[:, 6:9])
    if coupled:
        columns.update(hydro_force=dump[:, 9:12], pore_pressure=dump[:, 12])
    elif any(name in vtk for name in ("hydro_force", "hydro_torque", "pore_pressure")):
        sys.exit(f"{path}: hydrodynamic fields without a coupling")
    columns["points"] = dump[:, 3:6]
    for name, ref in columns.items():
        got = vtk[name][order]
        scale = max(np.abs(ref).max(), 1e-300)
        if np.abs(got - ref).max() > 1e-9 * scale:
            sys.exit(f"{path}: {name} {got} differs from the dump's {ref}")
    if coupled and np.abs(columns["hydro_force"]).max() == 0.0:
        sys.exit(f"{path}: no hydrodynamic force on the automata")
print(f"VTK automata OK: {len(entries) // 2} outputs, {natoms} automata")
