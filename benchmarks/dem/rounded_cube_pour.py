"""The rounded-cube pour that compare_lammps_rounded_cubes.py runs in both engines: its
parameters, the cube's geometry, the batches' placement, and the one measurement of solid
fraction applied to both engines' beds."""
import dataclasses
import math
import sys

import numpy as np

# The cube's vertices, edges and faces (outward, counter-clockwise) in the body frame, unit half-edge.
CUBE_V = [(1, 1, 1), (1, -1, 1), (-1, -1, 1), (-1, 1, 1), (1, 1, -1), (1, -1, -1), (-1, -1, -1), (-1, 1, -1)]
CUBE_E = [(0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (5, 6), (6, 7), (7, 4), (0, 4), (1, 5), (2, 6), (3, 7)]
CUBE_F = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]


@dataclasses.dataclass
class Pour:
    """The pour, in SI units."""
    n: int = 300
    per_batch: int = 30
    d_eq: float = 0.004        # equal-volume diameter, m
    rounding: float = 0.15     # rounding radius over the equal-volume radius
    density: float = 1200.0
    box: float = 0.022         # box width, m
    pot_d: float = 0.034       # the cylinder around the box (this engine's pot), m
    pot_h: float = 0.1
    zone_r: float = 0.008
    zone_lo: float = 0.045
    zone_hi: float = 0.095
    v_in: float = 1.0          # downward speed at insertion, m/s
    batch_dt: float = 0.045    # s: a batch falls 55 mm (> the zone's 50 mm) before the next
    k_n: float = 2.0e4         # N/m
    e_pair: float = 0.12       # granule-granule restitution
    mu: float = 0.4
    dt: float = 6e-6
    settle: float = 0.1        # s after the last batch
    gravity: float = 9.81

    @property
    def mass(self):
        return self.density * math.pi / 6 * self.d_eq ** 3

    @property
    def batches(self):
        return math.ceil(self.n / self.per_batch)

    @property
    def steps_between(self):
        return int(round(self.batch_dt / self.dt))

    @property
    def steps_after(self):
        return int(round(self.settle / self.dt))

    @property
    def mass_rate(self):
        return self.per_batch * self.mass / self.batch_dt


def cube_geometry(d, rounding):
    """Core half-edge h and rounding radius r of the rounded cube of equal-volume diameter d and
    rounding `rounding` (of the equal-volume radius): the Minkowski sum of a cube of edge a and a
    ball of radius r has volume a^3 + 6 a^2 r + 3 pi a r^2 + 4/3 pi r^3."""
    r = rounding * d / 2
    target = math.pi / 6 * d ** 3
    lo, hi = 0.0, d
    for _ in range(200):
        a = 0.5 * (lo + hi)
        v = a ** 3 + 6 * a * a * r + 3 * math.pi * a * r * r + 4 / 3 * math.pi * r ** 3
        lo, hi = (a, hi) if v < target else (lo, a)
    return 0.5 * lo, r


def bounding_radius(h, r):
    """The radius of the ball around a rounded cube of core half-edge h and rounding r."""
    return h * math.sqrt(3) + r


def cube_inertia(h, r, mass, n_grid=160):
    """The rounded cube's moment of inertia about an axis through its centre (isotropic by
    symmetry), from a grid of n_grid^3 points over its box."""
    u = (np.arange(n_grid) + 0.5) / n_grid * 2 * (h + r) - (h + r)
    X, Y, Z = np.meshgrid(u, u, u, indexing="ij")
    q = np.maximum(np.abs(np.stack([X, Y, Z], -1)) - h, 0)
    inside = (q * q).sum(-1) <= r * r
    return mass * float(((Y * Y + Z * Z)[inside]).mean())


def damping(e, m_eff, k):
    """The dashpot 2|beta| sqrt(m* k) of restitution e, beta = ln e / sqrt(pi^2 + ln^2 e)."""
    beta = math.log(e) / math.sqrt(math.pi ** 2 + math.log(e) ** 2)
    return 2 * abs(beta) * math.sqrt(m_eff * k)


def restitution(c, m_eff, k):
    """The inverse of damping(): the restitution of dashpot c on mass m* and spring k."""
    zeta = c / (2 * math.sqrt(m_eff * k))
    return math.exp(-math.pi * zeta / math.sqrt(1 - zeta * zeta))


def quat_matrix(q):
    """The rotation of unit quaternion (w, x, y, z)."""
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def random_rotation(rng):
    q = [rng.gauss(0, 1) for _ in range(4)]
    n = math.sqrt(sum(c * c for c in q))
    return quat_matrix([c / n for c in q])


