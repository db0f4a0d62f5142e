// [[materials]]: each material's name, density, stiffness, liquid and granule shape.
#include "recipe_readers.hpp"

#include "sinterbed/dem/recipe_shape.hpp"

#include "sinterbed/dem/shape/rounded_solid.hpp"

#include <fmt/core.h>

#include <map>
#include <set>

namespace sinterbed::dem::recipe_detail {
namespace {

constexpr Unit kPascal{"Pa", 1.0};
constexpr Unit kKgPerM3{"kg/m3", 1.0};

// [materials.shape] vertices: the core's points, each [x, y, z].
bool readVertices(const toml::node& n, ShapeSpec& s)
{
    const toml::array* a = n.as_array();
    if (!a || a->empty()) return false;
    s.points.clear();
    for (const auto& p : *a) {
        const toml::array* q = p.as_array();
        if (!q || q->size() != 3) return false;
        Vec3 v;
        for (std::size_t c = 0; c < 3; ++c) {
            if (!(*q)[c].is_number()) return false;
            v[c] = (*q)[c].value<double>().value();
        }
        s.points.push_back(v);
    }
    return true;
}

// The shape's ranges are wide here; validateShapeSpec holds each field to what its kind takes
// and says why.
const FieldTable<ShapeSpec>& shapeTable()
{
    static const FieldTable<ShapeSpec> t = [] {
        FieldTable<ShapeSpec> t("materials.shape", "the granules' shape: a convex core swept by a sphere");
        t.choice("kind", &ShapeSpec::kind,
                 {{"sphere", ShapeKind::Sphere},
                  {"polyhedron", ShapeKind::Polyhedron},
                  {"platonic", ShapeKind::Platonic},
                  {"polygon", ShapeKind::Polygon},
                  {"vertices", ShapeKind::Vertices}},
                 ShapeKind::Sphere, "the kind of core");
        t.number("rounding", &ShapeSpec::rounding, unit::none, Range{0.0, 1e3}, 0.2,
                 "the rounding radius over the body's equal-volume radius, in (0, 1) (not for spheres)");
        t.whole("corners", &ShapeSpec::corners, Range{0, 1000}, 0,
                "polyhedron: corners of the random hull, 4 to 64; polygon: the polygon's corners, 3 to 64 "
                "(required for both)");
        t.number("elongation", &ShapeSpec::elongation, unit::none, Range{-1e3, 1e3}, 1.0,
                 "polyhedron: intermediate over long axis, in (0, 1]");
        t.number("flatness", &ShapeSpec::flatness, unit::none, Range{-1e3, 1e3}, 1.0,
                 "polyhedron: short over intermediate axis, in (0, 1]");
        t.whole("seed", &ShapeSpec::seed, Range{0, 9.2e18}, std::uint64_t{1},
                "polyhedron: seed of the random corners");
        t.text("solid", &ShapeSpec::platonic, "", "`tetrahedron`, `cube`, `octahedron`, `dodecahedron`, `icosahedron`",
               "platonic: which solid (required)", "required for platonic");
        t.number("thickness", &ShapeSpec::thickness, unit::none, Range{-1e3, 1e3}, 0.5,
                 "polygon: the prism's thickness over the polygon's circumscribed diameter, in (0, 1]");
        t.parsed("vertices", readVertices, "", "a non-empty array of points [x, y, z]", "required for vertices",
                 "vertices: the core's points (any length unit: the body is scaled to its size)");
        return t;
    }();
    return t;
}

// The keys each kind reads besides `kind`, and those it needs.
struct KindKeys {
    std::set<std::string> takes, needs;
};

const KindKeys& keysOf(ShapeKind kind)
{
    static const std::map<ShapeKind, KindKeys> keys{
        {ShapeKind::Sphere, {{}, {}}},
        {ShapeKind::Polyhedron, {{"rounding", "corners", "elongation", "flatness", "seed"}, {"corners"}}},
        {ShapeKind::Platonic, {{"rounding", "solid"}, {"solid"}}},
        {ShapeKind::Polygon, {{"rounding", "corners", "thickness"}, {"corners"}}},
        {ShapeKind::Vertices, {{"rounding", "vertices"}, {"vertices"}}}};
    return keys.at(kind);
}

} // namespace


namespace {

struct MaterialEntry : Material {
    const toml::table* shape = nullptr;
};

// The ranges are what the contact laws can take: density from 1 kg/m3 (a particle lighter
// than air does not pour); a Young's modulus from 1 kPa (softer than any gel) to 10 TPa;
// Poisson below 0.5 (incompressible breaks Hertz); free liquid up to half the particle's volume.
const FieldTable<MaterialEntry>& materialTable()
{
    static const FieldTable<MaterialEntry> t = [] {
        FieldTable<MaterialEntry> t("materials", "one material of the particles or walls");
        t.text("name", &MaterialEntry::name, "", "a non-empty name not used by another material",
               "the name the other tables refer to it by").required();
        // required: a default (glass, 2500) would silently give a sinter granule the wrong mass
        t.number("density", &MaterialEntry::density, kKgPerM3, Range{1.0, 30000.0}, 0.0,
                 "particle (not bulk) density").required();
        t.number("youngs_modulus", &MaterialEntry::youngsModulus, kPascal, Range{1e3, 1e13}, 0.0,
                 "Young's modulus").required();
        t.number("poisson_ratio", &MaterialEntry::poissonRatio, unit::none, Range{0.0, 0.499}, 0.25,
                 "Poisson's ratio");
        t.number("liquid_fraction", &MaterialEntry::liquidFraction, unit::none, Range{0.0, 0.5}, 0.0,
                 "free liquid volume over particle volume, over all the material's particles (capillary bridges)");
        t.choice<LiquidSplit>("liquid_split", &MaterialEntry::liquidSplit,
                 {{"surface", LiquidSplit::Surface}, {"mass", LiquidSplit::Mass}}, LiquidSplit::Surface,
                 "how the liquid is shared between sizes: a film of one thickness (as d^2), or as the mass (d^3)");
        t.parsed("shape", [](const toml::node& n, MaterialEntry& m) { return (m.shape = n.as_table()) != nullptr; },
                 "", "a table [materials.shape]", "spheres", "the granules' shape");
        return t;
    }();
    return t;
}

} // namespace

// [[materials]]: each material's name (unique), density, stiffness and liquid.
void readMaterials(const RecipeRoot& root, Recipe& r)
{
    std::vector<const toml::table*> tables;
    tablesOf(*root.materials, tables);
    std::set<std::string> seen;
    for (std::size_t k = 0; k < tables.size(); ++k) {
        const std::string path = fmt::format("materials[{}]", k);
        MaterialEntry m;
        materialTable().applyDefaults(m);
        materialTable().read(tables[k], m, "", path);
        if (seen.count(m.name))
            config::refuseField("", path, "name", quotedText(m.name), "a name not used by another material");
        seen.insert(m.name);
        r.shapes.push_back(readShapeTable(m.shape, path + ".shape"));
        r.materials.push_back(m);
    }
}

std::vector<config::TableDoc> materialDocs()
{
    return {{"[[materials]]", materialTable().docs()},
            {"[materials.shape] (keys by kind: polyhedron takes corners, elongation, flatness and seed; platonic "
             "solid; polygon corners and thickness; vertices vertices; all but sphere rounding)",
             shapeTable().docs()}};
}

} // namespace sinterbed::dem::recipe_detail

