#include "sinterbed/cfd/particle_samples.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sinterbed::coupling {

namespace {

std::vector<std::array<double, 3>> unitBallSamples(int m)
{
    const int S = std::max(1, int(std::lround(std::cbrt(m / 4.0))));
    const int K = std::max(1, m / S);
    const double golden = M_PI * (3 - std::sqrt(5.0));
    std::vector<std::array<double, 3>> pts;
    for (int s = 0; s < S; ++s) {
        const double r = std::cbrt((s + 0.5) / S);
        for (int k = 0; k < K; ++k) {
            const double z = 1 - (2 * k + 1.0) / K;
            const double rho = std::sqrt(std::max(0.0, 1 - z * z));
            const double phi = golden * k + s * golden;
            pts.push_back({r * rho * std::cos(phi), r * rho * std::sin(phi), r * z});
        }
    }
    return pts;
}

// v turned by the unit quaternion q = (w, x, y, z): v + 2 w (u x v) + 2 u x (u x v).
std::array<double, 3> turned(const std::array<double, 4>& q, const std::array<double, 3>& v)
{
    const double w = q[0], ux = q[1], uy = q[2], uz = q[3];
    const double tx = 2 * (uy * v[2] - uz * v[1]), ty = 2 * (uz * v[0] - ux * v[2]), tz = 2 * (ux * v[1] - uy * v[0]);
    return {v[0] + w * tx + (uy * tz - uz * ty), v[1] + w * ty + (uz * tx - ux * tz),
            v[2] + w * tz + (ux * ty - uy * tx)};
}

} // namespace

ParticleSamples::ParticleSamples(const ParticleBed& bed, int perParticle)
{
    if (perParticle < 1)
        throw std::runtime_error("samples per particle = " + std::to_string(perParticle) + ": at least 1 is needed");
    if (!bed.shaped()) {
        ball_ = unitBallSamples(perParticle);
        count_ = int(ball_.size());
        return;
    }
    for (const BodyShape& body : bed.shapes) bodies_.push_back(bodySamplePoints(body, perParticle));
    count_ = perParticle;
}

std::array<double, 3> ParticleSamples::point(const ParticleBed& bed, std::size_t i, int k) const
{
    const auto& x = bed.position[i];
    if (bodies_.empty()) {
        const double r = bed.radius[i];
        const auto& u = ball_[std::size_t(k)];
        return {x[0] + r * u[0], x[1] + r * u[1], x[2] + r * u[2]};
    }
    const double d = 2 * bed.radius[i];
    const auto u = turned(bed.orientation[i], bodies_[bed.material[i]][std::size_t(k)]);
    return {x[0] + d * u[0], x[1] + d * u[1], x[2] + d * u[2]};
}

double ParticleSamples::sphericity(const ParticleBed& bed, std::size_t i) const
{
    return bodies_.empty() ? 1.0 : bed.shapes[bed.material[i]].sphericity;
}

} // namespace sinterbed::coupling