def batch_positions(pour, rng, count, radius):
    """Centres of `count` balls of `radius` without overlap in the pour zone (random sequential)."""
    pts = []
    tries = 0
    while len(pts) < count:
        tries += 1
        if tries > 200000:
            sys.exit(f"rounded cube pour: cannot place {count} cubes in the pour zone")
        rr = (pour.zone_r - radius) * math.sqrt(rng.random())
        phi = 2 * math.pi * rng.random()
        p = np.array([rr * math.cos(phi), rr * math.sin(phi), rng.uniform(pour.zone_lo + radius, pour.zone_hi - radius)])
        if all(np.dot(p - q, p - q) >= (2 * radius) ** 2 for q in pts):
            pts.append(p)
    return pts


def box_stl(pour, path):
    """The box's four side walls as an ASCII STL (this engine's pot gives the floor)."""
    L, H = pour.box / 2, pour.pot_h
    quads = []
    for s in (-1, 1):
        quads.append([(s * L, -L, 0), (s * L, L, 0), (s * L, L, H), (s * L, -L, H)])
        quads.append([(-L, s * L, 0), (L, s * L, 0), (L, s * L, H), (-L, s * L, H)])
    with open(path, "w") as f:
        f.write("solid box\n")
        for q in quads:
            for tri in ((q[0], q[1], q[2]), (q[0], q[2], q[3])):
                f.write(" facet normal 0 0 0\n  outer loop\n")
                for v in tri:
                    f.write(f"   vertex {v[0]:.9g} {v[1]:.9g} {v[2]:.9g}\n")
                f.write("  endloop\n endfacet\n")
        f.write("endsolid box\n")


def solid_fractions(pour, centres, axes, h, r, voxel=1e-4):
    """Interior and whole-box solid fractions and the bed's top, from the cubes' true shapes
    (half-edge h, rounding r) at `centres` with body axes `axes` (rows: the body x, y, z axes in
    the world), on a voxel grid. The interior is one diameter from each side wall, from one
    diameter above the floor to one below the top; the top is where the solid fraction of 0.4 mm
    slices first falls below half the median of the lower half."""
    L = pour.box / 2
    reach = bounding_radius(h, r)
    top = centres[:, 2].max() + reach
    nx, nz = int(round(pour.box / voxel)), int(math.ceil(top / voxel))
    solid = np.zeros((nx, nx, nz), dtype=bool)
    g = (np.arange(nx) + 0.5) * voxel - L
    gz = (np.arange(nz) + 0.5) * voxel
    for c, A in zip(centres, axes):
        i0, i1 = (np.clip(np.searchsorted(g, [c[k] - reach, c[k] + reach]), 0, nx) for k in (0, 1))
        k0, k1 = np.clip(np.searchsorted(gz, [c[2] - reach, c[2] + reach]), 0, nz)
        X, Y, Z = np.meshgrid(g[i0[0]:i0[1]] - c[0], g[i1[0]:i1[1]] - c[1], gz[k0:k1] - c[2], indexing="ij")
        P = np.stack([X, Y, Z], axis=-1) @ A.T            # body-frame coordinates
        q = np.maximum(np.abs(P) - h, 0.0)                # offset outside the core box
        solid[i0[0]:i0[1], i1[0]:i1[1], k0:k1] |= (q * q).sum(axis=-1) <= r * r
    slab = max(1, int(round(4e-4 / voxel)))
    phi_z = np.array([solid[:, :, k:k + slab].mean() for k in range(0, nz - slab + 1, slab)])
    zc = (np.arange(len(phi_z)) + 0.5) * slab * voxel
    ref = np.median(phi_z[: max(1, len(phi_z) // 2)])
    below = np.nonzero((phi_z < 0.5 * ref) & (zc > 2 * pour.d_eq))[0]
    z_top = zc[below[0]] if len(below) else top
    m = int(round(pour.d_eq / voxel))
    k_lo, k_hi = m, int(z_top / voxel) - m
    interior = solid[m:nx - m, m:nx - m, k_lo:k_hi].mean() if k_hi > k_lo else float("nan")
    whole = solid[:, :, : int(z_top / voxel)].mean()
    return interior, whole, z_top


def plot_side_views(pour, rows, path):
    """Each bed's granule centres seen from the side (x, z), one panel per engine."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axs = plt.subplots(1, len(rows), figsize=(4 * len(rows), 6), squeeze=False)
    for ax, row in zip(axs[0], rows):
        c = 1e3 * np.asarray(row["centres"])
        ax.scatter(c[:, 0], c[:, 2], s=12)
        ax.axhline(row["bed_top_mm"], color="k", lw=0.8, ls="--")
        ax.set_xlim(-1e3 * pour.box / 2, 1e3 * pour.box / 2)
        ax.set_ylim(0, 1e3 * pour.zone_hi)
        ax.set_aspect("equal")
        ax.set_xlabel("x, mm")
        ax.set_ylabel("z, mm")
        ax.set_title(f"{row['engine']}\nsolid fraction {row['solid_fraction_interior']:.3f}, "
                     f"KE {row['kinetic_energy_per_particle_J']:.2g} J", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
