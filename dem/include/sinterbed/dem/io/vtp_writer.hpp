// Particles as binary VTK XML PolyData (.vtp) for ParaView, one vertex per
// particle, and a time series of such files indexed by a ParaView collection
// (.pvd). The data are appended raw (no base64), so a bed of a million beads
// writes in a fraction of a second and reads back bit for bit.
#pragma once
#include "sinterbed/dem/system.hpp"

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace sinterbed::dem {

/// One point-data array: NUMBER-OF-POINTS * components values, row-major
/// (the components of point 0, then of point 1, ...).
struct VtpPointArray {
    std::string name;
    int components = 1;
    std::vector<double> values;
};

/// Binary (appended, raw, header_type UInt64, little-endian) VTK XML PolyData
/// with one vertex per particle. Always writes the point arrays "radius" and
/// "diameter" (m) besides EXTRA. Written to PATH.tmp and renamed, so a reader
/// never sees half a file. Throws std::runtime_error naming the path on an I/O
/// failure, and for arrays whose lengths do not match the positions.
void writeParticleVtp(const std::string& path, const std::vector<std::array<double, 3>>& position,
                      const std::vector<double>& radius, const std::vector<VtpPointArray>& extra);

/// The DEM bed: radius, diameter, velocity, angular_velocity, material, id.
void writeParticleVtp(const std::string& path, const DemSystem& sys);

/// Shaped granules drawn as their rounded bodies: each one a closed triangle mesh on the
/// directions of an icosphere of `subdivisions` (surface_mesh.hpp; 2 gives 162 points and
/// 320 triangles a granule, 1 gives 42 and 80), in single precision, with the point arrays
/// normals (outward, for smooth shading), material and id (the granule's: its other fields
/// are in writeParticleVtp's file). Throws DemError for a bed of spheres, and as
/// writeParticleVtp on an I/O failure.
void writeGranuleSurfacesVtp(const std::string& path, const DemSystem& sys, int subdivisions = 2);

/// A time series: DIR/NAME_NNNNNN.vtp files and DIR/NAME.pvd indexing them
/// with their times (s). The .pvd is rewritten (to a temporary file, then
/// renamed) after each frame, so a run killed at any moment leaves a valid
/// index of the frames written so far.
///
/// Opening a series whose DIR/NAME.pvd already exists continues it: the frames
/// it lists are kept, numbering goes on after the highest one, and frames at or
/// after a time given to truncateAfter are dropped, so a pack resumed from a
/// checkpoint neither repeats nor loses frames.
class VtpSeries {
public:
    VtpSeries(std::filesystem::path dir, std::string name);

    /// Write frame NAME_NNNNNN.vtp of SYS at TIME and index it.
    void add(double time, const DemSystem& sys);

    /// Forget the frames later than TIME (those a killed run wrote after the
    /// checkpoint it resumes from), delete their files and rewrite the index.
    void truncateAfter(double time);

    /// Simulated time of the last frame, or -infinity for an empty series.
    double lastTime() const;
    std::size_t frameCount() const { return frames_.size(); }
    std::filesystem::path pvdPath() const { return dir_ / (name_ + ".pvd"); }

    struct Frame {
        double time = 0;
        std::string file; ///< relative to the series' folder
        int index = 0;
    };
    const std::vector<Frame>& frames() const { return frames_; }

private:
    void writeIndex() const;

    std::filesystem::path dir_;
    std::string name_;
    std::vector<Frame> frames_;
    int nextIndex_ = 0;
};

} // namespace sinterbed::dem
