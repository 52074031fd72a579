#!/usr/bin/env python3
"""The solver of the strength calibration (tools/lammps_mca/triaxial.py EnvelopeSolver) on a
specimen model whose sensitivities differ from the solver's starting ones: the response of
ln(sigma_t, q_u, K_p) of the specimen to ln(sigma_t, c, K_p) of the pair envelope is taken as
the differences measured between the first two iterations of the clay of
potentials/soil_mohr.mca (the specimen's q_u rising with the pair's sigma_t, its K_p with the
pair's c falling), plus a curvature.  Reference: the model's root, found to 1e-3 in ln (0.1 %,
far below the strength scatter of a specimen) within 8 iterations, also from a start 1.5x off
in every unknown, where the steps are capped at MAX_LOG_STEP; with a noise of +-5 % on every
measured value (a specimen's scatter) every unknown within 0.1 of the root after 5 iterations.  And the measured envelope functions against closed forms:
K_p(30 deg) = 3, q_u = 2 c sqrt(K_p), the round trip envelope -> ln -> envelope."""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from lammps_mca.triaxial import (MAX_LOG_STEP, EnvelopeSolver, from_log_envelope,  # noqa: E402
                                 log_envelope, passive_coefficient, specimen_strength,
                                 unconfined_strength)

failed = []


def check(condition, message):
    if not condition:
        failed.append(message)


check(abs(passive_coefficient(30.0) - 3.0) < 1e-12, "K_p(30 deg) != 3")
check(abs(unconfined_strength(10e3, 30.0) - 2 * 10e3 * math.sqrt(3.0)) < 1e-8, "q_u != 2c sqrt(Kp)")
envelope = dict(sigma_t=13.6e3, c=27.5e3, phi=40.0)
back = from_log_envelope(log_envelope(envelope))
check(all(abs(back[k] - envelope[k]) < 1e-9 * abs(envelope[k]) for k in envelope),
      f"round trip {back} != {envelope}")

# specimen model: y = y0 + A (x - x0) + 0.3 (x - x0)^2 elementwise
x0 = log_envelope(envelope)
y0 = specimen_strength(7.61e3, 16.77e3, 26.56)
A = np.array([[1.55, 0.0, 0.0], [0.9, 0.6, 0.3], [0.0, -0.8, 2.0]])


def specimen(x, noise=0.0, rng=np.random.default_rng(4711)):
    dx = np.asarray(x) - x0
    return y0 + A @ dx + 0.3 * dx * dx + noise * rng.uniform(-1.0, 1.0, 3)


target = specimen_strength(7.5e3, 15.9e3, 25.0)
for start, label in ((x0, "the hand-calibrated envelope"), (x0 + np.log(1.5), "1.5x off")):
    solver, x = EnvelopeSolver(target), np.array(start)
    for iteration in range(1, 9):
        y = specimen(x)
        if np.abs(y - target).max() < 1e-3:
            break
        x_new = solver.next(x, y)
        check(np.abs(x_new - x).max() <= MAX_LOG_STEP + 1e-12, f"{label}: step above the cap")
        x = x_new
    error = np.abs(specimen(x) - target).max()
    print(f"from {label}: {iteration} iteration(s), largest ln error {error:.2e}")
    check(error < 1e-3, f"from {label}: not converged in 8 iterations (ln error {error:.3g})")
# the root of the noise-free model, then the iteration on noisy measurements
root = x
solver, x = EnvelopeSolver(target), np.array(x0)
for iteration in range(5):
    x = solver.next(x, specimen(x, noise=0.05))
print(f"with 5 % noise: after 5 iterations {np.abs(x - root).max():.3f} from the root")
check(np.abs(x - root).max() < 0.1, f"with noise: {x} too far from the root {root}")
for message in failed:
    print("FAILED:", message)
print("envelope solver OK" if not failed else "envelope solver FAILED")
sys.exit(1 if failed else 0)
