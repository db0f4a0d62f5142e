// The drawn surface of a rounded body against the body: the direction sphere's
// counts and its volume tending to the ball's from below; every vertex of a
// rounded cube's and a random polyhedron's mesh lies on the true surface (at
// the rounding radius from the core, by GJK) with the outward normal it was
// made from; and the mesh's volume tends to the body's exact one from below.
#include "sinterbed/dem/shape/rounded_solid.hpp"
#include "sinterbed/dem/shape/surface_mesh.hpp"

#include <gtest/gtest.h>

using namespace sinterbed::dem;

TEST(SurfaceMesh, IcosphereCountsAndVolume)
{
    double previous = 0;
    for (int s = 0; s <= 3; ++s) {
        const SurfaceMesh m = icosphere(s);
        const std::size_t faces = 20u << (2 * s);
        EXPECT_EQ(m.triangles.size(), faces);
        EXPECT_EQ(m.vertices.size(), faces / 2 + 2); // Euler: V - E + F = 2 with E = 3F/2
        for (const Vec3& v : m.vertices) EXPECT_NEAR(v.norm(), 1.0, 1e-15);
        const double v = enclosedVolume(m);
        EXPECT_GT(v, previous) << s; // outward faces, and finer is closer
        EXPECT_LT(v, 4 * M_PI / 3);
        previous = v;
    }
    EXPECT_GT(previous, 0.98 * 4 * M_PI / 3);
    EXPECT_THROW(icosphere(6), DemError);
}

TEST(SurfaceMesh, VerticesLieOnTheRoundedSurfaceAndTheVolumeConverges)
{
    const ShapeSpec cube = platonicShape("cube", 0.2);
    ShapeSpec poly;
    poly.kind = ShapeKind::Polyhedron;
    poly.corners = 14;
    poly.elongation = 0.7;
    poly.rounding = 0.1;
    for (const ShapeSpec& spec : {cube, poly}) {
        const RoundedSolid s = makeRoundedSolid(spec);
        double previous = 0;
        for (int level : {1, 2, 3}) {
            const SurfaceMesh m = roundedSurface(s.core, s.rounding, level);
            const ConvexCore point{{Vec3::Zero()}};
            for (std::size_t k = 0; k < m.vertices.size(); ++k) {
                Placement at;
                at.position = m.vertices[k];
                const CoreDistance d = coreDistance(s.core, Placement{}, point, at);
                ASSERT_NEAR(d.distance, s.rounding, 1e-12) << k;
                // the point's normal is the direction from the core's nearest point
                EXPECT_LT((d.normal - m.normals[k]).norm(), 1e-6) << k;
            }
            const double v = enclosedVolume(m);
            EXPECT_LT(v, s.volume);
            EXPECT_GT(v, previous);
            previous = v;
        }
        EXPECT_GT(previous, 0.97 * s.volume) << "level 3 within 3 % of the body";
    }
}
