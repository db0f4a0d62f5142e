#include "sinterbed/dem/shape/surface_mesh.hpp"

#include <fmt/core.h>

#include <map>
#include <utility>

namespace sinterbed::dem {

SurfaceMesh icosphere(int subdivisions)
{
    if (subdivisions < 0 || subdivisions > 5)
        throw DemError(fmt::format("icosphere: subdivisions = {}; 0 to 5 are allowed", subdivisions));
    const double t = (1 + std::sqrt(5.0)) / 2;
    SurfaceMesh m;
    for (const Vec3& v : {Vec3(-1, t, 0), Vec3(1, t, 0), Vec3(-1, -t, 0), Vec3(1, -t, 0), Vec3(0, -1, t),
                          Vec3(0, 1, t), Vec3(0, -1, -t), Vec3(0, 1, -t), Vec3(t, 0, -1), Vec3(t, 0, 1),
                          Vec3(-t, 0, -1), Vec3(-t, 0, 1)})
        m.vertices.push_back(v.normalized());
    m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                   {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                   {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    for (int level = 0; level < subdivisions; ++level) {
        std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> middle;
        auto mid = [&](std::uint32_t a, std::uint32_t b) {
            const auto key = std::minmax(a, b);
            const auto it = middle.find(key);
            if (it != middle.end()) return it->second;
            m.vertices.push_back((m.vertices[a] + m.vertices[b]).normalized());
            const auto k = static_cast<std::uint32_t>(m.vertices.size() - 1);
            middle.emplace(key, k);
            return k;
        };
        std::vector<std::array<std::uint32_t, 3>> finer;
        for (const auto& f : m.triangles) {
            const std::uint32_t ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
            finer.push_back({f[0], ab, ca});
            finer.push_back({f[1], bc, ab});
            finer.push_back({f[2], ca, bc});
            finer.push_back({ab, bc, ca});
        }
        m.triangles = std::move(finer);
    }
    m.normals = m.vertices;
    return m;
}

SurfaceMesh roundedSurface(const ConvexCore& core, double rounding, int subdivisions)
{
    SurfaceMesh m = icosphere(subdivisions);
    const Placement here;
    for (std::size_t k = 0; k < m.vertices.size(); ++k) {
        const Vec3 n = m.normals[k];
        m.vertices[k] = supportPoint(core, here, n) + rounding * n;
    }
    return m;
}

double enclosedVolume(const SurfaceMesh& mesh)
{
    double v = 0;
    for (const auto& f : mesh.triangles)
        v += mesh.vertices[f[0]].dot(mesh.vertices[f[1]].cross(mesh.vertices[f[2]]));
    return v / 6;
}

} // namespace sinterbed::dem
