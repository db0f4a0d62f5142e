#include "sinterbed/dem/io/vtp_writer.hpp"

#include "sinterbed/dem/shape/rounded_solid.hpp"
#include "sinterbed/dem/shape/surface_mesh.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

namespace sinterbed::dem {
namespace {

// The appended block is the host's bytes as they are; the header says LittleEndian.
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the VTP writer writes host-order bytes as LittleEndian");

// One array of the appended block, in the VTK type it is written as.
struct RawArray {
    std::string name;
    const char* vtkType;
    int components;
    std::string bytes;
};

template <class T>
RawArray raw(std::string name, const char* vtkType, int components, const std::vector<T>& v)
{
    RawArray a{std::move(name), vtkType, components, std::string(v.size() * sizeof(T), '\0')};
    if (!v.empty()) std::memcpy(a.bytes.data(), v.data(), a.bytes.size());
    return a;
}

std::string xmlEscape(const std::string& s)
{
    std::string o;
    for (char c : s) {
        switch (c) {
        case '&': o += "&amp;"; break;
        case '<': o += "&lt;"; break;
        case '>': o += "&gt;"; break;
        case '"': o += "&quot;"; break;
        default: o += c;
        }
    }
    return o;
}

void renameInto(const std::string& tmp, const std::string& path)
{
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const std::string why = std::strerror(errno);
        std::remove(tmp.c_str());
        throw DemError(fmt::format("cannot rename {} to {}: {}", tmp, path, why));
    }
}

// Write TEXT to PATH through PATH.tmp, so a reader (ParaView watching the
// folder, a resumed run) sees the old file or the whole new one.
template <class WriteBody>
void writeAtomically(const std::string& path, WriteBody&& body)
{
    const std::string tmp = path + ".tmp";
    {
        std::ofstream o(tmp, std::ios::binary | std::ios::trunc);
        if (!o) throw DemError(fmt::format("cannot write {}: {}", path, std::strerror(errno)));
        body(o);
        o.flush();
        if (!o) {
            o.close();
            std::remove(tmp.c_str());
            throw DemError(fmt::format("error while writing {} (disk full?)", path));
        }
    }
    renameInto(tmp, path);
}

// Triangles (three point indices each) of a surface file, with its points in single precision
// (a drawing: a bed's surfaces are hundreds of points a granule); none: one vertex cell per
// point, the points in double precision.
struct Triangles {
    std::vector<std::int32_t> connectivity;
};

void writePolyData(const std::string& path, std::size_t n, const std::string& pointBytes,
                   const std::vector<RawArray>& pointData, const Triangles* triangles = nullptr,
                   const char* normals = nullptr)
{
    const std::size_t cells = triangles ? triangles->connectivity.size() / 3 : n;
    RawArray conn, offs;
    if (triangles) {
        std::vector<std::int32_t> offsets(cells);
        for (std::size_t i = 0; i < cells; ++i) offsets[i] = static_cast<std::int32_t>(3 * (i + 1));
        conn = raw("connectivity", "Int32", 1, triangles->connectivity);
        offs = raw("offsets", "Int32", 1, offsets);
    } else {
        std::vector<std::int64_t> connectivity(n), offsets(n);
        for (std::size_t i = 0; i < n; ++i) connectivity[i] = static_cast<std::int64_t>(i), offsets[i] = static_cast<std::int64_t>(i + 1);
        conn = raw("connectivity", "Int64", 1, connectivity);
        offs = raw("offsets", "Int64", 1, offsets);
    }
    const RawArray points{"Points", triangles ? "Float32" : "Float64", 3, pointBytes};

    // Each array in the appended block is its byte count (UInt64) and its bytes;
    // OFFSET is where that count starts, counted from the byte after '_'.
    std::uint64_t offset = 0;
    std::ostringstream xml;
    auto declare = [&](const RawArray& a, bool named) {
        xml << "<DataArray type=\"" << a.vtkType << '"';
        if (named) xml << " Name=\"" << xmlEscape(a.name) << '"';
        xml << " NumberOfComponents=\"" << a.components << "\" format=\"appended\" offset=\"" << offset << "\"/>\n";
        offset += sizeof(std::uint64_t) + a.bytes.size();
    };
    xml << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
        << "<PolyData>\n<Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << (triangles ? 0 : n)
        << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"" << (triangles ? cells : 0) << "\">\n"
        << "<PointData Scalars=\"" << (triangles ? "material" : "radius") << '"';
    if (normals) xml << " Normals=\"" << normals << '"';
    xml << ">\n";
    for (const RawArray& a : pointData) declare(a, true);
    xml << "</PointData>\n<Points>\n";
    declare(points, false);
    xml << "</Points>\n" << (triangles ? "<Polys>\n" : "<Verts>\n");
    declare(conn, true);
    declare(offs, true);
    xml << (triangles ? "</Polys>\n" : "</Verts>\n") << "</Piece>\n</PolyData>\n<AppendedData encoding=\"raw\">\n_";

    writeAtomically(path, [&](std::ofstream& o) {
        const std::string head = xml.str();
        o.write(head.data(), static_cast<std::streamsize>(head.size()));
        auto put = [&](const RawArray& a) {
            const std::uint64_t bytes = a.bytes.size();
            o.write(reinterpret_cast<const char*>(&bytes), sizeof bytes);
            o.write(a.bytes.data(), static_cast<std::streamsize>(a.bytes.size()));
        };
        for (const RawArray& a : pointData) put(a);
        put(points);
        put(conn);
        put(offs);
        o << "\n</AppendedData>\n</VTKFile>\n";
    });
}

// The arrays every particle file has: radius and diameter.
void addRadiusArrays(std::vector<RawArray>& arrays, const std::vector<double>& radius)
{
    std::vector<double> diameter(radius.size());
    std::transform(radius.begin(), radius.end(), diameter.begin(), [](double r) { return 2 * r; });
    arrays.push_back(raw("radius", "Float64", 1, radius));
    arrays.push_back(raw("diameter", "Float64", 1, diameter));
}

std::string fmtTime(double t) { return fmt::format("{:.17g}", t); }

std::string frameName(const std::string& name, int index) { return fmt::format("{}_{:06d}.vtp", name, index); }

// The value of attribute KEY in one XML start tag, or nullopt.
std::optional<std::string> attribute(const std::string& tag, const std::string& key)
{
    const std::string k = " " + key + "=\"";
    const std::size_t at = tag.find(k);
    if (at == std::string::npos) return std::nullopt;
    const std::size_t start = at + k.size();
    const std::size_t end = tag.find('"', start);
    if (end == std::string::npos) return std::nullopt;
    return tag.substr(start, end - start);
}

} // namespace

