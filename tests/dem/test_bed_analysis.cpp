// The bed analysis (porosities, bed top, profiles) on beds built by hand, so
// that the expected values follow from geometry, not from a pour:
// * a sphere's volume inside a cylinder and a slab: whole, halved by a plane
//   through its centre, and halved (to the wall's curvature) by a wide
//   cylinder through its centre;
// * a body-centred cubic lattice of spheres has the solid fraction
//   pi sqrt(3)/8 (porosity 0.3198) in any region made of whole unit cells;
//   the core of a lattice bed in a cylinder comes within 0.01 of it;
// * fines of negligible volume dropped into the lattice's voids do not change
//   the bed's structure, so they must not move its core porosity. They do
//   halve the number-mean diameter, which is why the core's margins and the
//   profiles' lengths are taken from the Sauter mean d32 = sum d^3 / sum d^2,
//   the size that carries the bed's surface and volume;
// * the radial profile of a narrow pot (D/d = 5) ends at the axis.
#include "sinterbed/dem/bed_analysis.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace sinterbed::dem;

namespace {

void addSphere(ParticleStore& p, double r, const Vec3& x)
{
    const double m = 2500.0 * 4.0 / 3.0 * M_PI * r * r * r;
    p.add(static_cast<std::uint32_t>(p.size()), 0, r, m, 0.4 * m * r * r, x, Vec3::Zero());
}

// Body-centred cubic lattice of spheres of radius a touching their eight
// neighbours (cube side L = 4a/sqrt(3), solid fraction pi sqrt(3)/8), the
// lowest layer on the floor (centres at z = a, a + L/2, a + L, ...), every
// sphere wholly inside the cylinder of radius R about the z axis. Unlike a
// simple cubic lattice, whose layers touch at points, its axial profile
// never drops to zero inside the bed, so the bed top is found as in a real
// bed. With b > 0, a fine of radius b sits half-way between each sphere
// and its neighbour along x in the same layer, the centre of an octahedral
// void (L/2 = 1.15 a from the two nearest spheres, L/sqrt(2) from the four next).
ParticleStore bccBed(double a, double R, int layers, double b)
{
    ParticleStore p;
    const double L = 4 * a / std::sqrt(3.0);
    const int m = static_cast<int>(std::ceil(R / L)) + 1;
    for (int k = 0; k < layers; ++k) {
        const double shift = (k % 2) * 0.5 * L;
        for (int i = -m; i <= m; ++i)
            for (int j = -m; j <= m; ++j) {
                const Vec3 c(L * i + shift, L * j + shift, a + 0.5 * L * k);
                if (std::hypot(c.x(), c.y()) + a <= R) addSphere(p, a, c);
                const Vec3 f = c + Vec3(0.5 * L, 0.0, 0.0);
                if (b > 0 && k + 2 < layers && std::hypot(f.x(), f.y()) + 2 * a <= R) addSphere(p, b, f);
            }
    }
    return p;
}

const double kBccPorosity = 1 - M_PI * std::sqrt(3.0) / 8;

// The profile's annuli (each dr wide, the innermost cut at the axis) weighted
// by their areas: their mean porosity, and the sum of (ro^2 - ri^2), which is
// R^2 where they tile the whole section.
struct AnnuliMean {
    double porosity, area;
};
AnnuliMean annuliMean(const BedReport& rep, double R, double dr)
{
    double sum = 0, area = 0;
    for (const auto& q : rep.radial) {
        const double ro = R - (q.position - 0.5 * dr), ri = std::max(0.0, R - (q.position + 0.5 * dr));
        sum += q.porosity * (ro * ro - ri * ri);
        area += ro * ro - ri * ri;
    }
    return {sum / area, area};
}

// Solid volume of the bed's spheres inside the cylinder of radius Rc about the
// z axis between the heights z1 and z2.
double solidInCylinderSlab(const ParticleStore& bed, double Rc, double z1, double z2)
{
    double v = 0;
    for (std::size_t i = 0; i < bed.size(); ++i)
        v += sphereVolumeInCylinderSlab(std::hypot(bed.x[i].x(), bed.x[i].y()), bed.x[i].z(), bed.radius[i], Rc, z1,
                                        z2);
    return v;
}

} // namespace

TEST(BedAnalysis, SphereVolumeInCylinderSlabIsExactForWholeAndHalvedSpheres)
{
    const double r = 1e-3, V = 4.0 / 3.0 * M_PI * r * r * r;
    EXPECT_NEAR(sphereVolumeInCylinderSlab(0.0, 0.0, r, 0.01, -0.01, 0.01), V, 1e-12 * V);
    EXPECT_NEAR(sphereVolumeInCylinderSlab(0.002, 0.0, r, 0.01, 0.0, 0.01), 0.5 * V, 1e-12 * V);
    EXPECT_EQ(sphereVolumeInCylinderSlab(0.0, 0.0, r, 0.01, 0.002, 0.01), 0.0);
    EXPECT_EQ(sphereVolumeInCylinderSlab(0.0115, 0.0, r, 0.01, -0.01, 0.01), 0.0);
    // Centre on a cylinder of radius 1 m: the inside part is half the sphere
    // less a sliver of relative size ~ r / R.
    EXPECT_NEAR(sphereVolumeInCylinderSlab(1.0, 0.0, r, 1.0, -0.01, 0.01), 0.5 * V, 2e-3 * V);
}

