// [[walls]]: STL meshes besides the pot's grid, cylinder and lid.
#include "recipe_readers.hpp"

#include <fmt/core.h>
#include <toml++/toml.h>

#include <filesystem>
#include <memory>

namespace sinterbed::dem::recipe_detail {
namespace {

// The mesh of entry PATH, read at its scale.
void loadMesh(Recipe::MeshWallEntry& e, const std::string& path, const std::string& shownFile)
{
    try {
        e.mesh = std::make_shared<const StlMesh>(readStl(e.resolved, e.scale));
    } catch (const DemError& err) {
        // The reader names the path it opened: shown escaped and cut, as the value is.
        std::string why = err.what();
        const std::string shownPath = messageText(e.resolved);
        for (auto at = why.find(e.resolved); at != std::string::npos; at = why.find(e.resolved, at + shownPath.size()))
            why.replace(at, e.resolved.size(), shownPath);
        throw RecipeError(fmt::format("{}.file = {}: {}", path, shownFile, why));
    }
}

// A file in mm read as metres (or the reverse) lies far outside the pot: say so.
void requireMeshInPot(const Recipe::MeshWallEntry& e, const Recipe& r, const std::string& path,
                      const std::string& shownFile)
{
    const double R = 0.5 * r.potDiameter;
    if (anyFacetMeetsBox(e.mesh->facets, Vec3(-R, -R, 0.0), Vec3(R, R, r.potHeight))) return;
    Vec3 lo, hi;
    facetBox(e.mesh->facets, lo, hi);
    throw RecipeError(fmt::format(
        "{}.file = {}: no facet lies inside the pot (x, y in [{:g}, {:g}] m, z in [0, {:g}] m); the "
        "mesh spans [{:.4g}, {:.4g}, {:.4g}] to [{:.4g}, {:.4g}, {:.4g}] m at {}.scale = {:g} (1e-3 for a file in mm)",
        path, shownFile, -R, R, r.potHeight, lo.x(), lo.y(), lo.z(), hi.x(), hi.y(), hi.z(), path, e.scale));
}

struct WallFields {
    std::string file, material;
    double scale = 1.0;
    MeshWall::Sides sides = MeshWall::Sides::Both;
};

const FieldTable<WallFields>& wallTable()
{
    static const FieldTable<WallFields> t = [] {
        FieldTable<WallFields> t("walls", "one wall from an STL file, besides the pot's grid, cylinder and lid");
        t.text("file", &WallFields::file, "", "a non-empty path of an STL file (ASCII or binary)",
               "the mesh; a relative path is taken from the recipe's folder").required();
        t.text("material", &WallFields::material, "", "a name of [[materials]]", "the wall's material",
               "the first material");
        t.number("scale", &WallFields::scale, Unit{"m per STL unit", 1.0}, Range{1e-9, 1e3}, 1.0,
                 "metres per STL unit (1e-3 for a file in mm)");
        t.choice("sides", &WallFields::sides,
                 {{"both", MeshWall::Sides::Both}, {"normal-side", MeshWall::Sides::NormalSide}},
                 MeshWall::Sides::Both, "which sides of the facets push particles away");
        return t;
    }();
    return t;
}

// One [[walls]] table; a relative file is taken from BASE (the recipe's folder, when known).
Recipe::MeshWallEntry readMeshWall(const toml::table* table, const Recipe& r, const std::string& path,
                                   const std::filesystem::path& base)
{
    WallFields w;
    wallTable().applyDefaults(w);
    wallTable().read(table, w, "", path);
    Recipe::MeshWallEntry e;
    e.file = w.file;
    const std::string shownFile = quotedText(e.file);
    const std::filesystem::path f(e.file);
    e.resolved = (f.is_absolute() || base.empty() ? f : base / f).string();
    e.material = materialIndex(r, w.material, path, "material");
    e.scale = w.scale;
    e.sides = w.sides;
    loadMesh(e, path, shownFile);
    requireMeshInPot(e, r, path, shownFile);
    return e;
}

} // namespace

void readMeshWalls(const RecipeRoot& root, Recipe& r, const std::string& source)
{
    if (!root.walls) return;
    std::vector<const toml::table*> tables;
    tablesOf(*root.walls, tables);
    const std::filesystem::path sourcePath(source);
    const std::filesystem::path base =
        std::filesystem::is_regular_file(sourcePath) ? sourcePath.parent_path() : std::filesystem::path();
    for (std::size_t k = 0; k < tables.size(); ++k)
        r.meshWalls.push_back(readMeshWall(tables[k], r, fmt::format("walls[{}]", k), base));
}

std::vector<config::TableDoc> meshWallDocs() { return {{"[[walls]]", wallTable().docs()}}; }

} // namespace sinterbed::dem::recipe_detail
