// [[materials]]: each material's name, density, stiffness, liquid and granule shape.
#include "recipe_readers.hpp"

#include "sinterbed/dem/shape/rounded_solid.hpp"

#include <fmt/core.h>
#include <toml++/toml.h>

#include <algorithm>
#include <limits>
#include <set>

namespace sinterbed::dem::recipe_detail {
namespace {

// [materials.shape] vertices: the core's points, each [x, y, z].
std::vector<Vec3> readVertices(Section& s, const std::string& path)
{
    const toml::array* a = s.array("vertices");
    if (!a) throw RecipeError(fmt::format("{}.vertices is missing: required, an array of [x, y, z] points", path));
    std::vector<Vec3> points;
    for (std::size_t k = 0; k < a->size(); ++k) {
        const toml::array* q = (*a)[k].as_array();
        Vec3 v;
        bool ok = q && q->size() == 3;
        for (std::size_t c = 0; ok && c < 3; ++c) {
            if (auto d = (*q)[c].as_floating_point()) v[c] = d->get();
            else if (auto i = (*q)[c].as_integer()) v[c] = static_cast<double>(i->get());
            else ok = false;
        }
        if (!ok) throw RecipeError(fmt::format("{}.vertices[{}]: must be a point [x, y, z] of three numbers", path, k));
        points.push_back(v);
    }
    return points;
}

// [materials.shape]: the granules' shape (rounded_solid.hpp); spheres when absent.
ShapeSpec readShape(Section s, const std::string& path)
{
    ShapeSpec spec;
    spec.path = path;
    if (!s.present()) return spec;
    spec.kind = parseShapeKind(s.text("kind", {"sphere", "polyhedron", "platonic", "polygon", "vertices"}, "sphere"),
                               spec.path);
    if (spec.kind != ShapeKind::Sphere) spec.rounding = s.number("rounding", 0.0, 1e3, 0.2);
    switch (spec.kind) {
    case ShapeKind::Polyhedron:
        spec.corners = static_cast<int>(s.integer("corners", 0, 1000, std::nullopt));
        spec.elongation = s.number("elongation", -1e3, 1e3, 1.0);
        spec.flatness = s.number("flatness", -1e3, 1e3, 1.0);
        spec.seed = s.integer("seed", 0, std::numeric_limits<std::int64_t>::max(), 1);
        break;
    case ShapeKind::Platonic: spec.platonic = s.text("solid", {}, std::nullopt); break;
    case ShapeKind::Polygon:
        spec.corners = static_cast<int>(s.integer("corners", 0, 1000, std::nullopt));
        spec.thickness = s.number("thickness", -1e3, 1e3, 0.5);
        break;
    case ShapeKind::Vertices: spec.points = readVertices(s, spec.path); break;
    case ShapeKind::Sphere: break;
    }
    s.finish();
    (void)makeRoundedSolid(spec); // the hull too: a flat set of points is refused here, before any work
    return spec;
}

} // namespace

std::size_t materialIndex(const Recipe& r, Section& s, const std::string& key, std::optional<std::string> fallback)
{
    std::vector<std::string> names;
    for (const auto& m : r.materials) names.push_back(m.name);
    const std::string name = s.text(key, names, fallback);
    return std::find(names.begin(), names.end(), name) - names.begin();
}

// [[materials]]: each material's name (unique), density, stiffness and liquid.
void readMaterials(Section& top, Recipe& r)
{
    const toml::array* mats = top.array("materials");
    if (!mats || mats->empty()) throw RecipeError("materials is missing: required, an array of tables [[materials]]");
    std::set<std::string> seen;
    for (std::size_t k = 0; k < mats->size(); ++k) {
        const std::string path = fmt::format("materials[{}]", k);
        if (!(*mats)[k].as_table()) throw RecipeError(fmt::format("{}: must be a table", path));
        Section s((*mats)[k].as_table(), path);
        Material m;
        m.name = s.text("name", {}, std::nullopt);
        if (m.name.empty() || seen.count(m.name))
            throw RecipeError(fmt::format("{}.name = {}: must be a non-empty name not used before", path, quotedText(m.name)));
        seen.insert(m.name);
        // required: a default (glass, 2500) would silently give a sinter granule the wrong mass
        m.density = s.number("density", 1.0, 30000.0, std::nullopt, "kg/m3");
        m.youngsModulus = s.number("youngs_modulus", 1e3, 1e13, std::nullopt, "Pa");
        m.poissonRatio = s.number("poisson_ratio", 0.0, 0.499, 0.25);
        m.liquidFraction = s.number("liquid_fraction", 0.0, 0.5, 0.0,
                                    "(free liquid volume / particle volume, over all the material's particles)");
        // The film of the surface split needs the size distribution: set below, after [particles].
        m.liquidSplit = s.text("liquid_split", {"surface", "mass"}, "surface") == "mass" ? LiquidSplit::Mass
                                                                                          : LiquidSplit::Surface;
        r.shapes.push_back(readShape(s.sub("shape", false), path + ".shape"));
        s.finish();
        r.materials.push_back(m);
    }
}

} // namespace sinterbed::dem::recipe_detail