void writeParticleVtp(const std::string& path, const std::vector<std::array<double, 3>>& position,
                      const std::vector<double>& radius, const std::vector<VtpPointArray>& extra)
{
    const std::size_t n = position.size();
    if (radius.size() != n)
        throw DemError(fmt::format("{}: {} radii for {} positions", path, radius.size(), n));
    std::vector<RawArray> arrays;
    addRadiusArrays(arrays, radius);
    for (const VtpPointArray& a : extra) {
        if (a.components < 1 || a.values.size() != n * static_cast<std::size_t>(a.components))
            throw DemError(fmt::format("{}: point array \"{}\" has {} values with {} component(s); {} points need {}",
                                       path, a.name, a.values.size(), a.components, n,
                                       n * static_cast<std::size_t>(std::max(1, a.components))));
        if (a.name == "radius" || a.name == "diameter")
            throw DemError(fmt::format("{}: point array \"{}\" is written from the radii already", path, a.name));
        arrays.push_back(raw(a.name, "Float64", a.components, a.values));
    }
    std::string pointBytes(n * 3 * sizeof(double), '\0');
    if (n) std::memcpy(pointBytes.data(), position.data(), pointBytes.size());
    static_assert(sizeof(std::array<double, 3>) == 3 * sizeof(double), "positions are read as packed triples");
    writePolyData(path, n, pointBytes, arrays);
}

