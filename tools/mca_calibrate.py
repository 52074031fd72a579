#!/usr/bin/env python3
"""Calibrate pair_style mca coefficients with virtual tests and write a material file.

For each material, from its target Young's modulus E, Poisson ratio nu and tensile strength
sigma_t, this script
  1. packs a periodic box (ncell x ncell x 2 ncell mean diameters) of polydisperse automata
     (tools/virtual/in.pack: random insertion, frictionless compression, confinement at the
     pressure pstar k/d, relaxation),
  2. bonds the periodic cell and strains it along x, y and z in turn (uniaxial strain, the other
     directions fixed; tools/virtual/in.bulk): the Lame constants averaged over the three
     directions give the BULK E and nu - the material's moduli, without a free surface,
  3. cuts the packing open into a free specimen, bonds it and pulls it apart between two glued
     platens (tools/virtual/in.tension, examples/common/specimen.lmp, the same specimen as
     examples/uniaxial): the peak stress is sigma_t; extensometers on its middle half give the
     specimen's E and nu (recorded: a free specimen of this size is softer than the bulk, its
     surface automata have fewer bonds),
  4. updates the coefficients and repeats until bulk E, bulk nu and sigma_t are within tolerance:
       nu depends only on the ratio chi/k (at the fixed k_t = k/2): secant on lambda/mu-like
          x = nu/(1 - 2 nu), which is close to linear in chi/k (the affine estimate is linear);
       E is proportional to k at fixed chi/k and g/k: k *= E_target/E (chi, g follow);
       sigma_t ~ E eps_max for brittle bonds: eps_max *= (sigma_target/sigma_t)(E/E_target).
With --strength the script calibrates the STRENGTH of a material file's strength criterion
(break bond|stress|mohr: its pair envelope sigma_t, c, phi) instead: it pulls and compresses
the specimen of examples/triaxial (in.triaxial: cut from a periodic packing, glued platens,
membrane, drained, quasi-static) at the --confinements (default 0, 25, 50 kPa), fits the
Mohr-Coulomb envelope sigma_1 = q_u + K_p sigma_3 through the peaks (each the mean over the
packings of --seeds) and adjusts the pair envelope's sigma_t, c and phi by Newton's iteration
with fixed sensitivities (on the logarithms of sigma_t, c, K_p of the pair against sigma_t, q_u,
K_p of the specimen) until the specimen's tensile strength, c and phi are within --tol-sigma,
--tol-c, --tol-phi.  The output is the input file
with that material's line replaced and its comment block rewritten as a record of targets,
measured values, specimen and iterations.
The starting point is the affine estimate of tools/mca_affine_calibration.py; damping is 5 %
of critical for a bonded pair as there (--damping).  The material file records the measured
values, the packing and the number of iterations (provenance).  --verify tests a file on
another packing (--seed) or another automaton size (--diameter: the file's coefficients are
rescaled by the size-scaling rule of potentials/README.md first).

  tools/mca_calibrate.py --lmp build/lmp_mca --out potentials/soil.mca           # clay loam sand
  tools/mca_calibrate.py --lmp build/lmp_mca --target myclay 12e6 0.35 10e3 1850 0.45 --out my.mca
  tools/mca_calibrate.py --lmp build/lmp_mca --seed 99 --verify my.mca myclay 12e6 0.35 10e3
  tools/mca_calibrate.py --lmp build/lmp_mca --diameter 0.01 --verify my.mca myclay 12e6 0.35 10e3
  tools/mca_calibrate.py --lmp build/lmp_mca --strength potentials/soil_mohr.mca clay 8.3e3 15.9e3 25 \
      --out my_mohr.mca
"""
import argparse
import math
import os
import sys
from concurrent.futures import ThreadPoolExecutor

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import mca_affine_calibration as affine  # noqa: E402
from lammps_mca import material  # noqa: E402
from lammps_mca.run import LammpsError, lammps_command, run_lammps as run_command  # noqa: E402
from lammps_mca.triaxial import (EnvelopeSolver, from_log_envelope, log_envelope,  # noqa: E402
                                 mohr_coulomb, peak, specimen_strength, tensile_strength,
                                 unconfined_strength)

PHI_BONDED = 0.635   # volume fraction of the confined packing (measured: 0.633-0.640); sets density
ASPECT = 2.0         # height / width of the tension specimen
BULK_STRAIN = 0.3    # the bulk cells are strained to this fraction of eps_max (no bond breaks)
COMMON = os.path.join(HERE, "..", "examples", "common")


