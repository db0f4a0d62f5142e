#include "sinterbed/dem/shape/body_samples.hpp"

#include <fmt/format.h>

#include <cmath>

namespace sinterbed::dem {

namespace {

double radicalInverse(unsigned long index, unsigned base)
{
    double inverse = 0, digit = 1.0 / base;
    while (index > 0) {
        inverse += digit * double(index % base);
        index /= base;
        digit /= base;
    }
    return inverse;
}

} // namespace

std::vector<Vec3> bodySamples(const ConvexCore& core, double rounding, double boundingRadius, int count)
{
    if (count < 1) throw DemError(fmt::format("body samples: count = {}; at least 1 is needed", count));
    if (!(rounding > 0) || !(boundingRadius > 0))
        throw DemError(fmt::format("body samples: rounding = {}, bounding radius = {}; both must be positive",
                                   rounding, boundingRadius));
    if (core.vertices.empty()) throw DemError("body samples: the core has no vertices");
    const ConvexCore probe{{Vec3::Zero()}};
    std::vector<Vec3> points;
    points.reserve(std::size_t(count));
    // The body fills at least a few per cent of the cube around its bounding ball (a
    // needle-thin body less): the bound only stops a body the cube misses from hanging.
    const unsigned long maxTries = 100000ul * std::size_t(count);
    for (unsigned long index = 1; points.size() < std::size_t(count); ++index) {
        if (index > maxTries)
            throw DemError(fmt::format("body samples: {} of {} points found in {} tries; the body does not lie in "
                                       "its bounding ball of radius {}",
                                       points.size(), count, maxTries, boundingRadius));
        const Vec3 p = boundingRadius * Vec3(2 * radicalInverse(index, 2) - 1, 2 * radicalInverse(index, 3) - 1,
                                             2 * radicalInverse(index, 5) - 1);
        Placement at;
        at.position = p;
        const CoreDistance d = coreDistance(core, Placement{}, probe, at);
        if (d.intersecting || d.distance <= rounding) points.push_back(p);
    }
    return points;
}

} // namespace sinterbed::dem
