#!/usr/bin/env python3
"""check_replicate.py ORIGINAL.data REPLICATED.data NX NY NZ

Every MCA bond entry of the replicated system must be an entry of the original one, seen from
the same place in its cell: the automaton's position within the old box, the vector to its
partner (minimum image in each box), state, r0 and histories - and each original entry must
appear exactly NX*NY*NZ times.  A partner taken from the wrong copy changes the vector by a
whole old box length."""
import sys
from collections import Counter


def read(path):
    box, atoms, entries, section = [None] * 3, {}, [], None
    for line in open(path):
        words = line.split("#")[0].split()
        if not words:
            continue
        if len(words) == 4 and words[2].endswith("lo") and words[3].endswith("hi"):
            box["xyz".index(words[2][0])] = (float(words[0]), float(words[1]))
            continue
        if words[0] in ("Atoms", "Velocities", "Pair", "MCA"):
            section = words[0]
            continue
        if section == "Atoms":
            atoms[int(words[0])] = [float(v) for v in words[4:7]]
        elif section == "MCA":
            entries.append((int(words[0]), int(words[1]), words[2:]))
    return box, atoms, entries


def keys(path, cell):
    box, atoms, entries = read(path)
    length = [hi - lo for lo, hi in box]
    out = Counter()
    for i, j, rest in entries:
        xi, xj = atoms[i], atoms[j]
        place = tuple(round((xi[d] - box[d][0]) % cell[d], 8) % round(cell[d], 8) for d in range(3))
        vec = []
        for d in range(3):
            v = xj[d] - xi[d]
            v -= length[d] * round(v / length[d])
            vec.append(round(v, 8) + 0.0)
        out[place + tuple(vec) + tuple(rest)] += 1
    return out, len(atoms)


orig_box = read(sys.argv[1])[0]
cell = [hi - lo for lo, hi in orig_box]
nrep = int(sys.argv[3]) * int(sys.argv[4]) * int(sys.argv[5])
orig, natoms_orig = keys(sys.argv[1], cell)
new, natoms_new = keys(sys.argv[2], cell)
expected = Counter({k: n * nrep for k, n in orig.items()})
if natoms_new != nrep * natoms_orig:
    sys.exit(f"FAIL: {natoms_new} atoms, expected {nrep} x {natoms_orig}")
if new != expected:
    missing = sum((expected - new).values())
    extra = sum((new - expected).values())
    sys.exit(f"FAIL: {extra} entries not in the original, {missing} original entries missing")
states = Counter(k[6] for k in orig.elements())
print(f"replicate OK: {natoms_new} atoms, {sum(new.values())} entries, each original entry "
      f"{nrep} times (states {dict(states)})")
