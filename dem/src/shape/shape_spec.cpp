#include "sinterbed/dem/shape/shape_spec.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <random>

namespace sinterbed::dem {

namespace {
constexpr std::array<std::pair<ShapeKind, const char*>, 5> kKinds{{{ShapeKind::Sphere, "sphere"},
                                                                    {ShapeKind::Polyhedron, "polyhedron"},
                                                                    {ShapeKind::Platonic, "platonic"},
                                                                    {ShapeKind::Polygon, "polygon"},
                                                                    {ShapeKind::Vertices, "vertices"}}};
constexpr std::array<const char*, 5> kPlatonic{"tetrahedron", "cube", "octahedron", "dodecahedron", "icosahedron"};
constexpr int kMinPolyhedronCorners = 4, kMaxPolyhedronCorners = 64;
constexpr int kMinPolygonCorners = 3, kMaxPolygonCorners = 64;

void requireRatio(double value, const std::string& field, const char* what)
{
    if (!(value > 0.0 && value <= 1.0))
        throw RecipeError(fmt::format("{} = {}: {} must lie in (0, 1]", field, value, what));
}

// A uniform double in [0, 1) from the generator's 53 high bits: the same on every platform
// (the standard's distributions are not).
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

std::vector<Vec3> platonicPoints(const std::string& name)
{
    const double g = 0.5 * (1.0 + std::sqrt(5.0)); // the golden ratio
    std::vector<Vec3> p;
    auto signs = [&](double a, double b, double c) {
        for (double sa : {-1.0, 1.0})
            for (double sb : {-1.0, 1.0})
                for (double sc : {-1.0, 1.0}) p.emplace_back(sa * a, sb * b, sc * c);
    };
    if (name == "tetrahedron") return {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
    if (name == "cube") signs(1, 1, 1);
    if (name == "octahedron") return {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    if (name == "icosahedron") {
        // (0, +-1, +-g) and its cyclic permutations
        for (double s1 : {-1.0, 1.0})
            for (double s2 : {-1.0, 1.0}) {
                p.emplace_back(0, s1, s2 * g);
                p.emplace_back(s1, s2 * g, 0);
                p.emplace_back(s2 * g, 0, s1);
            }
    }
    if (name == "dodecahedron") {
        signs(1, 1, 1);
        for (double s1 : {-1.0, 1.0})
            for (double s2 : {-1.0, 1.0}) {
                p.emplace_back(0, s1 / g, s2 * g);
                p.emplace_back(s1 / g, s2 * g, 0);
                p.emplace_back(s2 * g, 0, s1 / g);
            }
    }
    return p;
}
} // namespace

const char* shapeKindName(ShapeKind kind)
{
    for (const auto& [k, name] : kKinds)
        if (k == kind) return name;
    return "?";
}

ShapeKind parseShapeKind(const std::string& name, const std::string& path)
{
    for (const auto& [k, n] : kKinds)
        if (name == n) return k;
    throw RecipeError(fmt::format("{}.kind = \"{}\": allowed are \"sphere\", \"polyhedron\", \"platonic\", "
                                  "\"polygon\" and \"vertices\"", path, name));
}

void validateShapeSpec(const ShapeSpec& s)
{
    if (s.kind == ShapeKind::Sphere) return;
    if (!(s.rounding > 0.0 && s.rounding < 1.0))
        throw RecipeError(fmt::format(
            "{}.rounding = {}: the rounding radius over the body's equal-volume radius must lie in (0, 1): "
            "0 leaves sharp edges, where a contact has no normal, and 1 or more is larger than the body "
            "(no core is left; use kind = \"sphere\")", s.path, s.rounding));
    switch (s.kind) {
    case ShapeKind::Polyhedron:
        if (s.corners < kMinPolyhedronCorners || s.corners > kMaxPolyhedronCorners)
            throw RecipeError(fmt::format("{}.corners = {}: a random polyhedron has {} to {} corners", s.path,
                                          s.corners, kMinPolyhedronCorners, kMaxPolyhedronCorners));
        requireRatio(s.elongation, s.path + ".elongation", "the intermediate over the long axis");
        requireRatio(s.flatness, s.path + ".flatness", "the short over the intermediate axis");
        break;
    case ShapeKind::Platonic: {
        bool known = false;
        for (const char* n : kPlatonic) known |= s.platonic == n;
        if (!known)
            throw RecipeError(fmt::format("{}.solid = \"{}\": allowed are \"tetrahedron\", \"cube\", "
                                          "\"octahedron\", \"dodecahedron\" and \"icosahedron\"", s.path,
                                          s.platonic));
        break;
    }
    case ShapeKind::Polygon:
        if (s.corners < kMinPolygonCorners || s.corners > kMaxPolygonCorners)
            throw RecipeError(fmt::format("{}.corners = {}: a polygon prism has {} to {} corners", s.path,
                                          s.corners, kMinPolygonCorners, kMaxPolygonCorners));
        requireRatio(s.thickness, s.path + ".thickness", "the prism's thickness over the polygon's diameter");
        break;
    case ShapeKind::Vertices:
        if (s.points.size() < 4)
            throw RecipeError(fmt::format("{}.vertices: {} point(s): a core needs at least 4 points that are "
                                          "not in one plane", s.path, s.points.size()));
        break;
    case ShapeKind::Sphere: break;
    }
}

std::vector<Vec3> shapeCorePoints(const ShapeSpec& s)
{
    switch (s.kind) {
    case ShapeKind::Sphere: return {Vec3::Zero()};
    case ShapeKind::Polyhedron: {
        // Corners uniform on the unit sphere (Archimedes: z uniform, azimuth uniform), then the
        // axes scaled: every corner lies on an ellipsoid, so every one is extreme.
        std::mt19937_64 rng(s.seed);
        const Vec3 axes(1.0, s.elongation, s.elongation * s.flatness);
        std::vector<Vec3> p;
        for (int k = 0; k < s.corners; ++k) {
            const double z = 2.0 * unit(rng) - 1.0;
            const double phi = 2.0 * M_PI * unit(rng);
            const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
            p.push_back(Vec3(rho * std::cos(phi), rho * std::sin(phi), z).cwiseProduct(axes));
        }
        return p;
    }
    case ShapeKind::Platonic: return platonicPoints(s.platonic);
    case ShapeKind::Polygon: {
        // a regular polygon of circumradius 1, the prism's half thickness = thickness
        std::vector<Vec3> p;
        for (int k = 0; k < s.corners; ++k) {
            const double a = 2.0 * M_PI * k / s.corners;
            for (double side : {-1.0, 1.0}) p.emplace_back(std::cos(a), std::sin(a), side * s.thickness);
        }
        return p;
    }
    case ShapeKind::Vertices: return s.points;
    }
    return {};
}

} // namespace sinterbed::dem