TEST(BedAnalysis, BodyCentredCubicLatticeHasItsCorePorosity)
{
    const double a = 2e-3, R = 0.04, L = 4 * a / std::sqrt(3.0);
    const int layers = 24;
    const BedReport rep = analyseBed(bccBed(a, R, layers, 0.0), 0.0, 0.0, R, 0.0);
    EXPECT_NEAR(rep.porosityCore, kBccPorosity, 0.01);
    // The top lies inside the last layer, between its centres and its top.
    const double zLast = a + 0.5 * L * (layers - 1);
    EXPECT_GT(rep.bedHeight, zLast);
    EXPECT_LT(rep.bedHeight, zLast + a);
    EXPECT_NEAR(rep.sauterDiameter, 2 * a, 1e-12 * a);
    EXPECT_NEAR(rep.meanDiameter, 2 * a, 1e-12 * a);
}

TEST(BedAnalysis, FinesOfNegligibleVolumeDoNotMoveTheCorePorosity)
{
    const double a = 2e-3, R = 0.04, b = 0.05 * a;
    const ParticleStore plain = bccBed(a, R, 24, 0.0), filled = bccBed(a, R, 24, b);
    ASSERT_GT(filled.size(), plain.size() + plain.size() / 2); // the fines are most of the count
    double s2 = 0, s3 = 0, sd = 0;
    for (double r : filled.radius) {
        s2 += 4 * r * r;
        s3 += 8 * r * r * r;
        sd += 2 * r;
    }
    const BedReport p = analyseBed(plain, 0.0, 0.0, R, 0.0), f = analyseBed(filled, 0.0, 0.0, R, 0.0);
    EXPECT_NEAR(f.meanDiameter, sd / filled.size(), 1e-12);
    EXPECT_NEAR(f.sauterDiameter, s3 / s2, 1e-12);
    EXPECT_LT(f.meanDiameter, 0.6 * (2 * a)); // the count is the fines'
    EXPECT_GT(f.sauterDiameter, 0.99 * (2 * a)); // the surface is the lattice's
    // The fines add 1.25e-4 of a lattice sphere's volume per sphere, about
    // 1e-4 of the solid fraction; d32 moves by 0.2 %, and the margins with it.
    EXPECT_NEAR(f.porosityCore, p.porosityCore, 1e-3);
    EXPECT_NEAR(f.porosityCore, kBccPorosity, 0.01);
    EXPECT_NEAR(f.porosityOverall, p.porosityOverall, 1e-3);
    EXPECT_NEAR(f.bedHeight, p.bedHeight, 0.05 * a);
    // The radial profile spans the same distance from the wall (5 d32).
    ASSERT_FALSE(f.radial.empty());
    EXPECT_NEAR(f.radial.back().position, 4.95 * f.sauterDiameter, 1e-9);
    EXPECT_NEAR(p.radial.back().position, 4.95 * 2 * a, 1e-9);
}

TEST(BedAnalysis, RadialProfileOfANarrowPotEndsAtTheAxis)
{
    const double a = 3e-3, R = 5 * a; // D/d = 5: 5 d reaches past the axis
    const ParticleStore bed = bccBed(a, R, 16, 0.0);
    const BedReport rep = analyseBed(bed, 0.0, 0.0, R, 0.0);
    ASSERT_FALSE(rep.radial.empty());
    for (const auto& q : rep.radial) {
        EXPECT_LT(q.position, R);
        EXPECT_GE(q.porosity, 0.0);
        EXPECT_LE(q.porosity, 1.0);
    }
    EXPECT_GT(rep.radial.back().position, R - 2 * a / 10);
    // The annuli tile the core heights' whole section: their area-weighted
    // porosity is that of the full cylinder over those heights.
    const AnnuliMean m = annuliMean(rep, R, 2 * a / 10);
    EXPECT_NEAR(m.area, R * R, 1e-9 * R * R);
    const double z1 = 2 * a, z2 = rep.bedHeight - 2 * a;
    EXPECT_NEAR(m.porosity, 1 - solidInCylinderSlab(bed, R, z1, z2) / (M_PI * R * R * (z2 - z1)), 1e-9);
}

TEST(BedAnalysis, PotTooNarrowForACoreReportsNoCorePorosity)
{
    const double a = 3e-3, R = 1.9 * a; // one column of spheres; the core margin d exceeds R
    ParticleStore p;
    for (int k = 0; k < 10; ++k) addSphere(p, a, Vec3(0, 0, a + 2 * a * k));
    const BedReport rep = analyseBed(p, 0.0, 0.0, R, 0.0);
    EXPECT_TRUE(std::isnan(rep.porosityCore));
    EXPECT_GT(rep.porosityOverall, 0.0);
    EXPECT_LT(rep.porosityOverall, 1.0);
}

TEST(BedAnalysis, RadialProfileOfABedTooShallowForACoreSpansTheWholeBed)
{
    const double a = 2e-3, R = 0.02;
    const ParticleStore bed = bccBed(a, R, 1, 0.0); // one layer, less than 2 d deep
    const BedReport rep = analyseBed(bed, 0.0, 0.0, R, 0.0);
    ASSERT_FALSE(rep.radial.empty());
    for (const auto& q : rep.radial) {
        EXPECT_GE(q.porosity, 0.0);
        EXPECT_LE(q.porosity, 1.0);
    }
    // Over the wall's 5 d: the solid of the whole bed's height inside that annulus.
    const double dr = 2 * a / 10, rIn = R - rep.radial.size() * dr, H = rep.bedHeight;
    const double solid = solidInCylinderSlab(bed, R, 0.0, H) - solidInCylinderSlab(bed, rIn, 0.0, H);
    EXPECT_NEAR(annuliMean(rep, R, dr).porosity, 1 - solid / (M_PI * (R * R - rIn * rIn) * H), 1e-9);
}
