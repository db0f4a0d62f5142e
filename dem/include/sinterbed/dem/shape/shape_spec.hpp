// What a material's granules look like: the `[shape]` table of a material. Every
// body is a convex core swept by a sphere (a rounded solid); the core is a point
// (a sphere), a seeded random polyhedron, a Platonic solid, a prism of a regular
// polygon, or a hull of given points. The size drawn from the sieve table is the
// body's equal-volume diameter, so a sieve class keeps its mass (see
// rounded_solid.hpp).
#pragma once
#include "sinterbed/dem/types.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace sinterbed::dem {

enum class ShapeKind { Sphere, Polyhedron, Platonic, Polygon, Vertices };

struct ShapeSpec {
    ShapeKind kind = ShapeKind::Sphere;
    /// polyhedron: corners of the random hull (all extreme); polygon: corners of the polygon
    int corners = 0;
    /// polyhedron: intermediate over long axis, and short over intermediate (Zingg's I/L and
    /// S/I), each in (0, 1]; 1 and 1 draw the corners on a sphere
    double elongation = 1.0;
    double flatness = 1.0;
    /// polygon: the prism's thickness over the polygon's circumscribed diameter, in (0, 1]
    double thickness = 0.5;
    /// platonic: tetrahedron, cube, octahedron, dodecahedron or icosahedron
    std::string platonic;
    /// vertices: the core's points (any length unit: the body is scaled to its size)
    std::vector<Vec3> points;
    /// The rounding radius over the body's equal-volume radius, in (0, 1) (1 would leave no
    /// core: a sphere). Spheres ignore it.
    double rounding = 0.2;
    /// Seed of the polyhedron's random corners.
    std::uint64_t seed = 1;
    /// The recipe path of the table, for error messages ("materials[0].shape").
    std::string path = "shape";
};

/// A Platonic solid (tetrahedron, cube, octahedron, dodecahedron, icosahedron) of `rounding`.
inline ShapeSpec platonicShape(const std::string& solid, double rounding)
{
    ShapeSpec s;
    s.kind = ShapeKind::Platonic;
    s.platonic = solid;
    s.rounding = rounding;
    return s;
}

/// The names of the kinds as a recipe writes them.
const char* shapeKindName(ShapeKind kind);

/// Parse a kind name; throws RecipeError naming `path`.kind, the value and the allowed names.
ShapeKind parseShapeKind(const std::string& name, const std::string& path);

/// Check every field that the kind uses; throws RecipeError naming the field, its value and what
/// is allowed.
void validateShapeSpec(const ShapeSpec& spec);

/// The core's points of a shape, in an arbitrary length unit, before the hull is taken
/// (validateShapeSpec first). Random polyhedra are deterministic in their seed.
std::vector<Vec3> shapeCorePoints(const ShapeSpec& spec);

} // namespace sinterbed::dem