def run_lammps(args, script, variables, workdir, log=None):
    log = log or "log." + script[3:]
    cmd = lammps_command(args.lmp, os.path.join(HERE, "virtual", script), log,
                         {k: str(v) for k, v in variables.items()}, mpiexec=args.mpi)
    try:
        run_command(cmd, workdir, log)
    except LammpsError as error:
        sys.exit(f"mca_calibrate: {error}")


def make_packing(args, density, kpack, workdir):
    data = os.path.join(workdir, "pack.data")
    run_lammps(args, "in.pack", dict(d=args.diameter, dspread=args.dspread, density=density,
                                     ncell=args.ncell, phi=args.phi, pstar=args.pstar, seed=args.seed,
                                     aspect=ASPECT, kpack=kpack, data=data, common=COMMON),
               workdir)
    return data


def damping(k, density, d):
    """affine.ZETA (--damping) of critical damping of a bonded pair."""
    mass = density * math.pi * d**3 / 6.0
    eta_n = 2.0 * affine.ZETA * math.sqrt(k * mass / 2.0)
    return eta_n, eta_n * d


def coefficient_set(k, chi_ratio, eps_max, density, d, mu):
    eta_n, eta = damping(k, density, d)
    return dict(k=k, chi=chi_ratio * k, g=0.25 * k * d, eps_max=eps_max, eta=eta, eta_n=eta_n,
                mu=mu)


def analyse(path):
    """E, nu, sigma_t of a tension test (examples/common/specimen.lmp columns, compression > 0):
    extensometer fits over the intact part after the smooth start, the peak tensile stress."""
    data = np.loadtxt(path)
    stress, bonded, axial, lateral = -data[:, 1], data[:, 2], -data[:, 3], -data[:, 4]
    peak = int(np.argmax(stress))
    broken = np.nonzero(bonded < 1.0)[0]
    first_break = broken[0] if len(broken) else len(axial)
    window = (np.arange(len(axial)) < first_break) & \
        (axial > 0.25 * axial[max(first_break - 1, 0)])
    if window.sum() < 5:
        sys.exit(f"mca_calibrate: {path}: fewer than 5 points before the first bond breaks")
    young = np.polyfit(axial[window], stress[window], 1)[0]
    nu = np.polyfit(axial[window], lateral[window], 1)[0]
    return dict(E=float(young), nu=float(nu), sigma_t=float(stress[peak]),
                strain_peak=float(axial[peak]))


def tension_test(args, data, coeffs, density, E_guess, workdir, tag):
    wave = math.sqrt(E_guess / (density * PHI_BONDED))
    height = ASPECT * args.ncell * args.diameter
    erate = coeffs["eps_max"] * wave / (args.transits * height)   # quasi-static loading
    out = os.path.join(workdir, f"tension_{tag}.dat")
    run_lammps(args, "in.tension", dict(data=data, common=COMMON, d=args.diameter,
                                        density=density, tol=args.bond_tol, erate=erate,
                                        strain_max=args.strain_factor * coeffs["eps_max"],
                                        wave=wave, out=out, **coeffs), workdir)
    return analyse(out)


def box_lengths(data):
    """(lx, ly, lz) of a LAMMPS data file."""
    lengths = {}
    for line in open(data):
        words = line.split()
        if len(words) == 4 and words[2][1:] == "lo" and words[3][1:] == "hi":
            lengths[words[2][0]] = float(words[1]) - float(words[0])
        if len(lengths) == 3:
            return lengths["x"], lengths["y"], lengths["z"]
    sys.exit(f"mca_calibrate: {data}: no box bounds")


def lame_slopes(path):
    """d sigma_axial/d strain, d sigma_lateral/d strain of a bulk cell (in.bulk columns), fitted
    over the part after the first quarter of the strain."""
    data = np.loadtxt(path)
    strain, axial, lateral = data[:, 0], data[:, 1], data[:, 2]
    window = strain > 0.25 * strain.max()
    if window.sum() < 5:
        sys.exit(f"mca_calibrate: {path}: fewer than 5 points to fit")
    return np.polyfit(strain[window], axial[window], 1)[0], \
        np.polyfit(strain[window], lateral[window], 1)[0]


