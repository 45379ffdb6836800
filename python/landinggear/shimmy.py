"""Closed form of the seed 003 trailing-wheel (shimmy) model: system matrix, characteristic
polynomial and its Routh-Hurwitz stability boundary (critical damper, critical speeds).

State x = (psi', psi, alpha'); p = c/I, q = k/I, r = C_f (e + t_p)/I, b = e - a, s = sigma::

    A = [[-p, -q, -r], [1, 0, 0], [b/s, V/s, -V/s]]
    det(lambda I - A) = lambda^3 + a2 lambda^2 + a1 lambda + a0
    a2 = p + V/s,  a1 = q + p V/s + r b/s,  a0 = (q + r) V/s
    stable  <=>  a2 > 0, a0 > 0, H = a2 a1 - a0 > 0

The defaults are those of ``LandingGear.Examples.NoseGearShimmy`` (NH90 TTH class).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np

# example parameter name -> GearParameters field
EXAMPLE_NAMES = {
    "yawInertia": "yaw_inertia", "trail": "trail", "halfContactLength": "half_contact_length",
    "relaxationLength": "relaxation_length", "corneringStiffness": "cornering_stiffness",
    "aligningStiffness": "aligning_stiffness", "torsionalStiffness": "torsional_stiffness",
}


@dataclass(frozen=True)
class GearParameters:
    yaw_inertia: float = 1.0  # I_zz [kg m2]
    trail: float = 0.0762  # e [m]
    half_contact_length: float = 0.09  # a [m]
    relaxation_length: float = 0.25  # sigma [m]
    cornering_stiffness: float = 1.5e5  # C_f [N/rad]
    aligning_stiffness: float = 4.5e3  # C_m [N m/rad]
    torsional_stiffness: float = 0.0  # k [N m/rad]

    def __post_init__(self):
        for name in ("yaw_inertia", "relaxation_length", "cornering_stiffness"):
            if not getattr(self, name) > 0:
                raise ValueError(f"GearParameters: {name} must be > 0, got {getattr(self, name)}")

    @classmethod
    def from_example(cls, values: dict) -> "GearParameters":
        """From parameter values named as in the example (others ignored)."""
        kw = {EXAMPLE_NAMES[k]: float(v) for k, v in values.items() if k in EXAMPLE_NAMES}
        return cls(**kw)

    @property
    def pneumatic_trail(self) -> float:
        return self.aligning_stiffness / self.cornering_stiffness

    @property
    def q(self) -> float:
        return self.torsional_stiffness / self.yaw_inertia

    @property
    def r(self) -> float:
        return self.cornering_stiffness * (self.trail + self.pneumatic_trail) / self.yaw_inertia

    @property
    def b(self) -> float:
        return self.trail - self.half_contact_length

    def as_dict(self) -> dict:
        return {f.name: getattr(self, f.name) for f in fields(self)}


def system_matrix(g: GearParameters, speed: float, damper: float) -> np.ndarray:
    """Seed 003's linearised matrix for x = (psi', psi, alpha')."""
    p, s = damper / g.yaw_inertia, g.relaxation_length
    return np.array([[-p, -g.q, -g.r], [1.0, 0.0, 0.0], [g.b / s, speed / s, -speed / s]])


def characteristic(g: GearParameters, speed: float, damper: float) -> tuple[float, float, float]:
    """(a2, a1, a0) of lambda^3 + a2 lambda^2 + a1 lambda + a0."""
    p, s = damper / g.yaw_inertia, g.relaxation_length
    return p + speed / s, g.q + p * speed / s + g.r * g.b / s, (g.q + g.r) * speed / s


def hurwitz(g: GearParameters, speed: float, damper: float) -> float:
    """H = a2 a1 - a0: the Routh-Hurwitz determinant whose sign decides stability."""
    a2, a1, a0 = characteristic(g, speed, damper)
    return a2 * a1 - a0


def is_stable(g: GearParameters, speed: float, damper: float) -> bool:
    a2, a1, a0 = characteristic(g, speed, damper)
    return a2 > 0 and a0 > 0 and a2 * a1 - a0 > 0


def critical_damper(g: GearParameters, speed: float) -> float:
    """Smallest damper coefficient c [N m s/rad] with H > 0: the positive root of
    (V/s) p^2 + (q + r b/s + V^2/s^2) p + r V (b - s)/s^2 = 0, times I (0 if stable undamped)."""
    s = g.relaxation_length
    A2 = speed / s
    A1 = g.q + g.r * g.b / s + (speed / s) ** 2
    A0 = g.r * speed * (g.b - s) / s ** 2
    if A2 <= 0:
        raise ValueError(f"critical_damper: speed must be > 0, got {speed}")
    disc = A1 * A1 - 4 * A2 * A0
    root = (-A1 + math.sqrt(max(disc, 0.0))) / (2 * A2)
    return g.yaw_inertia * max(root, 0.0)


def critical_speeds(g: GearParameters, damper: float) -> list[float]:
    """Speeds V > 0 where H = 0 for a damper c: (p/s^2) V^2 + (p^2/s + r (b - s)/s^2) V + p (q + r b/s) = 0."""
    p, s = damper / g.yaw_inertia, g.relaxation_length
    coeffs = [p / s ** 2, p * p / s + g.r * (g.b - s) / s ** 2, p * (g.q + g.r * g.b / s)]
    if coeffs[0] == 0:
        return []
    roots = np.roots(coeffs)
    return sorted(float(v.real) for v in roots if abs(v.imag) < 1e-9 * max(1.0, abs(v)) and v.real > 0)


def boundary_frequency_squared(g: GearParameters, speed: float, damper: float) -> float:
    """On H = 0 the polynomial factors as (lambda + a2)(lambda^2 + a1): the shimmy frequency is sqrt(a1)."""
    return characteristic(g, speed, damper)[1]


def eigenvalues(g: GearParameters, speed: float, damper: float) -> np.ndarray:
    return np.linalg.eigvals(system_matrix(g, speed, damper))


def dominant_eigenvalue(g: GearParameters, speed: float, damper: float) -> complex:
    """The eigenvalue with the largest real part (upper half-plane one of a pair)."""
    ev = eigenvalues(g, speed, damper)
    top = max(ev.real)
    return complex(max((e for e in ev if abs(e.real - top) <= 1e-9 * max(1.0, abs(top))), key=lambda e: e.imag))


def damping_ratio(lam: complex) -> float:
    """zeta = -Re/|lambda| (1 for a real negative eigenvalue, -1 for a real positive one)."""
    mag = abs(lam)
    return -lam.real / mag if mag > 0 else 0.0
