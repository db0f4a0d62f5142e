#include "sinterbed/dem/bed_analysis.hpp"

#include "sinterbed/granulation/sauter_mean.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace sinterbed::dem {
namespace {

constexpr int kQuad = 64;

// Gauss-Legendre nodes and weights on [-1, 1] (Newton on P_n).
struct GaussLegendre {
    std::array<double, kQuad> x{}, w{};
    GaussLegendre()
    {
        const int n = kQuad;
        for (int i = 0; i < n; ++i) {
            double z = std::cos(M_PI * (i + 0.75) / (n + 0.5)), pp = 0;
            for (int it = 0; it < 100; ++it) {
                double p1 = 1, p2 = 0;
                for (int j = 1; j <= n; ++j) {
                    const double p3 = p2;
                    p2 = p1;
                    p1 = ((2.0 * j - 1) * z * p2 - (j - 1.0) * p3) / j;
                }
                pp = n * (z * p1 - p2) / (z * z - 1);
                const double dz = p1 / pp;
                z -= dz;
                if (std::abs(dz) < 1e-15) break;
            }
            x[i] = z;
            w[i] = 2.0 / ((1 - z * z) * pp * pp);
        }
    }
};
const GaussLegendre& gl()
{
    static const GaussLegendre g;
    return g;
}

double capBelow(double u, double r)
{
    u = std::clamp(u, -r, r);
    return M_PI * (r * r * (u + r) - (u * u * u + r * r * r) / 3.0);
}

// Area of the intersection of a disc (radius a, centre at rho) with the disc r < Rc.
double lensArea(double a, double rho, double Rc)
{
    if (a <= 0) return 0;
    if (rho + a <= Rc) return M_PI * a * a;
    if (a >= Rc + rho) return M_PI * Rc * Rc;
    if (rho >= Rc + a) return 0;
    const double c1 = std::clamp((rho * rho + a * a - Rc * Rc) / (2 * rho * a), -1.0, 1.0);
    const double c2 = std::clamp((rho * rho + Rc * Rc - a * a) / (2 * rho * Rc), -1.0, 1.0);
    const double k = (-rho + a + Rc) * (rho + a - Rc) * (rho - a + Rc) * (rho + a + Rc);
    return a * a * std::acos(c1) + Rc * Rc * std::acos(c2) - 0.5 * std::sqrt(std::max(k, 0.0));
}

} // namespace

double sphereVolumeInCylinderSlab(double rho, double zc, double r, double Rc, double z1, double z2)
{
    const double lo = std::max(zc - r, z1), hi = std::min(zc + r, z2);
    if (hi <= lo || rho - r >= Rc) return 0.0;
    if (rho + r <= Rc) return capBelow(z2 - zc, r) - capBelow(z1 - zc, r);
    const auto& g = gl();
    double s = 0;
    for (int q = 0; q < kQuad; ++q) {
        const double z = 0.5 * (hi - lo) * g.x[q] + 0.5 * (hi + lo);
        const double a = std::sqrt(std::max(r * r - (z - zc) * (z - zc), 0.0));
        s += g.w[q] * lensArea(a, rho, Rc);
    }
    return 0.5 * (hi - lo) * s;
}

namespace {

// Each granule's equal-volume radius and its distance from the pot's axis, and the bed's
// highest particle top (at least z0).
struct BedGranules {
    const ParticleStore& p;
    std::vector<double> radius, rho;
    double zmax;
};

// The axial profile of the solid fraction, slabs of dz from z0 over the full section
// (spheres are inside the pot).
struct AxialProfile {
    std::vector<double> zc, phi;