def bulk_test(args, data, coeffs, density, E_guess, workdir, tag):
    """Bulk E, nu of the periodic bonded cell: uniaxial strain along x, y, z in turn at the same
    number of wave transits as the tension test; lambda + 2 mu and lambda averaged over them."""
    wave = math.sqrt(E_guess / (density * PHI_BONDED))
    strain_max = BULK_STRAIN * coeffs["eps_max"]
    slopes = []
    for axis, (direction, length) in enumerate(zip("xyz", box_lengths(data)), start=1):
        out = os.path.join(workdir, f"bulk_{tag}_{direction}.dat")
        erate = strain_max * wave / (args.transits * length)    # quasi-static loading
        run_lammps(args, "in.bulk", dict(data=data, d=args.diameter, density=density,
                                         tol=args.bond_tol, dir=direction, axis=axis,
                                         erate=erate, strain_max=strain_max, out=out, **coeffs),
                   workdir, log=f"log.bulk_{direction}")
        slopes.append(lame_slopes(out))
    p_modulus, lam = np.mean(slopes, axis=0)
    shear = 0.5 * (p_modulus - lam)
    return dict(E=float(shear * (3.0 * lam + 2.0 * shear) / (lam + shear)),
                nu=float(lam / (2.0 * (lam + shear))),
                spread_M=float(np.ptp([m for m, _ in slopes]) / p_modulus))


def errors_of(bulk, tension, E_t, nu_t, sigma_t):
    return bulk["E"] / E_t - 1.0, bulk["nu"] - nu_t, tension["sigma_t"] / sigma_t - 1.0


def within(args, errors):
    return abs(errors[0]) <= args.tol_E and abs(errors[1]) <= args.tol_nu \
        and abs(errors[2]) <= args.tol_sigma


def describe(bulk, tension, errors):
    return (f"bulk E {bulk['E']/1e6:.3f} MPa, nu {bulk['nu']:.3f}, sigma_t "
            f"{tension['sigma_t']/1e3:.3f} kPa (errors {errors[0]:+.1%}, {errors[1]:+.3f}, "
            f"{errors[2]:+.1%}); free specimen E {tension['E']/1e6:.3f} MPa, "
            f"nu {tension['nu']:.3f}")


def calibrate(args, name, E_t, nu_t, sigma_t, rho_bulk, mu):
    d = args.diameter
    density = rho_bulk / PHI_BONDED
    start = affine.coefficients(E_t, nu_t, sigma_t, rho_bulk, d)
    k, chi_ratio, eps_max = start["k"], start["chi"] / start["k"], sigma_t / E_t
    workdir = os.path.join(args.workdir, name)
    os.makedirs(workdir, exist_ok=True)
    data = make_packing(args, density, k, workdir)
    args.phi_measured = float(open(data + ".phi").read().split()[0])
    history = []            # (chi/k, x = nu/(1 - 2 nu))
    for it in range(1, args.max_iter + 1):
        coeffs = coefficient_set(k, chi_ratio, eps_max, density, d, mu)
        bulk = bulk_test(args, data, coeffs, density, E_t, workdir, it)
        m = tension_test(args, data, coeffs, density, E_t, workdir, it)
        errors = errors_of(bulk, m, E_t, nu_t, sigma_t)
        print(f"{name} iteration {it}: k {k:.5g} chi {coeffs['chi']:.5g} eps_max {eps_max:.5g} -> "
              + describe(bulk, m, errors), flush=True)
        if within(args, errors):
            return coeffs, bulk, m, it, density
        history.append((chi_ratio, bulk["nu"] / (1.0 - 2.0 * bulk["nu"])))
        x_t = nu_t / (1.0 - 2.0 * nu_t)
        if len(history) >= 2 and abs(history[-1][1] - history[-2][1]) > 1e-6:
            (r0, x0), (r1, x1) = history[-2], history[-1]
            chi_new = r1 + (x_t - x1) * (r1 - r0) / (x1 - x0)
        else:   # first step: as if x were proportional to chi/k
            chi_new = chi_ratio * x_t / max(history[-1][1], 1e-3)
        chi_ratio = max(chi_new, 0.0)
        eps_max *= (sigma_t / m["sigma_t"]) * (bulk["E"] / E_t)
        k *= E_t / bulk["E"]
    sys.exit(f"mca_calibrate: {name} did not converge in {args.max_iter} iterations "
             f"(last bulk E {bulk['E']:.4g} Pa, nu {bulk['nu']:.4f}, sigma_t {m['sigma_t']:.4g} Pa)")


def read_material(path, name):
    """Coefficients of material NAME from a material file (its 'material' line)."""
    try:
        values = material.read_material(path, name)
    except KeyError as error:
        sys.exit(f"mca_calibrate: {error.args[0]}")
    return {key: values.get(key, 0.0) for key in
            ("k", "eps_max", "chi", "g", "eta", "mu", "eta_n", "density", "diameter")}