namespace sinterbed::dem {

using namespace recipe_detail;

// [materials.shape]: the granules' shape (rounded_solid.hpp); spheres when absent.
ShapeSpec readShapeTable(const toml::table* table, const std::string& path)
{
    ShapeSpec spec;
    recipe_detail::shapeTable().applyDefaults(spec);
    spec.path = path;
    if (!table) return spec;
    const config::GivenKeys given = recipe_detail::shapeTable().read(table, spec, "", path);
    const KindKeys& keys = recipe_detail::keysOf(spec.kind);
    const std::string kind = quotedText(shapeKindName(spec.kind));
    std::string takes;
    for (const std::string& key : keys.takes) takes += (takes.empty() ? "" : ", ") + key;
    for (const std::string& key : given)
        if (key != "kind" && !keys.takes.count(key))
            config::refuseField("", path, key, config::shownValue(*table->get(key)),
                                "not with kind = " + kind + " (it takes " + (takes.empty() ? "none" : takes) + ")");
    for (const std::string& key : keys.needs)
        if (!given.count(key)) config::refuseMissing("", path, key, "required with kind = " + kind);
    (void)makeRoundedSolid(spec); // the hull too: a flat set of points is refused here, before any work
    return spec;
}

std::vector<config::FieldDoc> shapeTableDocs(const std::string& table)
{
    std::vector<config::FieldDoc> docs = recipe_detail::shapeTable().docs();
    for (auto& d : docs) d.table = table;
    return docs;
}

std::string shapeTableToml(const ShapeSpec& spec)
{
    std::string out = fmt::format("kind = \"{}\"\n", shapeKindName(spec.kind));
    if (spec.kind == ShapeKind::Sphere) return out;
    out += fmt::format("rounding = {}\n", spec.rounding);
    switch (spec.kind) {
    case ShapeKind::Polyhedron:
        out += fmt::format("corners = {}\nelongation = {}\nflatness = {}\nseed = {}\n", spec.corners, spec.elongation,
                           spec.flatness, spec.seed);
        break;
    case ShapeKind::Platonic: out += fmt::format("solid = \"{}\"\n", spec.platonic); break;
    case ShapeKind::Polygon: out += fmt::format("corners = {}\nthickness = {}\n", spec.corners, spec.thickness); break;
    case ShapeKind::Vertices: {
        std::string points;
        for (const Vec3& v : spec.points)
            points += fmt::format("{}[{}, {}, {}]", points.empty() ? "" : ", ", v.x(), v.y(), v.z());
        out += "vertices = [" + points + "]\n";
        break;
    }
    case ShapeKind::Sphere: break;
    }
    return out;
}

} // namespace sinterbed::dem
