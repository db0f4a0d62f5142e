#!/usr/bin/python3
"""Packed-bed pressure-drop correlations, the properties of air, and the mean porosity of poured
spheres in a cylinder; SI units."""
import numpy as np


def ergun(us, eps, d, mu, rho):
    return 150 * mu * (1 - eps) ** 2 * us / (eps ** 3 * d * d) + 1.75 * rho * (1 - eps) * us * us / (eps ** 3 * d)


# Ergun's constants (A, B) of dP/L = A mu (1-eps)^2 U / (eps^3 d^2) + B rho (1-eps) U^2 / (eps^3 d):
# Ergun (1952), and Macdonald et al. (1979) for smooth and rough particles; the drag presets'.
ERGUN_CONSTANTS = {"ergun": (150.0, 1.75), "macdonaldSmooth": (180.0, 1.8), "macdonaldRough": (180.0, 4.0)}


def eisfeld_schnitzlein_constants(eps, d, D):
    """The wall-corrected (A, B) Eisfeld & Schnitzlein's law amounts to at porosity eps and d/D:
    A = K1 A_w^2, B = A_w / B_w with K1 = 154, A_w = 1 + 2 d / (3 D (1 - eps)),
    B_w = (1.15 (d/D)^2 + 0.87)^2 (spheres)."""
    aw = 1 + 2 * d / (3 * D * (1 - eps))
    bw = (1.15 * (d / D) ** 2 + 0.87) ** 2
    return 154 * aw ** 2, aw / bw


def eisfeld_schnitzlein(us, eps, d, D, mu, rho):
    """Eisfeld & Schnitzlein (2001), spheres: K1 = 154, k1 = 1.15, k2 = 0.87 (wall-corrected Ergun)."""
    re = rho * us * d / mu
    aw = 1 + 2 / (3 * (D / d) * (1 - eps))
    bw = (1.15 * (d / D) ** 2 + 0.87) ** 2
    psi = 154 * aw ** 2 * (1 - eps) ** 2 / (re * eps ** 3) + aw * (1 - eps) / (bw * eps ** 3)
    return psi * rho * us * us / d


AMBIENT_PA = 101325.0  # standard atmosphere, the solver's default ambientPressure at the pot mouth


def air(T=293.15, p=AMBIENT_PA):
    mu = 1.716e-5 * (T / 273.15) ** 1.5 * (273.15 + 110.4) / (T + 110.4)  # Sutherland
    return mu, p / (287.05 * T)


# Mean porosity of monodisperse spheres in a cylinder against x = d/D, for the whole bed
# (wall region included, the packer's overall porosity). Coefficients as benchmarks/dem/
# packing_analysis.py quotes them; numpy, so that a curve is one call.
def zou_yu_loose(x):
    """Zou & Yu (1995), loose (poured) random packing."""
    return 0.400 + 0.010 * (np.exp(10.686 * x) - 1.0)


def zou_yu_dense(x):
    """Zou & Yu (1995), dense (vibrated) packing."""
    return 0.372 + 0.002 * (np.exp(15.306 * x) - 1.0)


def dixon(x):
    """Dixon (1988), spheres, x <= 0.5."""
    return 0.4 + 0.05 * x + 0.412 * x * x


def benyahia(x):
    """Benyahia & O'Neill (2005), 1.5 <= D/d <= 50."""
    return 0.390 + 1.740 / (1.0 / x + 1.140) ** 2