def verify(args, path, name, targets):
    """Bulk cells and a tension test of a material file's coefficients on this packing (seed,
    size); at another automaton diameter the coefficients are rescaled first."""
    E_t, nu_t, sigma_t = targets
    coeffs = read_material(path, name)
    s = args.diameter / coeffs["diameter"]
    if abs(s - 1.0) > 1e-12:
        coeffs = material.rescaled(coeffs, s)
        print(f"verify {name}: coefficients rescaled to d = {args.diameter:g} m (x{s:g}): "
              + ", ".join(f"{key} {coeffs[key]:.6g}" for key in ("k", "g", "eta_n", "eta")))
    density = coeffs.pop("density")
    coeffs.pop("diameter")
    workdir = os.path.join(args.workdir,
                           f"verify_{name}_{args.seed}_{args.ncell}_{args.diameter:g}")
    os.makedirs(workdir, exist_ok=True)
    data = make_packing(args, density, coeffs["k"], workdir)
    bulk = bulk_test(args, data, coeffs, density, E_t, workdir, "verify")
    m = tension_test(args, data, coeffs, density, E_t, workdir, "verify")
    errors = errors_of(bulk, m, E_t, nu_t, sigma_t)
    print(f"verify {name} (seed {args.seed}, {args.ncell}^3 cell, d {args.diameter:g} m, "
          f"{args.transits:g} transits): " + describe(bulk, m, errors))
    if not within(args, errors):
        sys.exit(f"verify {name}: outside the tolerances E {args.tol_E:.0%}, nu {args.tol_nu}, "
                 f"sigma_t {args.tol_sigma:.0%}")


# ---- strength calibration: the pair envelope of a strength criterion against virtual
# triaxial tests (examples/triaxial/in.triaxial)
TRIAXIAL = os.path.join(HERE, "..", "examples", "triaxial", "in.triaxial")
CLAY_RATE, CLAY_WAVE = 0.075, math.sqrt(10e6 / 1800.0)   # in.triaxial's clay: ~90 transits to the peak


def material_words(path, name):
    """(lines of PATH, index of NAME's material line, its words)."""
    lines = open(path).read().split("\n")
    for i, line in enumerate(lines):
        words = line.split("#")[0].split()
        if len(words) > 2 and words[0] == "material" and words[1] == name:
            return lines, i, words
    sys.exit(f"mca_calibrate: no material {name} in {path}")


def with_envelope(words, envelope):
    """Material line WORDS with the values of sigma_t, c and phi replaced (shortest repr)."""
    out = list(words[:2])
    for key, value in zip(words[2::2], words[3::2]):
        out += [key, f"{envelope[key]:.6g}" if key in envelope else value]
    return " ".join(out)


def triaxial_test(args, potfile, name, seed, sigma3, strain, workdir, tag):
    """One test of examples/triaxial on the packing of SEED; returns its data file.  sigma3
    None: a pull (tension)."""
    out = os.path.join(workdir, f"triaxial_{tag}.dat")
    variables = dict(potfile=potfile, common=COMMON, material=name, seed=seed,
                     material_density=args.material_density, material_mu=args.material_mu,
                     nx=args.nx, nz=2 * args.nx, modulus=args.modulus,
                     bulk_density=args.bulk_density, rate=args.rate, out=out)
    if sigma3 is None:
        variables.update(sigma3=0, tension="yes")
    else:
        variables.update(sigma3=sigma3, strain=strain)
    cmd = lammps_command(args.lmp, TRIAXIAL, f"log.{tag}",
                         {k: str(v) for k, v in variables.items()}, mpiexec=args.mpi)
    try:
        run_command(cmd, workdir, f"log.{tag}")
    except LammpsError as error:
        sys.exit(f"mca_calibrate: {error}")
    return out