    // The first height from zstart up where the solid fraction falls below thr, between the
    // slabs' centres.
    double topBelow(double thr, double zstart) const
    {
        const std::size_t nz = zc.size();
        std::size_t k0 = std::lower_bound(zc.begin(), zc.end(), zstart) - zc.begin();
        for (std::size_t k = std::max<std::size_t>(k0, 1); k < nz; ++k) {
            if (phi[k] < thr && thr <= phi[k - 1]) {
                const double f = (phi[k - 1] - thr) / (phi[k - 1] - phi[k]);
                return zc[k - 1] + f * (zc[k] - zc[k - 1]);
            }
            if (phi[k] < thr && phi[k - 1] < thr) return zc[k - 1];
        }
        return zc.back();
    }
};

AxialProfile axialProfile(const BedGranules& g, double R, double z0, double dz)
{
    const std::size_t n = g.radius.size();
    const std::size_t nz = static_cast<std::size_t>(std::ceil((g.zmax + dz - z0) / dz));
    std::vector<double> below(nz + 1, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        const double zc = g.p.x[i].z(), r = g.radius[i];
        const std::size_t k0 = static_cast<std::size_t>(std::max(0.0, std::floor((zc - r - z0) / dz)));
        for (std::size_t k = k0; k <= nz; ++k) {
            const double e = z0 + k * dz;
            below[k] += capBelow(e - zc, r);
        }
    }
    AxialProfile a;
    a.zc.resize(nz);
    a.phi.resize(nz);
    for (std::size_t k = 0; k < nz; ++k) {
        a.zc[k] = z0 + (k + 0.5) * dz;
        a.phi[k] = (below[k + 1] - below[k]) / (M_PI * R * R * dz);
    }
    return a;
}

// The solid volume of the granules inside the cylinder of radius Rc between z1 and z2.
double solidIn(const BedGranules& g, double Rc, double z1, double z2)
{
    double v = 0;
    for (std::size_t i = 0; i < g.radius.size(); ++i)
        v += sphereVolumeInCylinderSlab(g.rho[i], g.p.x[i].z(), g.radius[i], Rc, z1, z2);
    return v;
}

// The median solid fraction of the slabs from 2 d above the floor to half the bed's height
// (0.6 when there are none).
double plateauSolidFraction(const AxialProfile& a, double z0, double zmax, double d)
{
    std::vector<double> plateau;
    for (std::size_t k = 0; k < a.zc.size(); ++k)
        if (a.zc[k] > z0 + 2 * d && a.zc[k] < z0 + 0.5 * (zmax - z0)) plateau.push_back(a.phi[k]);
    double phiRef = 0.6;
    if (!plateau.empty()) {
        std::nth_element(plateau.begin(), plateau.begin() + plateau.size() / 2, plateau.end());
        phiRef = plateau[plateau.size() / 2];
    }
    return phiRef;
}

// The radial profile between zr1 and zr2: annuli of d/10 inwards from the wall, out to 5 d
// or to the axis of a narrower pot; and the first minimum of its porosity from the wall.
void radialProfile(BedReport& rep, const BedGranules& g, double R, double d, double zr1, double zr2)
{
    const double dr = d / 10;
    const int nb = static_cast<int>(std::clamp(std::floor(R / dr * (1 + 1e-12)), 1.0, 50.0));
    std::vector<double> vin(nb + 1);
    for (int k = 0; k <= nb; ++k) vin[k] = solidIn(g, R - k * dr, zr1, zr2);
    for (int k = 0; k < nb; ++k) {
        const double ro = R - k * dr, ri = R - (k + 1) * dr;
        const double area = M_PI * (ro * ro - ri * ri) * (zr2 - zr1);
        rep.radial.push_back({(k + 0.5) * dr, 1 - (vin[k] - vin[k + 1]) / area});
    }
    for (int k = 1; k + 1 < nb; ++k)
        if (rep.radial[k].porosity <= rep.radial[k - 1].porosity && rep.radial[k].porosity < rep.radial[k + 1].porosity) {
            rep.firstMinimumFromWall = rep.radial[k].position;
            break;
        }
}

} // namespace

BedReport analyseBed(const ParticleStore& p, double cx, double cy, double R, double z0)
{
    BedReport rep;
    const std::size_t n = p.size();
    rep.particles = n;
    if (n == 0) return rep;
    double rsum = 0, r2sum = 0;
    // A shaped granule counts as its equal-volume sphere at its centroid: its volume and its
    // sieve size are exact, its spread over slabs and annuli smeared by its shape.
    BedGranules g{p, p.equalVolumeRadii(), std::vector<double>(n), z0};
    for (std::size_t i = 0; i < n; ++i) {
        const double r = g.radius[i];
        rsum += r;
        r2sum += r * r;
        g.zmax = std::max(g.zmax, p.x[i].z() + r);
        g.rho[i] = std::hypot(p.x[i].x() - cx, p.x[i].y() - cy);
    }
    rep.meanDiameter = 2 * rsum / n;
    if (!(r2sum > 0)) return rep; // no particle of positive size: nothing to measure
    std::vector<double> diameter(n);
    for (std::size_t i = 0; i < n; ++i) diameter[i] = 2 * g.radius[i];
    rep.sauterDiameter = granulation::sauterMeanOfSample(diameter);
    // Every length of the analysis (slab and annulus widths, the core's
    // margins, the profile's reach) is in units of d32, not of the number
    // mean: fines of little volume are most of a sinter bed's count and would
    // shrink the margins below the wall layer of the granules that carry it.
    const double d = rep.sauterDiameter;
    const double zmax = g.zmax;
    const AxialProfile axial = axialProfile(g, R, z0, d / 10);
    for (std::size_t k = 0; k < axial.zc.size(); ++k) rep.axial.push_back({axial.zc[k], 1 - axial.phi[k]});
    const double phiRef = plateauSolidFraction(axial, z0, zmax, d);
    const double zmid = z0 + 0.5 * (zmax - z0);
    double ztop = axial.topBelow(0.5 * phiRef, zmid), phiCore = phiRef;
    // A pot at most 2 d wide has no core; its top is found from the plateau.
    const double Rcore = R - d;
    const bool hasCore = Rcore > 0;
    for (int it = 0; it < 20 && hasCore; ++it) {
        const double z1 = z0 + d, z2 = ztop - d;
        phiCore = z2 > z1 ? solidIn(g, Rcore, z1, z2) / (M_PI * Rcore * Rcore * (z2 - z1)) : phiRef;
        const double zn = axial.topBelow(0.5 * phiCore, zmid);
        if (std::abs(zn - ztop) < 1e-9) break;
        ztop = zn;
    }
    const double z1 = z0 + d, z2 = ztop - d;
    rep.bedHeight = ztop - z0;
    rep.porosityCore = hasCore ? 1 - phiCore : std::numeric_limits<double>::quiet_NaN();
    rep.porosityOverall = 1 - solidIn(g, R, z0, ztop) / (M_PI * R * R * (ztop - z0));
    // The radial profile over the core heights (the whole bed's where it is too shallow to
    // have them).
    const double zr1 = z2 > z1 ? z1 : z0, zr2 = z2 > z1 ? z2 : ztop;
    if (!(zr2 > zr1)) return rep;
    radialProfile(rep, g, R, d, zr1, zr2);
    return rep;
}

} // namespace sinterbed::dem