void writeParticleVtp(const std::string& path, const DemSystem& sys)
{
    const ParticleStore& p = sys.p;
    const std::size_t n = p.size();
    auto triples = [n](const std::vector<Vec3>& v) {
        std::vector<double> out(3 * n);
        for (std::size_t i = 0; i < n; ++i) out[3 * i] = v[i].x(), out[3 * i + 1] = v[i].y(), out[3 * i + 2] = v[i].z();
        return out;
    };
    std::vector<RawArray> arrays;
    // shaped granules: the equal-volume sphere's radius (as bed.h5), and the orientation (w, x, y, z)
    addRadiusArrays(arrays, p.equalVolumeRadii());
    if (p.oriented()) arrays.push_back(raw("orientation", "Float64", 4, p.orientationComponents()));
    arrays.push_back(raw("velocity", "Float64", 3, triples(p.v)));
    arrays.push_back(raw("angular_velocity", "Float64", 3, triples(p.w)));
    arrays.push_back(raw("material", "UInt16", 1, p.material));
    arrays.push_back(raw("id", "UInt32", 1, p.id));
    const std::vector<double> x = triples(p.x);
    std::string pointBytes(x.size() * sizeof(double), '\0');
    if (n) std::memcpy(pointBytes.data(), x.data(), pointBytes.size());
    writePolyData(path, n, pointBytes, arrays);
}

void writeGranuleSurfacesVtp(const std::string& path, const DemSystem& sys, int subdivisions)
{
    const ParticleStore& p = sys.p;
    if (!p.oriented()) throw DemError(fmt::format("{}: granule surfaces are drawn for shaped granules only", path));
    std::vector<SurfaceMesh> meshes; // per material, at unit equal-volume diameter
    for (std::size_t k = 0; k < sys.materials.size(); ++k) {
        const RoundedSolid& s = *sys.shape->solid(static_cast<std::uint16_t>(k)); // a sphere's: a point core
        meshes.push_back(roundedSurface(s.core, s.rounding, subdivisions));
    }
    std::size_t points = 0;
    for (std::size_t i = 0; i < p.size(); ++i) points += meshes[p.material[i]].vertices.size();
    if (points > std::size_t(std::numeric_limits<std::int32_t>::max()))
        throw DemError(fmt::format("{}: {} surface points are more than one file indexes; draw fewer subdivisions",
                                   path, points));
    std::vector<float> xyz, normal;
    std::vector<std::uint16_t> material;
    std::vector<std::uint32_t> id;
    Triangles tri;
    xyz.reserve(3 * points);
    normal.reserve(3 * points);
    for (std::size_t i = 0; i < p.size(); ++i) {
        const SurfaceMesh& m = meshes[p.material[i]];
        const Eigen::Matrix3d R = p.orientation[i].toRotationMatrix();
        const auto first = static_cast<std::int32_t>(xyz.size() / 3);
        for (std::size_t k = 0; k < m.vertices.size(); ++k) {
            const Vec3 x = p.x[i] + p.scale[i] * (R * m.vertices[k]), n = R * m.normals[k];
            xyz.insert(xyz.end(), {float(x.x()), float(x.y()), float(x.z())});
            normal.insert(normal.end(), {float(n.x()), float(n.y()), float(n.z())});
            material.push_back(p.material[i]);
            id.push_back(p.id[i]);
        }
        for (const auto& f : m.triangles)
            for (std::uint32_t c : f) tri.connectivity.push_back(first + static_cast<std::int32_t>(c));
    }
    std::vector<RawArray> arrays;
    arrays.push_back(raw("normals", "Float32", 3, normal));
    arrays.push_back(raw("material", "UInt16", 1, material));
    arrays.push_back(raw("id", "UInt32", 1, id));
    std::string pointBytes(xyz.size() * sizeof(float), '\0');
    if (!xyz.empty()) std::memcpy(pointBytes.data(), xyz.data(), pointBytes.size());
    writePolyData(path, points, pointBytes, arrays, &tri, "normals");
}