def strength_tests(args, potfile, name, strains, workdir, it):
    """On every packing of --seeds: a pull and compression at every confinement, --jobs at a
    time; a compression test whose peak lies at the end of its strain range is run again to 1.5
    times the strain (STRAINS[(seed, sigma_3)], updated).  Returns the mean over the packings of
    the tensile strength and of each confinement's peak (q_f, eps_f), and the mean strain at the
    tension peak."""
    with ThreadPoolExecutor(max_workers=args.jobs) as pool:
        pulls = [pool.submit(triaxial_test, args, potfile, name, seed, None, 0, workdir,
                             f"{it}_{seed}_tension") for seed in args.seeds]
        pending = {key: strains[key] for key in strains}
        peaks = {}
        while pending:
            runs = {key: pool.submit(triaxial_test, args, potfile, name, key[0], key[1], strain,
                                     workdir, f"{it}_{key[0]}_{key[1]:g}_{strain:g}")
                    for key, strain in pending.items()}
            pending = {}
            for key, run in runs.items():
                p = peak(run.result())
                if p["at_end"] and strains[key] < 0.2:
                    strains[key] *= 1.5
                    pending[key] = strains[key]
                    print(f"  seed {key[0]}, sigma_3 = {key[1]:g} Pa: peak at the end of the "
                          f"test ({100 * p['eps_f']:.2f} %), again to {100 * strains[key]:.2f} %",
                          flush=True)
                else:
                    peaks[key] = p
        pulled = [tensile_strength(pull.result()) for pull in pulls]
    mean = [dict(sigma3=s3, q_f=float(np.mean([peaks[(seed, s3)]["q_f"] for seed in args.seeds])),
                 eps_f=float(np.mean([peaks[(seed, s3)]["eps_f"] for seed in args.seeds])))
            for s3 in args.confinements]
    return float(np.mean([p[0] for p in pulled])), float(np.mean([p[1] for p in pulled])), \
        mean, peaks


def calibrate_strength(args, path, name, targets):
    """Find the pair envelope (sigma_t, c, phi of the criterion) whose specimen has the target
    tensile strength and the target c and phi of the Mohr-Coulomb fit through the triaxial peaks
    (within --tol-sigma, --tol-c, --tol-phi), the strengths averaged over the packings of
    --seeds: Newton's iteration with fixed sensitivities on the logarithms of the pair's sigma_t,
    c, K_p against those of the specimen's sigma_t, q_u, K_p.  Writes --out (PATH with NAME's
    line and its comment block replaced)."""
    sigma_target, c_target, phi_target = targets
    lines, index, words = material_words(path, name)
    values = material.read_material(path, name)
    if values.get("break", "strain") == "strain" or \
            not all(key in values for key in ("sigma_t", "c", "phi")):
        sys.exit(f"mca_calibrate: --strength: material {name} of {path} needs a strength "
                 "criterion with sigma_t, c and phi (break bond|stress|mohr ...)")
    if len(set(args.confinements)) < 2 or 0.0 not in args.confinements:
        sys.exit("mca_calibrate: --confinements needs 0 (unconfined) and at least one more "
                 f"pressure, got {args.confinements}")
    envelope = {key: values[key] for key in ("sigma_t", "c", "phi")}
    # the automata's density and friction for the input (examples/common/soil_material.lmp)
    args.material_density, args.material_mu = values.get("density", 0.0), values.get("mu", 0.0)
    if args.material_density <= 0.0:
        sys.exit(f"mca_calibrate: --strength: material {name} of {path} needs its density "
                 "(keyword density)")
    workdir = os.path.join(args.workdir, f"strength_{name}")
    os.makedirs(workdir, exist_ok=True)
    strains = {(seed, s3): 0.02 for seed in args.seeds for s3 in args.confinements}
    solver = EnvelopeSolver(specimen_strength(sigma_target, c_target, phi_target))
    for it in range(1, args.max_iter + 1):
        x = log_envelope(envelope)
        potfile = os.path.join(workdir, f"trial_{it}.mca")
        trial = list(lines)
        trial[index] = with_envelope(words, envelope)
        open(potfile, "w").write("\n".join(trial))
        sigma_t, strain_t, peaks, each = strength_tests(args, potfile, name, strains, workdir, it)
        fit = mohr_coulomb([p["sigma3"] for p in peaks], [p["q_f"] for p in peaks])
        y = specimen_strength(sigma_t, fit["c"], fit["phi"])
        errors = (sigma_t / sigma_target - 1.0, fit["c"] / c_target - 1.0,
                  fit["phi"] - phi_target)
        print(f"{name} iteration {it}: envelope sigma_t {envelope['sigma_t']:.5g} c "
              f"{envelope['c']:.5g} phi {envelope['phi']:.4g} -> sigma_t {sigma_t:.5g} Pa, "
              f"c {fit['c']:.5g} Pa, phi {fit['phi']:.2f} deg (errors {errors[0]:+.1%}, "
              f"{errors[1]:+.1%}, {errors[2]:+.2f} deg); peaks at "
              + ", ".join(f"{100 * p['eps_f']:.2f} %" for p in peaks), flush=True)
        if abs(errors[0]) <= args.tol_sigma and abs(errors[1]) <= args.tol_c and \
                abs(errors[2]) <= args.tol_phi:
            break
        if it == args.max_iter:
            sys.exit(f"mca_calibrate: {name}: sigma_t, c, phi still outside the tolerances "
                     f"after {args.max_iter} iteration(s) (--max-iter; with --max-iter 1 a "
                     "test of the file as it is)")
        envelope = from_log_envelope(solver.next(x, y))
        # the next tests run to a little past the peaks found
        for key, p in each.items():
            strains[key] = max(1.6 * p["eps_f"], p["eps_f"] + 0.004)
    q_u = [p["q_f"] for p in peaks if p["sigma3"] == 0.0][0]
    start = index
    while start > 0 and lines[start - 1].startswith("#") and "UNITS:" not in lines[start - 1]:
        start -= 1    # the material's comment block (not the file's header)
    record = [
        f"# {name}: strength calibrated by tools/mca_calibrate.py --strength against VIRTUAL",
        f"#   TRIAXIAL TESTS (examples/triaxial/in.triaxial: {args.nx} x {args.nx} x {2 * args.nx} "
        f"mean diameters, axial strain",
        f"#   rate {args.rate:g}/s, drained, membrane) on the packings of seeds "
        f"{', '.join(str(x) for x in args.seeds)}: one pull and",
        "#   compression at sigma_3 = " + ", ".join(f"{s / 1e3:g}" for s in args.confinements)
        + " kPa each, strengths averaged over the packings,",
        f"#   {it} iteration(s) on the pair envelope (break ... sigma_t c phi).",
    ] + [f"#   {line}" for line in args.note] + [
        f"#   targets: sigma_t = {sigma_target / 1e3:g} kPa, c = {c_target / 1e3:g} kPa, phi = "
        f"{phi_target:g} deg (q_u = {unconfined_strength(c_target, phi_target) / 1e3:.4g} kPa);",
        f"#   measured: sigma_t = {sigma_t / 1e3:.4g} kPa (peak at {100 * strain_t:.3g} % "
        f"strain), q_u = {q_u / 1e3:.4g} kPa (q_u/sigma_t = {q_u / sigma_t:.3g}),",
        f"#   c = {fit['c'] / 1e3:.4g} kPa, phi = {fit['phi']:.2f} deg, peaks at "
        + ", ".join(f"{100 * p['eps_f']:.2f} %" for p in peaks) + " axial strain",
        f"#   (tolerances sigma_t {args.tol_sigma:.0%}, c {args.tol_c:.0%}, phi {args.tol_phi:g} "
        "deg).",
    ]
    out = lines[:start] + record + [with_envelope(words, envelope)] + lines[index + 1:]
    with open(args.out, "w") as f:
        f.write("\n".join(out))
    print(f"mca_calibrate: wrote {args.out}")


