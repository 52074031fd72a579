"""Materials of a lammps-mca material file (potentials/soil.mca, pair_coeff ... file FILE NAME):
`material NAME key value ...` lines, and the measured properties that tools/mca_calibrate.py
writes in the comment block `# NAME: ...` above them."""
import re


def read_material(path, name):
    """{keyword: value} of material NAME (coefficients, density, diameter; numbers as float,
    the failure criterion of `break` as text); KeyError if the file has no such material."""
    for line in open(path):
        words = line.split("#")[0].split()
        if len(words) > 2 and words[0] == "material" and words[1] == name:
            pairs = zip(words[2::2], words[3::2])
            return {k: (v if k == "break" else float(v)) for k, v in pairs}
    raise KeyError(f"no material {name} in {path}")


def _recorded(path, name, pattern):
    """Match of PATTERN in the comment block that tools/mca_calibrate.py writes for NAME, or None."""
    text = open(path).read()
    if f"# {name}:" not in text:
        return None
    return re.search(pattern, text[text.index(f"# {name}:"):])


def measured_tension(path, name):
    """(E [Pa], nu, sigma_t [Pa]) of the virtual tension test recorded for NAME by
    tools/mca_calibrate.py, or None if the file records none."""
    m = _recorded(path, name, r"virtual tension test[^\n]*E = ([0-9.]+) MPa, nu = ([0-9.]+), "
                  r"sigma_t = ([0-9.]+) kPa")
    if not m:
        return None
    return float(m.group(1)) * 1e6, float(m.group(2)), float(m.group(3)) * 1e3


def tension_peak_strain(path, name):
    """Axial strain at the peak of the virtual tension test recorded for NAME (extensometers on
    the middle half), or None if the file records none."""
    m = _recorded(path, name, r"virtual tension test[^\n]*sigma_t = [0-9.]+ kPa at strain "
                  r"([0-9.eE+-]+)")
    return float(m.group(1)) if m else None


# how each coefficient scales with the automaton diameter (d' = s d) for the same macroscopic
# material: exponent n of s^n (potentials/README.md, another automaton size)
SIZE_EXPONENTS = {"k": 1, "g": 2, "eta_n": 2, "eta": 3, "diameter": 1}


def rescaled(values, s):
    """The coefficients VALUES ({keyword: value}) for automata s times larger; the stresses
    (chi, sigma_t, c, ...), dimensionless coefficients and the density are unchanged."""
    return {k: (v * s ** SIZE_EXPONENTS[k] if k in SIZE_EXPONENTS else v)
            for k, v in values.items()}
