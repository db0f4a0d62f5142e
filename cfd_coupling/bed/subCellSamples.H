/*---------------------------------------------------------------------------*\
Description
    A function of position sampled over a mesh cell, for a prescribed bed
    whose porosity varies inside a cell: the cell is cut into tetrahedra
    (cell centre, face centre, two face points), each sampled by the Keast
    degree-2 rule, optionally after splitting each tetrahedron into 8
    children `levels` times. groupedQuantiles reduces the samples to the
    equal-weight groups whose parallel streams carry the cell's drag.

\*---------------------------------------------------------------------------*/
#ifndef sinterbed_subCellSamples_H
#define sinterbed_subCellSamples_H

#include "fvMesh.H"

#include <algorithm>
#include <utility>
#include <vector>

namespace Foam
{
namespace sinterbed
{

//- Keast degree-2 rule on a tetrahedron, recursively split into 8 children
//  `levels` times: (weight, value) samples appended to `out`.
template<class Function>
void tetSamples
(
    const point q[4], int levels, const Function& f,
    std::vector<std::pair<scalar, scalar>>& out
)
{
    if (levels > 0)
    {
        // Edge midpoints; 4 corner tets and 4 from the inner octahedron.
        const point m01 = 0.5*(q[0] + q[1]), m02 = 0.5*(q[0] + q[2]), m03 = 0.5*(q[0] + q[3]);
        const point m12 = 0.5*(q[1] + q[2]), m13 = 0.5*(q[1] + q[3]), m23 = 0.5*(q[2] + q[3]);
        const point children[8][4] =
        {
            {q[0], m01, m02, m03}, {m01, q[1], m12, m13}, {m02, m12, q[2], m23}, {m03, m13, m23, q[3]},
            {m01, m02, m03, m13}, {m01, m02, m12, m13}, {m02, m03, m13, m23}, {m02, m12, m13, m23}
        };
        for (const auto& c : children) tetSamples(c, levels - 1, f, out);
        return;
    }
    const scalar a = 0.5854101966249685, b = 0.1381966011250105;
    const scalar v = mag(((q[1] - q[0]) ^ (q[2] - q[0])) & (q[3] - q[0]))/6.0;
    for (int k = 0; k < 4; ++k)
    {
        point x = Zero;
        for (int j = 0; j < 4; ++j) x += (j == k ? a : b)*q[j];
        out.emplace_back(0.25*v, f(x));
    }
}

//- Samples of a function of position over a cell: (weight, value), weights
//  summing to 1.
template<class Function>
std::vector<std::pair<scalar, scalar>>
cellSamples(const fvMesh& mesh, label celli, const Function& f, int levels)
{
    const point& cc = mesh.cellCentres()[celli];
    const pointField& pts = mesh.points();
    std::vector<std::pair<scalar, scalar>> samples;
    for (const label facei : mesh.cells()[celli])
    {
        const face& fc = mesh.faces()[facei];
        const point& fCentre = mesh.faceCentres()[facei];
        forAll(fc, i)
        {
            const point q[4] = {cc, fCentre, pts[fc[i]], pts[fc.nextLabel(i)]};
            tetSamples(q, levels, f, samples);
        }
    }
    scalar sumV = 0;
    for (const auto& s : samples) sumV += s.first;
    for (auto& s : samples) s.first /= sumV;
    return samples;
}

//- The sampled distribution reduced to nGroups equal-weight groups (each
//  the weighted mean of its share of the sorted samples).
inline scalarList groupedQuantiles(std::vector<std::pair<scalar, scalar>> samples, int nGroups)
{
    std::sort(samples.begin(), samples.end(),
              [](const auto& x, const auto& y) { return x.second < y.second; });
    scalarList groups(nGroups, 0.0);
    scalar cum = 0;
    for (const auto& [w, v] : samples)
    {
        // Split the sample's weight over the groups its interval overlaps.
        scalar lo = cum, hi = cum + w;
        for (int g = int(lo*nGroups); g < nGroups && g <= int(hi*nGroups); ++g)
        {
            const scalar gl = scalar(g)/nGroups, gh = scalar(g + 1)/nGroups;
            const scalar overlap = max(0.0, min(hi, gh) - max(lo, gl));
            groups[g] += overlap*nGroups*v;
        }
        cum = hi;
    }
    return groups;
}

} // namespace sinterbed
} // namespace Foam

#endif