def material_lines(args, name, targets, coeffs, bulk, measured, iterations, density, note):
    E_t, nu_t, s_t, rho_bulk, mu = targets
    return [
        f"# {name}: target E = {E_t/1e6:g} MPa, nu = {nu_t}, sigma_t = {s_t/1e3:g} kPa, "
        f"bulk density {rho_bulk:g} kg/m^3, mu = {mu}",
        f"#   {note}" if note else "#",
        f"#   periodic bulk cell ({iterations} iterations): E = {bulk['E']/1e6:.4g} MPa, "
        f"nu = {bulk['nu']:.4f} (lambda + 2 mu along x, y, z within {bulk['spread_M']:.0%})",
        f"#   virtual tension test (free specimen): E = {measured['E']/1e6:.4g} MPa, "
        f"nu = {measured['nu']:.4f}, sigma_t = {measured['sigma_t']/1e3:.4g} kPa "
        f"at strain {measured['strain_peak']:.3g}",
        f"material {name} k {coeffs['k']:.6g} eps_max {coeffs['eps_max']:.6g} "
        f"chi {coeffs['chi']:.6g} eta {coeffs['eta']:.6g} g {coeffs['g']:.6g} mu {mu} "
        f"eta_n {coeffs['eta_n']:.6g} density {density:.6g} diameter {args.diameter:g}",
        "",
    ]


