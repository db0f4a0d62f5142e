// O-grid blockMesh dictionary of the pot: per axial segment (plenum, bed,
// freeboard) a central square block and four curved outer blocks, so that
// mesh faces lie exactly on the grid and on the bed top.
#include "block_mesh_dict.hpp"
#include "foam_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace sinterbed::foamcase::detail {

namespace {

// Radial extent of an outer block of the O-grid, averaged between its
// mid-line and its corners: with grading the mean radial cell size stays cellSize.
double radialExtent(double R, double s) { return R - s * (1 + std::sqrt(2.0)) / 2; }

int intCellsAlong(double length, double size) { return int(cellsAlong(length, size)); }

}  // namespace

double cellsAlong(double length, double size) { return std::max(2.0, std::round(length / size)); }

double meshCellCount(const PotGeometry& pot, const MeshSpec& mesh)
{
    const double R = 0.5 * pot.diameter;
    const double s = mesh.innerSquare * R;
    const double dz = mesh.axialCellSize > 0 ? mesh.axialCellSize : mesh.cellSize;
    const double nSquare = cellsAlong(2 * s, mesh.cellSize);
    const double nRadial = cellsAlong(radialExtent(R, s), mesh.cellSize);
    const std::vector<double> z = segmentLevels(pot);
    double layers = 0;
    for (size_t k = 0; k + 1 < z.size(); ++k) layers += cellsAlong(z[k + 1] - z[k], dz);
    return (nSquare * nSquare + 4 * nRadial * nSquare) * layers;
}

std::vector<double> segmentLevels(const PotGeometry& pot)
{
    std::vector<double> z;
    if (pot.plenum > 0) z.push_back(-pot.plenum);
    z.push_back(0.0);
    z.push_back(pot.bedHeight);
    if (pot.freeboard > 0) z.push_back(pot.bedHeight + pot.freeboard);
    return z;
}

namespace {

// The O-grid's layout: 8 vertices per level (inner square 0-3, outer circle 4-7), one level
// per segment end.
struct OGrid {
    double s = 0;   // half-width of the inner square
    double Rw = 0;  // radius of the wall's vertices
    double dz = 0;  // axial cell size
    int nSquare = 0, nRadial = 0;
    std::vector<double> z;
    double cornerAngle[4] = {};
};

const double pi = std::acos(-1.0);

OGrid oGrid(const PotGeometry& pot, const MeshSpec& mesh)
{
    OGrid g;
    const double R = 0.5 * pot.diameter;
    g.s = mesh.innerSquare * R;
    g.dz = mesh.axialCellSize > 0 ? mesh.axialCellSize : mesh.cellSize;
    g.nSquare = intCellsAlong(2 * g.s, mesh.cellSize);
    g.nRadial = intCellsAlong(radialExtent(R, g.s), mesh.cellSize);
    g.z = segmentLevels(pot);
    // blockMesh's wall is a polygon through the points on the arcs: with the
    // points on radius R the cross-section would lose area (1.6 % with 48
    // wall faces) and a given solid volume would read as a denser bed. The
    // points sit on the radius whose N-gon has the pot's true area pi R^2.
    const int nWall = 4 * g.nSquare;
    g.Rw = R * std::sqrt(2 * pi / (nWall * std::sin(2 * pi / nWall)));
    const double corners[4] = {1.25 * pi, 1.75 * pi, 0.25 * pi, 0.75 * pi};
    std::copy(corners, corners + 4, g.cornerAngle);
    return g;
}

std::string vertices(const OGrid& g)
{
    const double sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1};
    std::string out = "vertices\n(\n";
    for (size_t k = 0; k < g.z.size(); ++k) {
        for (int i = 0; i < 4; ++i)
            out += fmt::format("    ({} {} {})\n", num(sx[i] * g.s), num(sy[i] * g.s), num(g.z[k]));
        for (int i = 0; i < 4; ++i)
            out += fmt::format("    ({} {} {})\n", num(g.Rw * std::cos(g.cornerAngle[i])),
                               num(g.Rw * std::sin(g.cornerAngle[i])), num(g.z[k]));
    }
    return out + ");\n";
}

