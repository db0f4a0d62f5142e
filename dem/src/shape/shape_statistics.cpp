#include "sinterbed/dem/shape/shape_statistics.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace sinterbed::dem {

namespace {

// Moments closer than this share of the middle one are taken as equal: the body turns freely
// between those axes, and which one the solid's frame calls first is arbitrary.
constexpr double kDistinctMoments = 0.01;

} // namespace

AxisOrder axisOrder(const std::vector<Vec3>& axes)
{
    AxisOrder o;
    if (axes.empty()) return o;
    Eigen::Matrix3d Q = Eigen::Matrix3d::Zero();
    for (const Vec3& u : axes) Q += 1.5 * u * u.transpose() - 0.5 * Eigen::Matrix3d::Identity();
    Q /= double(axes.size());
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(Q);
    const Vec3 director = eig.eigenvectors().col(2); // eigenvalues ascending
    o.defined = true;
    o.granules = axes.size();
    o.nematicOrder = eig.eigenvalues()[2];
    o.directorTiltDeg = std::acos(std::min(1.0, std::abs(director.z()))) * 180.0 / M_PI;
    o.verticalP2 = Q(2, 2);
    return o;
}

ShapeStatistics shapeStatistics(const StoredBed& bed)
{
    const ParticleStore& p = bed.particles;
    if (bed.orientation.size() != p.size() || bed.shapes.empty())
        throw DemError("shape statistics: the bed holds spheres (no orientation), not shaped granules");
    ShapeStatistics s;
    s.granules = p.size();
    double number = 0, weighted = 0, volume = 0;
    s.sphericityMin = 1;
    s.sphericityMax = 0;
    std::vector<Vec3> longAxes, shortAxes;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const StoredShape& shape = bed.shapes[p.material[i]];
        const double psi = shape.sphericity, v = std::pow(p.radius[i], 3);
        number += psi;
        weighted += psi * v;
        volume += v;
        s.sphericityMin = std::min(s.sphericityMin, psi);
        s.sphericityMax = std::max(s.sphericityMax, psi);
        const Vec3& I = shape.principalInertiaPerMass; // ascending
        const Eigen::Matrix3d R = bed.orientation[i].toRotationMatrix();
        if (I.allFinite() && I[0] < (1 - kDistinctMoments) * I[1]) longAxes.push_back(R.col(0));
        if (I.allFinite() && I[2] > (1 + kDistinctMoments) * I[1]) shortAxes.push_back(R.col(2));
    }
    s.sphericityByNumber = number / double(p.size());
    s.sphericityByVolume = weighted / volume;
    s.longAxis = axisOrder(longAxes);
    s.shortAxis = axisOrder(shortAxes);
    return s;
}

} // namespace sinterbed::dem