def cohesionless_lines(args, name, targets, note):
    """sigma_t / E below the bonding tolerance: no bonds to calibrate, affine contact stiffness."""
    E_t, nu_t, s_t, rho_bulk, mu = targets
    c = affine.coefficients(E_t, nu_t, s_t, rho_bulk)
    density = rho_bulk / PHI_BONDED
    eta_n, eta = damping(c["k"], density, args.diameter)
    print(f"{name}: cohesionless (sigma_t/E = {s_t/E_t:.2g} < bonding tolerance "
          f"{args.bond_tol}): affine estimate, not calibrated")
    return [
        f"# {name}: target E = {E_t/1e6:g} MPa, nu = {nu_t}, sigma_t = {s_t/1e3:g} kPa, "
        f"bulk density {rho_bulk:g} kg/m^3, mu = {mu}",
        f"#   {note}" if note else "#",
        "#   COHESIONLESS: sigma_t/E is below the bonding tolerance, so there are no bonds to test;",
        "#   k, chi, g are the affine estimate of tools/mca_affine_calibration.py, not calibrated.",
        f"material {name} k {c['k']:.6g} eps_max {c['eps_max']:.6g} chi {c['chi']:.6g} "
        f"eta {eta:.6g} g {c['g']:.6g} mu {mu} eta_n {eta_n:.6g} density {density:.6g} "
        f"diameter {args.diameter:g}",
        "",
    ]