std::string blocks(const OGrid& g, double wallGrading)
{
    std::string out = "blocks\n(\n";
    for (size_t k = 0; k + 1 < g.z.size(); ++k) {
        const int b = 8 * int(k), t = b + 8;
        const int nz = intCellsAlong(g.z[k + 1] - g.z[k], g.dz);
        out += fmt::format("    hex ({} {} {} {} {} {} {} {}) ({} {} {}) simpleGrading (1 1 1)\n",
                           b, b + 1, b + 2, b + 3, t, t + 1, t + 2, t + 3, g.nSquare, g.nSquare, nz);
        for (int j = 0; j < 4; ++j) {
            const int jn = (j + 1) % 4;
            // Direction 1 runs from the inner square to the wall; wallGrading is
            // the ratio of the wall cell's radial size to the inner one's.
            out += fmt::format(
                "    hex ({} {} {} {} {} {} {} {}) ({} {} {}) simpleGrading ({} 1 1)\n",
                b + j, b + 4 + j, b + 4 + jn, b + jn, t + j, t + 4 + j, t + 4 + jn, t + jn,
                g.nRadial, g.nSquare, nz, num(wallGrading));
        }
    }
    return out + ");\n";
}

std::string edges(const OGrid& g)
{
    std::string out = "edges\n(\n";
    for (size_t k = 0; k < g.z.size(); ++k) {
        const int b = 8 * int(k);
        for (int j = 0; j < 4; ++j) {
            const double mid = g.cornerAngle[j] + 0.25 * pi;
            out += fmt::format("    arc {} {} ({} {} {})\n", b + 4 + j, b + 4 + (j + 1) % 4,
                               num(g.Rw * std::cos(mid)), num(g.Rw * std::sin(mid)), num(g.z[k]));
        }
    }
    return out + ");\n";
}

// The faces of the square and the four outer blocks at LEVEL, facing up for the top patch
// and down (reversed) for the outlet.
std::string capFaces(int level, bool top)
{
    const int b = 8 * level;
    std::string f;
    auto quad = [&](int a, int bb, int c, int d) {
        f += top ? fmt::format("            ({} {} {} {})\n", a, bb, c, d)
                 : fmt::format("            ({} {} {} {})\n", d, c, bb, a);
    };
    quad(b, b + 1, b + 2, b + 3);
    for (int j = 0; j < 4; ++j) {
        const int jn = (j + 1) % 4;
        quad(b + j, b + 4 + j, b + 4 + jn, b + jn);
    }
    return f;
}

std::string boundary(const OGrid& g)
{
    std::string out = "boundary\n(\n";
    out += "    top\n    {\n        type patch;\n        faces\n        (\n" +
           capFaces(int(g.z.size()) - 1, true) + "        );\n    }\n";
    out += "    outlet\n    {\n        type patch;\n        faces\n        (\n" + capFaces(0, false) +
           "        );\n    }\n";
    out += "    wall\n    {\n        type wall;\n        faces\n        (\n";
    for (size_t k = 0; k + 1 < g.z.size(); ++k) {
        const int b = 8 * int(k), t = b + 8;
        for (int j = 0; j < 4; ++j) {
            const int jn = (j + 1) % 4;
            out += fmt::format("            ({} {} {} {})\n", b + 4 + j, b + 4 + jn, t + 4 + jn, t + 4 + j);
        }
    }
    return out + "        );\n    }\n);\n";
}

}  // namespace

std::string blockMeshDict(const PotGeometry& pot, const MeshSpec& mesh)
{
    const OGrid g = oGrid(pot, mesh);
    std::string out = foamHeader("dictionary", "blockMeshDict", "system");
    out += "convertToMeters 1;\n\n// 8 vertices per level: inner square 0-3, outer circle 4-7\n";
    out += vertices(g) + "\n" + blocks(g, mesh.wallGrading) + "\n" + edges(g) + "\n" + boundary(g);
    out += "\nmergePatchPairs\n(\n);\n";
    return out;
}

}  // namespace sinterbed::foamcase::detail
