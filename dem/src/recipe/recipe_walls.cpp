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

// One [[walls]] table; a relative file is taken from BASE (the recipe's folder, when known).
Recipe::MeshWallEntry readMeshWall(Section& s, const Recipe& r, const std::string& path,
                                   const std::filesystem::path& base)
{
    Recipe::MeshWallEntry e;
    e.file = s.text("file", {}, std::nullopt);
    if (e.file.empty()) throw RecipeError(fmt::format("{}.file = \"\": must name an STL file", path));
    const std::string shownFile = quotedText(e.file);
    const std::filesystem::path f(e.file);
    e.resolved = (f.is_absolute() || base.empty() ? f : base / f).string();
    e.material = materialIndex(r, s, "material", r.materials[0].name);
    e.scale = s.number("scale", 1e-9, 1e3, 1.0, "m per STL unit (1e-3 for a file in mm)");
    const std::string sides = s.text("sides", {"both", "normal-side"}, "both");
    e.sides = sides == "both" ? MeshWall::Sides::Both : MeshWall::Sides::NormalSide;
    s.finish();
    loadMesh(e, path, shownFile);
    requireMeshInPot(e, r, path, shownFile);
    return e;
}

} // namespace

void readMeshWalls(Section& top, Recipe& r, const std::string& source)
{
    const toml::array* ws = top.array("walls");
    if (!ws) return;
    const std::filesystem::path sourcePath(source);
    const std::filesystem::path base =
        std::filesystem::is_regular_file(sourcePath) ? sourcePath.parent_path() : std::filesystem::path();
    for (std::size_t k = 0; k < ws->size(); ++k) {
        const std::string path = fmt::format("walls[{}]", k);
        if (!(*ws)[k].as_table()) throw RecipeError(fmt::format("{}: must be a table", path));
        Section s((*ws)[k].as_table(), path);
        r.meshWalls.push_back(readMeshWall(s, r, path, base));
    }
}

} // namespace sinterbed::dem::recipe_detail