VtpSeries::VtpSeries(std::filesystem::path dir, std::string name) : dir_(std::move(dir)), name_(std::move(name))
{
    std::error_code ec;
    std::filesystem::create_directories(dir_, ec);
    if (ec) throw DemError(fmt::format("cannot create {}: {}", dir_.string(), ec.message()));
    const std::filesystem::path pvd = pvdPath();
    if (!std::filesystem::exists(pvd)) return;
    std::ifstream in(pvd);
    std::stringstream text;
    text << in.rdbuf();
    if (!in) throw DemError(fmt::format("cannot read {}", pvd.string()));
    const std::string s = text.str();
    if (s.find("type=\"Collection\"") == std::string::npos)
        throw DemError(fmt::format("{} is not a ParaView collection (.pvd): remove it or choose another folder", pvd.string()));
    // Only this series' own frames are taken back: NAME_NNNNNN.vtp whose file still exists.
    const std::string prefix = name_ + "_";
    for (std::size_t at = s.find("<DataSet"); at != std::string::npos; at = s.find("<DataSet", at + 1)) {
        const std::size_t end = s.find('>', at);
        if (end == std::string::npos) break;
        const std::string tag = s.substr(at, end - at);
        const auto time = attribute(tag, "timestep");
        const auto file = attribute(tag, "file");
        if (!time || !file) continue;
        char* stop = nullptr;
        const double t = std::strtod(time->c_str(), &stop);
        if (stop == time->c_str() || !std::isfinite(t)) continue;
        if (file->size() != prefix.size() + 10 || file->compare(0, prefix.size(), prefix) != 0 ||
            file->compare(file->size() - 4, 4, ".vtp") != 0)
            continue;
        const std::string digits = file->substr(prefix.size(), 6);
        if (!std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) continue;
        if (!std::filesystem::exists(dir_ / *file)) continue;
        const int index = std::stoi(digits);
        frames_.push_back({t, *file, index});
        nextIndex_ = std::max(nextIndex_, index + 1);
    }
    std::sort(frames_.begin(), frames_.end(), [](const Frame& a, const Frame& b) { return a.time < b.time; });
}

double VtpSeries::lastTime() const
{
    return frames_.empty() ? -std::numeric_limits<double>::infinity() : frames_.back().time;
}

void VtpSeries::add(double time, const DemSystem& sys)
{
    if (!std::isfinite(time) || time <= lastTime())
        throw DemError(fmt::format("{}: frame time {} s must be finite and after the last frame's, {} s",
                                   pvdPath().string(), time, lastTime()));
    const Frame f{time, frameName(name_, nextIndex_), nextIndex_};
    writeParticleVtp((dir_ / f.file).string(), sys);
    frames_.push_back(f);
    ++nextIndex_;
    writeIndex();
}

void VtpSeries::truncateAfter(double time)
{
    const auto keep = std::partition_point(frames_.begin(), frames_.end(), [time](const Frame& f) { return f.time <= time; });
    if (keep == frames_.end()) return;
    std::error_code ec;
    for (auto it = keep; it != frames_.end(); ++it) std::filesystem::remove(dir_ / it->file, ec);
    frames_.erase(keep, frames_.end());
    nextIndex_ = 0;
    for (const Frame& f : frames_) nextIndex_ = std::max(nextIndex_, f.index + 1);
    writeIndex();
}

void VtpSeries::writeIndex() const
{
    writeAtomically(pvdPath().string(), [&](std::ofstream& o) {
        o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
          << "<Collection>\n";
        for (const Frame& f : frames_)
            o << "<DataSet timestep=\"" << fmtTime(f.time) << "\" group=\"\" part=\"0\" file=\"" << xmlEscape(f.file)
              << "\"/>\n";
        o << "</Collection>\n</VTKFile>\n";
    });
}

} // namespace sinterbed::dem
