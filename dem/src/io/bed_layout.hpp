// The datasets a bed file and a checkpoint share (bed_file.cpp, checkpoint_file.cpp):
// the particle columns, the walls' signatures and the texts under /metadata.
#pragma once
#include "sinterbed/dem/io/hdf5_file.hpp"
#include "sinterbed/dem/system.hpp"

#include <optional>
#include <string>
#include <vector>

namespace sinterbed::dem::bed_layout {

// Every wall's signature, one per line, in the system's order.
inline std::string wallSignatures(const DemSystem& sys)
{
    std::string s;
    for (const auto& w : sys.walls) s += w->signature() + "\n";
    return s;
}

inline std::vector<double> flat(const std::vector<Vec3>& v)
{
    std::vector<double> out(3 * v.size());
    for (std::size_t i = 0; i < v.size(); ++i)
        for (int k = 0; k < 3; ++k) out[3 * i + k] = v[i][k];
    return out;
}

inline std::vector<Vec3> unflat(const std::vector<double>& d)
{
    std::vector<Vec3> out(d.size() / 3);
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = Vec3(d[3 * i], d[3 * i + 1], d[3 * i + 2]);
    return out;
}

// A numeric dataset with its unit ("1" for counts, indices and fractions), so that a reader of
// the file (h5py, HDFView, ParaView) need not look the units up.
template <class T>
void put(H5File& f, const std::string& name, const std::vector<T>& data, std::size_t cols, const char* units)
{
    f.write(name, data, cols);
    f.attr(name, "units", units);
}

// units = false (the checkpoint): no attribute that its checksum does not cover, so that a
// corrupted byte has nowhere to go unnoticed; its units are those of the bed's datasets.
inline void writeParticles(H5File& f, const ParticleStore& p, bool units)
{
    auto column = [&](const std::string& name, const auto& data, std::size_t cols, const char* unit) {
        if (units) put(f, name, data, cols, unit);
        else f.write(name, data, cols);
    };
    f.group("/particles");
    column("/particles/id", p.id, 1, "1");
    column("/particles/material", p.material, 1, "1");
    if (units && p.oriented()) {
        // A bed of shaped granules: its readers (the flow, the analysis) take each granule as
        // its equal-volume sphere, so the radius is that sphere's; the bodies themselves
        // follow (orientation w, x, y, z from the principal frame; the bounding radius).
        column("/particles/radius", p.equalVolumeRadii(), 1, "m");
        column("/particles/bounding_radius", p.radius, 1, "m");
        column("/particles/orientation", p.orientationComponents(), 4, "1");
    } else {
        column("/particles/radius", p.radius, 1, "m");
    }
    column("/particles/liquid", p.liquid, 1, "m3");
    column("/particles/position", flat(p.x), 3, "m");
    column("/particles/velocity", flat(p.v), 3, "m/s");
    column("/particles/angular_velocity", flat(p.w), 3, "rad/s");
}

// Text without a bound on its length (the recipe with its comments, the walls) is a
// string dataset under /metadata: an HDF5 attribute holds at most 64 KiB, so a long
// comment, a long material name or 2,000 sieve classes made the pack fail at its end.
inline void writeText(H5File& f, const std::string& name, const std::string& text)
{
    if (!f.exists("/metadata")) f.group("/metadata");
    f.writeString("/metadata/" + name, text);
}

// The text NAME of a file: /metadata/NAME, or the attribute NAME on / in files written
// before the text moved there; nothing when neither is present.
inline std::optional<std::string> storedText(const H5File& f, const std::string& name)
{
    if (f.exists("/metadata/" + name)) return f.readString("/metadata/" + name);
    if (f.hasAttr("/", name)) return f.attrString("/", name);
    return std::nullopt;
}

} // namespace sinterbed::dem::bed_layout
