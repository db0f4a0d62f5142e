// A shape at equal-volume diameter 1: the hull of the spec's points, scaled so
// that the core swept by the rounding radius rho / 2 has the volume pi / 6, then
// moved to its centroid and turned into its principal frame.
#include "sinterbed/dem/shape/rounded_solid.hpp"

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>

namespace sinterbed::dem {

namespace {
HullMesh scaled(HullMesh m, double s, const Vec3& shift)
{
    for (Vec3& v : m.vertices) v = s * (v - shift);
    return m;
}
// The eigenvectors, except where moments coincide (a cube, a regular prism's two equal
// ones): any axes of that eigenspace are principal, and those nearest the input's own
// axes are kept, so a cube stays aligned with its faces.
Eigen::Matrix3d principalAxes(const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>& eig)
{
    const Vec3 l = eig.eigenvalues();
    const double tol = 1e-10 * l.cwiseAbs().maxCoeff();
    Eigen::Matrix3d a = eig.eigenvectors();
    const bool equal01 = l[1] - l[0] <= tol, equal12 = l[2] - l[1] <= tol;
    if (equal01 && equal12) return Eigen::Matrix3d::Identity();
    if (equal01 || equal12) {
        const int unique = equal01 ? 2 : 0, p = equal01 ? 0 : 1, q = equal01 ? 1 : 2;
        const Vec3 u = a.col(unique);
        // the input axis that lies most nearly in the plane of the equal moments, projected on it
        int k = 0;
        for (int c = 1; c < 3; ++c)
            if (std::abs(u[c]) < std::abs(u[k])) k = c;
        const Vec3 e = (Vec3::Unit(k) - u[k] * u).normalized();
        a.col(p) = e;
        a.col(q) = u.cross(e);
    }
    if (a.determinant() < 0) a.col(2) = -a.col(2);
    return a;
}
} // namespace

RoundedSolid makeRoundedSolid(const ShapeSpec& spec)
{
    validateShapeSpec(spec);
    RoundedSolid out;
    out.kind = spec.kind;
    const double targetVolume = M_PI / 6.0;
    if (spec.kind == ShapeKind::Sphere) {
        out.core.vertices = {Vec3::Zero()};
        out.rounding = 0.5;
        out.volume = targetVolume;
        out.surface = M_PI;
        out.principalInertiaPerMass = Vec3::Constant(0.4 * 0.25);
        out.boundingRadius = 0.5;
        out.sphericity = 1.0;
        out.extents = Vec3::Ones();
        return out;
    }
    const std::string field = spec.kind == ShapeKind::Vertices ? spec.path + ".vertices" : spec.path;
    HullMesh unitHull = convexHull(shapeCorePoints(spec), field);
    Vec3 mean = Vec3::Zero();
    for (const Vec3& v : unitHull.vertices) mean += v;
    mean /= static_cast<double>(unitHull.vertices.size());
    unitHull = scaled(std::move(unitHull), 1.0, mean);

    // V(s) = V0 s^3 + S0 r s^2 + M0 r^2 s + 4/3 pi r^3 grows with the core's scale s: its
    // coefficients from the unit hull's sharp and once-rounded properties.
    const double r = 0.5 * spec.rounding;
    const RoundedMassProperties sharp = roundedMassProperties(unitHull, 0.0);
    const RoundedMassProperties unitRounded = roundedMassProperties(unitHull, 1.0);
    const double V0 = sharp.volume, S0 = sharp.surface;
    const double M0 = unitRounded.volume - V0 - S0 - 4.0 / 3.0 * M_PI;
    const std::function<double(double)> volumeAt = [&](double s) {
        return ((V0 * s + S0 * r) * s + M0 * r * r) * s + 4.0 / 3.0 * M_PI * r * r * r;
    };
    double lo = 0.0, hi = std::cbrt(targetVolume / V0);
    for (int k = 0; k < 200 && hi - lo > 1e-16 * hi; ++k) {
        const double mid = 0.5 * (lo + hi);
        (volumeAt(mid) < targetVolume ? lo : hi) = mid;
    }
    const double s = 0.5 * (lo + hi);

    HullMesh hull = scaled(unitHull, s, Vec3::Zero());
    const RoundedMassProperties mp = roundedMassProperties(hull, r);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(mp.inertiaPerDensity());
    const Eigen::Matrix3d axes = principalAxes(eig);
    for (Vec3& v : hull.vertices) v = axes.transpose() * (v - mp.centroid);

    out.hull = hull;
    out.core.vertices = hull.vertices;
    out.rounding = r;
    out.volume = mp.volume;
    out.surface = mp.surface;
    out.principalInertiaPerMass = eig.eigenvalues() / mp.volume;
    out.corners = static_cast<int>(hull.vertices.size());
    double reach = 0;
    Vec3 hiExt = Vec3::Constant(-1e300), loExt = Vec3::Constant(1e300);
    for (const Vec3& v : hull.vertices) {
        reach = std::max(reach, v.norm());
        hiExt = hiExt.cwiseMax(v);
        loExt = loExt.cwiseMin(v);
    }
    out.boundingRadius = reach + r;
    out.sphericity = std::cbrt(M_PI) * std::pow(6.0 * mp.volume, 2.0 / 3.0) / mp.surface;
    Vec3 ext = hiExt - loExt + Vec3::Constant(2.0 * r);
    std::sort(ext.data(), ext.data() + 3, std::greater<double>());
    out.extents = ext;
    return out;
}

} // namespace sinterbed::dem
