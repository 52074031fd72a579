"""lammps_mca from Python: an input run through the module, compute mca/atom read with numpy.

A simple cubic bar of 8 x 2 x 2 touching automata bonded to its nearest neighbours has
7*2*2 + 8*1*2 + 8*2*1 = 60 bonds: column 1 of compute mca/atom (bonds now) sums to 2 x 60 over
the 32 automata (each bond is an entry of both), the 8 at the ends of the bar have 3 bonds and
the others 4, damage 0.  After `clear` the styles are still there (the same bar again); after
the 4 bonds across the middle are broken, 56 bonds remain and compute mca/fragment/atom counts
2 fragments.
    PYTHONPATH=build/python python3 tests/python/test_lammps_mca.py
"""

import sys

import numpy as np

import lammps_mca

BAR = """
units        lj
atom_style   mca
boundary     f f f
comm_modify  vel yes
lattice      sc 1.0
region       box block -0.5 7.5 -0.5 1.5 -0.5 1.5 units box
create_box   1 box
create_atoms 1 box
set          atom * diameter 1.0 density 1.0
pair_style   mca
pair_coeff   * * k 1000 eps_max 0.05 chi 0 g 10 eta 0 eta_n 0 mu 0.5
mca_bonds    create all all tol 0.01
compute      dmg all mca/atom
compute      frag all mca/fragment/atom
thermo_style custom step c_frag
fix          nve all nve/sphere
run          10
"""


def bar_bonds(lmp):
    dmg = lammps_mca.compute_atom_array(lmp, "dmg")
    return dmg[:, 0], dmg[:, 2]


def main():
    failures = []
    lmp = lammps_mca.lammps(cmdargs=["-log", "none"])
    lmp.commands_string(BAR)
    bonds, damage = bar_bonds(lmp)
    if bonds.shape != (32,) or bonds.sum() != 120 or np.count_nonzero(bonds == 3) != 8:
        failures.append(f"bonds per automaton: {bonds.tolist()} (32 values, sum 120, eight 3s)")
    if np.any(damage != 0.0):
        failures.append(f"damage of an intact bar: {damage.tolist()}")
    lmp.command("clear")
    lmp.commands_string(BAR)    # the styles survive `clear`
    lmp.commands_string("""
region left block INF 3.5 INF INF INF INF units box
group left region left
group right subtract all left
mca_bonds break left right
run 0
""")
    bonds, _ = bar_bonds(lmp)
    from lammps import LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR

    fragments = lmp.extract_compute("frag", LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR)
    if bonds.sum() != 2 * 56 or fragments != 2:
        failures.append(f"after the cut: {bonds.sum() / 2} bonds, {fragments} fragments (56, 2)")
    lmp.close()
    for f in failures:
        print("FAILED:", f)
    if failures:
        return 1
    print("lammps_mca python OK")
    return 0


if __name__ == "__main__":
    sys.exit(main())
