// A packed bed as the CFD side sees it: particle centres, radii and
// velocities read from the DEM's HDF5 bed file (schema sinterbed-bed/1, see
// dem/README.md), and the drag forces written back. Plain C++ (no OpenFOAM,
// no Eigen) so the OpenFOAM function object can include it.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace sinterbed::coupling {

// A material's granule body at equal-volume diameter 1 in its principal frame: the corners of
// its convex core swept by a ball of the rounding radius.
struct BodyShape {
    std::vector<std::array<double, 3>> coreVertices;
    double rounding = 0.5;
    double sphericity = 1;    // surface of the equal-volume sphere over the body's
    double boundingRadius = 0.5;
};

struct ParticleBed {
    std::vector<std::array<double, 3>> position;  // m
    std::vector<std::array<double, 3>> velocity;  // m/s
    std::vector<double> radius;                   // m, the equal-volume radius of a shaped granule
    std::vector<std::uint16_t> material;
    double bedHeight = 0;        // m, the DEM report's bed top (half-solid-fraction point)
    double porosityOverall = 0;  // the DEM report's overall porosity
    std::optional<double> potDiameter;  // m, the pot it was packed in (where its recipe names one)
    std::string schema;
    // A bed of shaped granules (both empty for spheres): each granule's orientation (w, x, y,
    // z; body to world) and each material's body. Granule i is shapes[material[i]] scaled by
    // 2 radius[i], turned by orientation[i] and moved to position[i].
    std::vector<std::array<double, 4>> orientation;
    std::vector<BodyShape> shapes;

    bool shaped() const { return !orientation.empty(); }
    /// d32 = sum d^3 / sum d^2 of the (equal-volume) diameters: the bed's volume over its surface,
    /// as the drag takes it (granulation's one Sauter mean of a sample).
    double sauterDiameter() const;
};

// `count` (>= 1) points spread evenly through the body (each the same share of its volume),
// in its frame at equal-volume diameter 1; throws std::runtime_error for a count below 1.
std::vector<std::array<double, 3>> bodySamplePoints(const BodyShape& body, int count);

// Reads through the DEM's one bed reader (sinterbed::dem::readBedFile), so it refuses
// what that refuses: another schema, datasets of different lengths, non-finite
// positions or velocities, a degenerate bed, particles that do not fit the pot of
// the stored recipe. Throws std::runtime_error naming the file and what is wrong,
// also for a missing file and a /report without bed_height or porosity_overall.
// Cheap next to any OpenFOAM work: call it before writing a case.
ParticleBed readParticleBed(const std::string& path);

// Writes /particles/drag_force (N x 3, N) and attributes total_drag_force
// (N, three components), time and gas properties, for the bed in `bedPath`.
void writeParticleForces(const std::string& path, const std::string& bedPath,
                         const std::vector<std::array<double, 3>>& force, double time);

}  // namespace sinterbed::coupling
