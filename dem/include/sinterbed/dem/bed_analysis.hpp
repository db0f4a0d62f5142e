// Porosity of a poured bed in a cylindrical pot, with the definitions of the
// LIGGGHTS peer benchmark's porosity.py (so the two can be compared):
// * axial profile: solid fraction of the full section in slabs of d/10;
// * bed top: first height above mid-bed where that profile drops below half
//   the core solid fraction (iterated with the core to a fixed point);
// * core: r < R - d and z0 + d < z < z_top - d;
// * radial profile: annuli of d/10 from the wall inwards to 5 d (or to the
//   axis, whichever is nearer), core heights (the whole bed's in a bed less
//   than 2 d deep);
// * a pot at most 2 d wide has no core: porosityCore is NaN.
// Sphere volumes inside a cylinder and slab are exact for spheres wholly
// inside or outside, and Gauss-Legendre integrals of the exact lens area for
// spheres cut by the cylinder. d is the Sauter mean diameter d32 = sum d^3 /
// sum d^2: the bead diameter for one size (the peer's definition), and for a
// size distribution the size of the granules that carry the bed's volume and
// surface rather than the number mean, which the fines make small.
#pragma once
#include "sinterbed/dem/particles.hpp"

#include <vector>

namespace sinterbed::dem {

struct ProfilePoint {
    double position;  ///< m (distance from the wall, or height)
    double porosity;
};

struct BedReport {
    std::size_t particles = 0;
    double meanDiameter = 0;       ///< number mean, m
    double sauterDiameter = 0;     ///< d32 = sum d^3 / sum d^2, m: the analysis's length unit
    double bedHeight = 0;          ///< z_top - z0
    double porosityOverall = 0;    ///< r < R, z0 < z < z_top
    double porosityCore = 0;
    double firstMinimumFromWall = 0; ///< m, first local minimum of the radial porosity
    std::vector<ProfilePoint> radial, axial;
};

/// Volume of a sphere (centre at radial distance rho from the axis, height zc)
/// inside the cylinder r < Rc and the slab z1 < z < z2.
double sphereVolumeInCylinderSlab(double rho, double zc, double r, double Rc, double z1, double z2);

BedReport analyseBed(const ParticleStore& p, double cx, double cy, double R, double z0);

} // namespace sinterbed::dem