def header(args):
    return [
        "# lammps-mca material file (pair_coeff * * file FILE MAT ...)   UNITS: si",
        "#   SI: k [N/m], eps_max [-], chi [Pa], eta [N s], g [N], mu [-], eta_n [N s/m],",
        "#   density [kg/m^3] and diameter [m] of one automaton (informational; set them with 'set').",
        "# Written by tools/mca_calibrate.py.  E and nu from PERIODIC BULK CELLS (tools/virtual/in.bulk):",
        f"#   uniaxial strain along x, y, z in turn to {BULK_STRAIN:g} eps_max, the Lame constants averaged;",
        "#   sigma_t from VIRTUAL TENSION TESTS (tools/virtual/in.tension) of a free specimen of",
        f"#   {args.ncell} x {args.ncell} x {ASPECT * args.ncell:g} mean diameters cut from the "
        "same periodic random packing,",
        f"#   d = {args.diameter} m +- {args.dspread:.0%} (uniform), confined at {args.pstar:g} k/d "
        f"(volume fraction {getattr(args, 'phi_measured', PHI_BONDED):.3f}), seed {args.seed},",
        f"#   bonds: mca_bonds create tol {args.bond_tol}, k_t = k/2, {affine.ZETA:.0%} critical "
        "normal damping,",
        "#   glued platens, extensometers on the middle half; loading times (to eps_max in tension, to",
        f"#   the strain of the bulk cells) {args.transits:g} wave transits.",
        f"#   Tolerances: E {args.tol_E:.0%}, nu {args.tol_nu}, sigma_t {args.tol_sigma:.0%}.  "
        "Use the numbers with the same kind of specimen",
        "#   (examples/common/pack.lmp and specimen.lmp, same pstar, spread and bonding tolerance): a",
        "#   lattice or a looser packing of the same coefficients has other moduli; a free specimen of",
        "#   this size is softer than the bulk (its surface automata have fewer bonds).",
    ]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--lmp", required=True, help="lmp_mca (or a LAMMPS with the package)")
    parser.add_argument("--mpi", default="", help="launcher prefix, e.g. 'mpiexec -np 2'")
    parser.add_argument("--materials", nargs="*", default=None,
                        help="materials of tools/mca_affine_calibration.py TARGETS (default: all)")
    parser.add_argument("--target", nargs=6, action="append", default=[],
                        metavar=("NAME", "E", "NU", "SIGMA_T", "BULK_DENSITY", "MU"))
    parser.add_argument("--out", help="material file to write")
    parser.add_argument("--verify", nargs=5, metavar=("FILE", "NAME", "E", "NU", "SIGMA_T"),
                        help="instead of calibrating: test material NAME of FILE on this packing "
                        "and exit 1 unless E, nu, sigma_t are within the tolerances")
    parser.add_argument("--workdir", default="calibration")
    parser.add_argument("--diameter", type=float, default=affine.DIAMETER)
    parser.add_argument("--dspread", type=float, default=0.2)
    parser.add_argument("--phi", type=float, default=0.58,
                        help="volume fraction before the confinement (counts the automata)")
    parser.add_argument("--pstar", type=float, default=1e-3,
                        help="confining pressure of the packing in units of k/d")
    parser.add_argument("--ncell", type=int, default=10)
    parser.add_argument("--seed", type=int, default=4711)
    parser.add_argument("--bond-tol", type=float, default=1e-4)
    parser.add_argument("--transits", type=float, default=30.0)
    parser.add_argument("--damping", type=float, default=affine.ZETA,
                        help="damping ratio of a bonded pair (eta_n = 2 zeta sqrt(k m/2))")
    parser.add_argument("--strain-factor", type=float, default=1.6,
                        help="test to this multiple of eps_max (past the peak)")
    parser.add_argument("--tol-E", type=float, default=0.03)
    parser.add_argument("--tol-nu", type=float, default=0.01)
    parser.add_argument("--tol-sigma", type=float, default=0.05)
    parser.add_argument("--max-iter", type=int, default=10)
    strength = parser.add_argument_group(
        "strength calibration (--strength): the pair envelope of a strength criterion against "
        "virtual triaxial tests of examples/triaxial")
    strength.add_argument("--strength", nargs=5, metavar=("FILE", "NAME", "SIGMA_T", "C", "PHI"),
                          help="instead of calibrating E, nu: scale sigma_t, c, phi of material "
                          "NAME of FILE (break bond|stress|mohr) until the specimen's tensile "
                          "strength is SIGMA_T [Pa] and the Mohr-Coulomb fit through the "
                          "triaxial peaks gives C [Pa] and PHI [deg]; writes --out")
    strength.add_argument("--confinements", nargs="+", type=float, default=[0.0, 25e3, 50e3],
                          help="confining pressures sigma_3 [Pa] of the compression tests")
    strength.add_argument("--seeds", nargs="+", type=int, default=[4711, 11],
                          help="packings the strengths are averaged over (specimens of ~460 "
                          "automata scatter little in tension, up to 30 %% in unconfined "
                          "compression)")
    strength.add_argument("--nx", type=int, default=6,
                          help="specimen width in mean diameters (height twice that)")
    strength.add_argument("--modulus", type=float, default=10e6,
                          help="the material's Young's modulus [Pa] (platen servo, wave speed)")
    strength.add_argument("--bulk-density", type=float, default=1800.0)
    strength.add_argument("--rate", type=float, default=None,
                          help="axial strain rate [1/s] (default: the clay example's number of "
                          "wave transits, 0.075/s at 10 MPa and 1800 kg/m^3)")
    strength.add_argument("--tol-c", type=float, default=0.07)
    strength.add_argument("--tol-phi", type=float, default=1.5, help="[deg]")
    strength.add_argument("--note", action="append", default=[],
                          help="a line for the record in the written file (e.g. where the "
                          "targets come from); may be repeated")
    strength.add_argument("--jobs", type=int, default=os.cpu_count() or 1,
                          help="tests run at the same time")
    args = parser.parse_args()
    if not 0.0 <= args.damping < 1.0:
        parser.error(f"--damping must be in [0, 1), got {args.damping}")
    affine.ZETA = args.damping
    args.lmp = os.path.abspath(args.lmp)
    args.workdir = os.path.abspath(args.workdir)
    os.makedirs(args.workdir, exist_ok=True)
    if args.verify:
        path, name, *targets = args.verify
        verify(args, path, name, tuple(float(t) for t in targets))
        return
    if not args.out:
        parser.error("--out is required unless --verify is given")
    if args.strength:
        path, name, *targets = args.strength
        if args.rate is None:
            args.rate = CLAY_RATE * math.sqrt(args.modulus / args.bulk_density) / CLAY_WAVE
        calibrate_strength(args, os.path.abspath(path), name, tuple(float(t) for t in targets))
        return

    jobs = []
    if args.materials is None and not args.target:
        args.materials = list(affine.TARGETS)
    for name in args.materials or []:
        E, nu, st, rho, mu, note = affine.TARGETS[name]
        jobs.append((name, (E, nu, st, rho, mu), note))
    for name, *values in args.target:
        jobs.append((name, tuple(float(v) for v in values), ""))

    lines = []
    for name, targets, note in jobs:
        if targets[2] <= targets[0] * args.bond_tol:
            lines += cohesionless_lines(args, name, targets, note)
            continue
        coeffs, bulk, measured, iterations, density = calibrate(args, name, *targets)
        lines += material_lines(args, name, targets, coeffs, bulk, measured, iterations, density,
                                note)
    with open(args.out, "w") as f:
        f.write("\n".join(header(args) + [""] + lines))
    print(f"mca_calibrate: wrote {args.out}")


if __name__ == "__main__":
    main()
