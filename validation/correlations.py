#!/usr/bin/python3
"""Packed-bed pressure-drop correlations and the properties of air, SI units."""


def ergun(us, eps, d, mu, rho):
    return 150 * mu * (1 - eps) ** 2 * us / (eps ** 3 * d * d) + 1.75 * rho * (1 - eps) * us * us / (eps ** 3 * d)


def eisfeld_schnitzlein(us, eps, d, D, mu, rho):
    """Eisfeld & Schnitzlein (2001), spheres: K1 = 154, k1 = 1.15, k2 = 0.87 (wall-corrected Ergun)."""
    re = rho * us * d / mu
    aw = 1 + 2 / (3 * (D / d) * (1 - eps))
    bw = (1.15 * (d / D) ** 2 + 0.87) ** 2
    psi = 154 * aw ** 2 * (1 - eps) ** 2 / (re * eps ** 3) + aw * (1 - eps) / (bw * eps ** 3)
    return psi * rho * us * us / d


def air(T=293.15, p=101325.0):
    mu = 1.716e-5 * (T / 273.15) ** 1.5 * (273.15 + 110.4) / (T + 110.4)  # Sutherland
    return mu, p / (287.05 * T)
