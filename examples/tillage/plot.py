#!/usr/bin/python3
"""Draught of examples/tillage: tillage.dat -> tillage.png, against the soil-cutting wedge model.

Wedge model (McKyes & Ali 1977 without its side crescents, i.e. the plane-strain limit of a
wide blade; Coulomb's passive wedge with cohesion): a vertical blade of depth d pushes a soil
wedge bounded by the blade, the surface and a failure plane rising at angle beta from the tip.
Per unit width, with the wedge weight W = gamma d^2 cot(beta)/2, the cohesion force
C = c d / sin(beta) along the plane, friction phi on the plane and delta on the blade, the force
balance gives the blade force
    P = [W + C (sin b + cos b cot(b + phi))] / (cos delta cot(b + phi) - sin delta),
and the draught H = P cos(delta) minimised over beta (for delta = 0 it is Rankine's passive
force gamma d^2 K_p/2 + 2 c d sqrt(K_p), K_p = tan^2(45 + phi/2), which the script checks).
c and phi of the MCA clay come from a two-point Mohr-Coulomb fit to its unconfined compressive
strength q_u (examples/uniaxial) and tensile strength sigma_t (tools/mca_calibrate.py):
    sin(phi) = (q_u - sigma_t)/(q_u + sigma_t),   c = sqrt(q_u sigma_t)/2.
"""
import argparse
import math
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

parser = argparse.ArgumentParser()
parser.add_argument("data", nargs="?", default="tillage.dat")
parser.add_argument("--geometry", default="tillage.geometry")
parser.add_argument("--qu", type=float, default=14.0e3,
                    help="unconfined compressive strength [Pa] (examples/uniaxial, 4 packings)")
parser.add_argument("--sigma-t", type=float, default=8.18e3,
                    help="tensile strength [Pa] (potentials/soil.mca, clay)")
parser.add_argument("--bulk-density", type=float, default=1800.0)
parser.add_argument("--mu-blade", type=float, default=0.4, help="soil-blade friction (clay mu)")
parser.add_argument("--check", type=float, metavar="FACTOR",
                    help="exit 1 unless the peak draught is within FACTOR (ratio) of the model")
args = parser.parse_args()


def wedge_draught(depth, gamma, c, phi, delta):
    """Minimum over beta of the horizontal blade force per unit width, and the critical beta."""
    best = (math.inf, None)
    for b in np.radians(np.linspace(1.0, 89.0, 8801)):
        cot = 1.0 / math.tan(b + phi) if b + phi < math.pi / 2 else -1.0
        denom = math.cos(delta) * cot - math.sin(delta)
        if denom <= 0.0:
            continue
        W = gamma * depth**2 / math.tan(b) / 2.0
        C = c * depth / math.sin(b)
        P = (W + C * (math.sin(b) + math.cos(b) * cot)) / denom
        best = min(best, (P * math.cos(delta), b))
    return best


geometry = open(args.geometry).read()
depth = float(re.search(r"depth (\S+) m", geometry).group(1))
speed = float(re.search(r"speed (\S+) m/s", geometry).group(1))
gamma = args.bulk_density * 9.81
phi = math.asin((args.qu - args.sigma_t) / (args.qu + args.sigma_t))
c = math.sqrt(args.qu * args.sigma_t) / 2.0
delta = math.atan(args.mu_blade)
# the wedge solution reduces to Rankine for a smooth blade
Kp = math.tan(math.pi / 4 + phi / 2) ** 2
rankine = gamma * depth**2 * Kp / 2 + 2 * c * depth * math.sqrt(Kp)
assert abs(wedge_draught(depth, gamma, c, phi, 0.0)[0] / rankine - 1.0) < 1e-4
model, beta = wedge_draught(depth, gamma, c, phi, delta)

data = np.loadtxt(args.data)
travel, draught, bonded = data[:, 1], data[:, 2], data[:, 4]
peak = int(np.argmax(draught))
after = travel > travel[peak]
mean_after = draught[after].mean() if after.any() else float("nan")
mean_all = draught[travel > 0].mean()
print(f"MCA clay: q_u {args.qu/1e3:.1f} kPa, sigma_t {args.sigma_t/1e3:.2f} kPa -> c = {c/1e3:.2f} "
      f"kPa, phi = {math.degrees(phi):.1f} deg; blade friction delta = {math.degrees(delta):.1f} "
      f"deg, depth {100*depth:.1f} cm, speed {speed:g} m/s")
print(f"wedge model: draught {model:.0f} N/m (failure plane at {math.degrees(beta):.1f} deg, "
      f"rupture distance {100*depth/math.tan(beta):.1f} cm; Rankine smooth blade {rankine:.0f} N/m)")
print(f"MCA: peak draught {draught[peak]:.0f} N/m at travel {1e3*travel[peak]:.1f} mm "
      f"(ratio to the model {draught[peak]/model:.2f}); mean over the travel {mean_all:.0f} N/m, "
      f"after the peak {mean_after:.0f} N/m; "
      f"bonds intact at the end {100*bonded[-1]:.0f} %")

fig, ax = plt.subplots(figsize=(7, 4))
ax.plot(1e3 * travel, draught, color="tab:brown", label="draught (MCA)")
ax.axhline(model, color="gray", ls="--", label=f"wedge model {model:.0f} N/m")
ax.set_xlabel("blade travel [mm]")
ax.set_ylabel("draught per unit width [N/m]")
ax2 = ax.twinx()
ax2.plot(1e3 * travel, bonded, ":", color="tab:blue")
ax2.set_ylabel("fraction of bonds intact (dotted)")
ax2.set_ylim(0, 1.05)
ax.legend(loc="upper right")
ax.set_title(f"Vertical blade, depth {100*depth:.0f} cm, {speed:g} m/s, bonded clay (pair_style mca)")
fig.tight_layout()
fig.savefig("tillage.png", dpi=120)
if args.check:
    ratio = draught[peak] / model
    if not (1.0 / args.check <= ratio <= args.check):
        raise SystemExit(f"peak draught / wedge model = {ratio:.2f}, outside 1/{args.check:g}..{args.check:g}")
    print(f"peak draught within a factor {args.check:g} of the wedge model")
