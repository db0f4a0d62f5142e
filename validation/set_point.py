#!/usr/bin/python3
"""The pot grate's set point: the superficial velocity at which a bed's gradient makes 1000 mm H2O
over the pot's height, and the JPU read there. A bed's gradient is Forchheimer's
g(U) = dP/L = a U + c rho U^2 (Ergun's form: a viscous term and an inertial one that goes with the
gas density rho); a and c come either from a least-squares fit through flow cases at several
velocities, each at its own gas (forchheimer_fit_gas), or, for a run at one velocity, from that
run's gradient split in the ratio of the two terms of the run's drag in Ergun's form at the bed's own porosity, drag diameter
(sphericity times Sauter diameter) and gas (ergun_split). Either law is read at the gas of the set
point itself (set_point_of_law), so a curve and a single run answer for the same air."""
import math

from .correlations import AMBIENT_PA, air
from .published import SET_POINT

PA_PER_MM_H2O = 9.80665


def set_point_air(dp=SET_POINT):
    """(mu, rho) of the air in a pot grate at the set point: sucked in at the mouth at ambient
    pressure, at the mean bed pressure 1000 mm H2O / 2 below it (as the solver takes its gas)."""
    return air(p=AMBIENT_PA - dp / 2)


def case_gas_density(case):
    """The gas density of a flow case: the solver's (the flow summary's gas_density_kg_per_m3), or
    for a summary that names none, air at its mean bed pressure, as the solver takes its gas."""
    rho = case.get("gas_density_kg_per_m3")
    return rho if rho is not None else air(p=AMBIENT_PA - case["dp_bed_Pa"] / 2)[1]


def forchheimer_fit(cases):
    """(a, b) of g(U) = a U + b U^2 fitted by least squares through flow cases (each a dict with
    superficial_velocity_m_per_s, dp_bed_Pa, bed_height_m) at two or more velocities, all taken as
    one gas (forchheimer_fit_gas tells their gases apart)."""
    return _fit(cases, [1.0] * len(cases))


def forchheimer_fit_gas(cases):
    """(a, c) of g(U) = a U + c rho U^2 fitted by least squares through flow cases, rho each case's
    own gas density (case_gas_density): the cases of a curve run at their own mean bed pressures,
    a few % apart in density, and the inertial term goes with the density."""
    return _fit(cases, [case_gas_density(c) for c in cases])


def _fit(cases, rhos):
    us = [c["superficial_velocity_m_per_s"] for c in cases]
    gs = [c["dp_bed_Pa"] / c["bed_height_m"] for c in cases]
    vs = [r * u * u for r, u in zip(rhos, us)]  # the inertial column
    s11, s12, s22 = sum(u * u for u in us), sum(u * v for u, v in zip(us, vs)), sum(v * v for v in vs)
    t1, t2 = sum(g * u for g, u in zip(gs, us)), sum(g * v for g, v in zip(gs, vs))
    det = s11 * s22 - s12 * s12
    if not det > 1e-12 * s11 * s22:
        raise ValueError(f"forchheimer_fit: the cases' velocities {us} do not fix two coefficients "
                         "(two distinct velocities at least)")
    return (t1 * s22 - t2 * s12) / det, (s11 * t2 - s12 * t1) / det


def set_point_of_law(a, c, height, dp=SET_POINT):
    """(U, a, b) at the set point of the law g = a U + c rho U^2: its inertial term carried to the
    gas at the set point's mean bed pressure (set_point_air), b = c rho_sp, and U the root of
    a U + b U^2 = dp / height. Both the single run's set point and a curve's come through here."""
    b = c * set_point_air(dp)[1]
    return set_point_root(a, b, height, dp), a, b


def ergun_split(u, gradient, eps, d, mu, rho, rho_at=None, constants=(150.0, 1.75)):
    """(a, b) of g(U) = a U + b U^2 through one measured point (u, gradient), the point's gradient
    shared between the two terms as an Ergun-form law's with `constants` (A, B) are at porosity
    eps, drag diameter d (the sphericity times the Sauter diameter: the drag's Ergun branch takes
    phi d) and gas (mu, rho): b / a = B rho d / (A mu (1 - eps)). The inertial term goes with the
    gas density, so rho_at (the density at the point the law is used at) scales b by rho_at / rho."""
    if not (u > 0 and gradient > 0 and 0 < eps < 1 and d > 0 and mu > 0 and rho > 0):
        raise ValueError(f"ergun_split: needs U > 0, dP/L > 0, 0 < porosity < 1, d > 0, mu > 0, rho > 0; got "
                         f"U {u:g} m/s, dP/L {gradient:g} Pa/m, porosity {eps:g}, d {d:g} m, mu {mu:g} Pa s, "
                         f"rho {rho:g} kg/m3")
    big_a, big_b = constants
    ratio = big_b * rho * d / (big_a * mu * (1 - eps))  # b / a
    viscous_share = 1 / (1 + ratio * u)               # a u / (a u + b u^2)
    a = viscous_share * gradient / u
    b = (1 - viscous_share) * gradient / (u * u)
    return a, b * (rho_at / rho if rho_at else 1.0)


def set_point_root(a, b, height, dp=SET_POINT):
    """The velocity at which a U + b U^2 = dp / height."""
    g = dp / height
    if b <= 1e-9 * abs(a):  # no inertial curvature resolved (cannot happen for a packed bed): Darcy
        return g / a
    return (-a + math.sqrt(a * a + 4 * b * g)) / (2 * b)


def power_exponent(cases):
    """n of dP ~ U^n through flow cases on one bed: the least-squares slope of ln(dP/L) on ln U
    (JPU's definition assumes n = 1/0.6)."""
    xs = [math.log(c["superficial_velocity_m_per_s"]) for c in cases]
    ys = [math.log(c["dp_bed_Pa"] / c["bed_height_m"]) for c in cases]
    xm, ym = sum(xs) / len(xs), sum(ys) / len(ys)
    return sum((x - xm) * (y - ym) for x, y in zip(xs, ys)) / sum((x - xm) ** 2 for x in xs)


def set_point_velocity(cases, height):
    """The superficial velocity at which the bed's gradient makes the 1000 mm H2O set point over
    `height` (the published 535 mm): Forchheimer's law fitted through the bed's flow cases (the
    published velocity, its other reading, and the set point over the bed as poured, a few mm
    taller or shorter), then solved for g = set point / height. The cases' gas densities differ by
    a few % (their mean bed pressures); the fit takes them as one gas, which the set-point case
    among them, run at the set point's own gas, keeps from biasing the root (forchheimer_fit_gas
    gives the same velocities to about 0.1 % on the recorded bead beds)."""
    return set_point_root(*forchheimer_fit(cases), height)


def jpu(u, height, dp):
    """The Japanese permeability unit (F/A)(h/dP)^0.6 with F/A in m/min, h in mm, dP in mm H2O,
    of superficial velocity u (m/s) through a bed of `height` (m) at pressure drop dp (Pa)."""
    return 60 * u * (height * 1e3 / (dp / PA_PER_MM_H2O)) ** 0.6
