"""Virtual triaxial tests of examples/triaxial (examples/common/triaxial.lmp data files): the
peak of a test, the tensile strength of a pull, the Mohr-Coulomb envelope through peaks, and the
solver of the strength calibration (tools/mca_calibrate.py --strength)."""
import math

import numpy as np


def peak(path):
    """The peak of a compression test: dict(sigma3, q_f, eps_f, bonded_f, at_end) and the curves
    (eps_a, q, eps_v); at_end is True when the peak lies in the last tenth of the strain
    reached (the test may have stopped before its peak)."""
    data = np.atleast_2d(np.loadtxt(path))
    i = int(np.argmax(data[:, 1]))
    eps_a = data[:, 0]
    return dict(path=path, eps_a=eps_a, q=data[:, 1], eps_v=data[:, 2], sigma3=data[i, 3],
                q_f=data[i, 1], eps_f=eps_a[i], bonded_f=data[i, 4],
                at_end=bool(eps_a[i] > 0.9 * eps_a.max()))


def tensile_strength(path):
    """(sigma_t, strain at the peak) of a pull (sigma3 = 0, negative strain rate: the deviator
    stress is negative in tension)."""
    data = np.atleast_2d(np.loadtxt(path))
    i = int(np.argmin(data[:, 1]))
    return float(-data[i, 1]), float(-data[i, 0])


def mohr_coulomb(sigma3, q_f):
    """Least-squares line sigma_1 = q_u + K_p sigma_3 through the peaks (sigma_1 = sigma_3 +
    q_f): dict(kp, q_u, phi [deg], c) with sin(phi) = (K_p - 1)/(K_p + 1) and
    c = q_u (1 - sin(phi))/(2 cos(phi)); None below two confining pressures."""
    sigma3 = np.asarray(sigma3, dtype=float)
    sigma1 = sigma3 + np.asarray(q_f, dtype=float)
    if len(set(sigma3.tolist())) < 2:
        return None
    kp, q_u = np.polyfit(sigma3, sigma1, 1)
    sin_phi = (kp - 1.0) / (kp + 1.0)
    phi = math.degrees(math.asin(sin_phi))
    c = q_u * (1.0 - sin_phi) / (2.0 * math.cos(math.radians(phi)))
    return dict(kp=float(kp), q_u=float(q_u), phi=phi, c=float(c))


def unconfined_strength(c, phi):
    """q_u = 2 c cos(phi)/(1 - sin(phi)) of a Mohr-Coulomb soil (phi in degrees)."""
    p = math.radians(phi)
    return 2.0 * c * math.cos(p) / (1.0 - math.sin(p))


def passive_coefficient(phi):
    """K_p = (1 + sin(phi))/(1 - sin(phi)), phi in degrees."""
    s = math.sin(math.radians(phi))
    return (1.0 + s) / (1.0 - s)


def log_envelope(envelope):
    """ln of sigma_t, c and K_p of an envelope {sigma_t, c, phi [deg]}."""
    return np.log([envelope["sigma_t"], envelope["c"], passive_coefficient(envelope["phi"])])


def from_log_envelope(x):
    """The envelope {sigma_t, c, phi [deg]} of ln(sigma_t, c, K_p) = x."""
    sigma_t, c, kp = np.exp(x)
    return dict(sigma_t=float(sigma_t), c=float(c),
                phi=math.degrees(math.asin((kp - 1.0) / (kp + 1.0))))


def specimen_strength(sigma_t, c, phi):
    """ln(sigma_t, q_u, K_p) of a specimen with tensile strength sigma_t and envelope c, phi."""
    return np.log([sigma_t, unconfined_strength(c, phi), passive_coefficient(phi)])


# d ln(specimen's sigma_t, q_u, K_p) / d ln(pair envelope's sigma_t, c, K_p): q_u of the pair
# envelope is 2 c sqrt(K_p); the 1.5 and 2 were measured on the clay of potentials/soil_mohr.mca
# (the specimen responds more than in proportion: a few weak pairs decide its strength).
STRENGTH_SENSITIVITY = np.array([[1.5, 0.0, 0.0], [0.0, 1.0, 0.5], [0.0, 0.0, 2.0]])
MAX_LOG_STEP = 0.4    # at most a factor e^0.4 = 1.5 per iteration on each unknown


class EnvelopeSolver:
    """Newton's iteration with fixed sensitivities (the chord method) for the pair envelope
    x = ln(sigma_t, c, K_p) whose specimen has y = ln(sigma_t, q_u, K_p) = target: next(x, y)
    gives the next x, each step at most MAX_LOG_STEP.  The sensitivities are not updated from
    the iterations (Broyden): the strength of a specimen of some hundred automata is a noisy
    function of the envelope (its 50 kPa peak moved by 15 % for a 1 % change of c), and secant
    updates from noisy differences steer the iteration off."""

    def __init__(self, target, jacobian=STRENGTH_SENSITIVITY):
        self.target = np.asarray(target, dtype=float)
        self.jacobian = np.array(jacobian, dtype=float)

    def next(self, x, y):
        step = np.linalg.solve(self.jacobian, self.target - np.asarray(y, dtype=float))
        return np.asarray(x, dtype=float) + np.clip(step, -MAX_LOG_STEP, MAX_LOG_STEP)
