#!/usr/bin/python3
"""Brazilian test of examples/brazilian: brazilian.dat -> brazilian.png, checks against theory.

Elastic stage, at the disc centre (mean over the central cylinder of radius D/8): for a load P
spread uniformly over two opposite arcs of half-angle alpha (Hondros; superposing pairs of
diametral point loads, each giving +2 dP/(pi D t) across and -6 dP/(pi D t) along its line)
    sigma_xx = f_x 2P/(pi D t),  f_x = (sin 2a - a)/sin a      (1 for a point load)
    sigma_zz = f_z 2P/(pi D t),  f_z = -(a + sin 2a)/sin a     (-3 for a point load)
Strength: bonds break at a strain (eps_max), so the disc splits when the centre's tensile strain
(sigma_xx - nu sigma_zz)/E (plane stress) reaches the strain at which the direct tension test
peaks, sigma_t/E: sigma_xx = sigma_t/(1 - nu f_z/f_x), i.e. a splitting stress 2P/(pi D t) of
    sigma_t / (f_x - nu f_z)
below sigma_t (the maximum tensile strain criterion; 2P/(pi D t) = sigma_t holds for a stress
criterion).  sigma_t and nu are the calibrated values of the material file.
"""
import argparse
import math
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

parser = argparse.ArgumentParser()
parser.add_argument("data", nargs="?", default="brazilian.dat")
parser.add_argument("--geometry", default="brazilian.geometry")
parser.add_argument("--material", default=None, help="material file (calibrated sigma_t, nu)")
parser.add_argument("--name", default="clay")
parser.add_argument("--alpha", type=float, default=15.0, help="half-angle of the caps [deg]")
parser.add_argument("--check", nargs=2, type=float, metavar=("ELASTIC_TOL", "STRENGTH_TOL"),
                    help="exit 1 unless the centre stresses are within ELASTIC_TOL of Hondros "
                    "and the splitting stress within STRENGTH_TOL of the strain criterion")
args = parser.parse_args()


def calibrated(path, name):
    """sigma_t [Pa] and nu measured by tools/mca_calibrate.py for material NAME."""
    text = open(path).read()
    block = text[text.index(f"# {name}:"):]
    m = re.search(r"virtual tension test[^\n]*nu = ([0-9.]+), sigma_t = ([0-9.]+) kPa", block)
    return float(m.group(2)) * 1e3, float(m.group(1))


geometry = open(args.geometry).read()
D, t = (float(v) for v in re.search(r"D (\S+) m, t (\S+) m", geometry).groups())
data = np.loadtxt(args.data)
closing, P, sxx, szz, bonded = data[:, 1], data[:, 2], data[:, 5], data[:, 6], data[:, 7]
nominal = 2.0 * P / (math.pi * D * t)
a = math.radians(args.alpha)
f_x = (math.sin(2 * a) - a) / math.sin(a)
f_z = -(a + math.sin(2 * a)) / math.sin(a)

broken = np.nonzero(bonded < 1.0)[0]
first_break = broken[0] if len(broken) else len(P)
elastic = (np.arange(len(P)) < first_break) & (P > 0.2 * P[max(first_break - 1, 0)])
slope_x = np.polyfit(nominal[elastic], sxx[elastic], 1)[0]
slope_z = np.polyfit(nominal[elastic], szz[elastic], 1)[0]
peak = int(np.argmax(P))
print(f"D = {100*D:.1f} cm, t = {100*t:.2f} cm; elastic centre stresses / (2P/(pi D t)): "
      f"sigma_xx {slope_x:.3f} (Hondros {f_x:.3f}), sigma_zz {slope_z:.3f} (Hondros {f_z:.3f})")
print(f"peak load {P[peak]:.2f} N at closing {1e3*closing[peak]:.3f} mm: splitting stress "
      f"2P/(pi D t) = {nominal[peak]/1e3:.3f} kPa, centre sigma_xx {sxx[peak]/1e3:.3f} kPa")
prediction = None
if args.material:
    sigma_t, nu = calibrated(args.material, args.name)
    prediction = sigma_t / (f_x - nu * f_z)
    print(f"direct tension (calibration): sigma_t = {sigma_t/1e3:.3f} kPa, nu = {nu:.3f}; "
          f"maximum tensile strain criterion: 2P/(pi D t) = {prediction/1e3:.3f} kPa "
          f"(ratio measured/predicted {nominal[peak]/prediction:.3f}, "
          f"measured/sigma_t {nominal[peak]/sigma_t:.3f})")

fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.2))
ax1.plot(1e3 * closing, P, color="tab:brown", label="load P")
ax1.set_xlabel("closing of the caps [mm]")
ax1.set_ylabel("load P [N]")
ax1b = ax1.twinx()
ax1b.plot(1e3 * closing, bonded, ":", color="tab:blue", label="bonds intact")
ax1b.set_ylabel("fraction of bonds intact (dotted)")
ax1b.set_ylim(0, 1.05)
if prediction:
    ax1.axhline(prediction * math.pi * D * t / 2, color="gray", ls="--",
                label=f"strain criterion, {prediction/1e3:.2f} kPa")
ax1.legend(loc="lower right")
ax1.set_title("Load-closing curve")
upto = np.arange(len(P)) <= peak
ax2.plot(nominal[upto] / 1e3, sxx[upto] / 1e3, ".", color="tab:red", ms=3, label="sigma_xx centre")
ax2.plot(nominal[upto] / 1e3, szz[upto] / 1e3, ".", color="tab:blue", ms=3, label="sigma_zz centre")
x = np.array([0.0, nominal[peak]]) / 1e3
ax2.plot(x, f_x * x, color="tab:red", label=f"Hondros {f_x:.2f} x 2P/(pi D t)")
ax2.plot(x, f_z * x, color="tab:blue", label=f"Hondros {f_z:.2f} x 2P/(pi D t)")
ax2.set_xlabel("2P/(pi D t) [kPa]")
ax2.set_ylabel("mean stress at the centre [kPa] (tension > 0)")
ax2.legend(fontsize=8)
ax2.set_title(f"Centre stresses up to the peak (caps 2 x {args.alpha:g} deg)")
fig.tight_layout()
fig.savefig("brazilian.png", dpi=120)

if args.check:
    tol_e, tol_s = args.check
    errors = []
    for name, got, want in (("sigma_xx", slope_x, f_x), ("sigma_zz", slope_z, f_z)):
        if abs(got / want - 1.0) > tol_e:
            errors.append(f"{name}/(2P/(pi D t)) = {got:.3f}, Hondros {want:.3f}")
    if prediction is None:
        errors.append("--check needs --material")
    elif abs(nominal[peak] / prediction - 1.0) > tol_s:
        errors.append(f"splitting stress {nominal[peak]:.4g} Pa vs strain criterion "
                      f"{prediction:.4g} Pa")
    if errors:
        raise SystemExit("; ".join(errors) + f" (tolerances {tol_e:.0%}, {tol_s:.0%})")
    print(f"centre stresses within {tol_e:.0%} of Hondros, splitting stress within {tol_s:.0%} "
          "of the strain criterion")
