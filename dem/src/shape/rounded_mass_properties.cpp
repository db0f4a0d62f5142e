// The rounded solid's volume, first and second moments, piece by piece (the
// pieces meet only on their boundaries, so their integrals add):
// - the core, as tetrahedra from a point inside it;
// - over each face triangle, the prism of height r along its outward normal (three
//   tetrahedra);
// - along each edge, the cylinder wedge of radius r between its two faces' normals;
// - at each corner, the ball sector of radius r over the corner's normal cone (the
//   spherical polygon of its faces' normals).
// A tetrahedron's moments are closed forms of its corners; a wedge's follow from its
// cross-section's in polar coordinates; a sector's volume and first moment need the
// cone's solid angle (Van Oosterom & Strackee 1983) and the integral of the unit
// vector over it, which the divergence theorem turns into a sum over the cone's sides.
// The sectors' own second moments are not needed one by one: the normal cones of a
// convex polytope tile the sphere, so about their corners they add up to one ball's,
// 4 pi r^5 / 15 I.
#include "sinterbed/dem/shape/rounded_solid.hpp"

#include <cmath>
#include <map>
#include <utility>

namespace sinterbed::dem {

namespace {
using Mat3 = Eigen::Matrix3d;

struct Moments {
    double v = 0;            // volume
    Vec3 m1 = Vec3::Zero();  // integral of x
    Mat3 m2 = Mat3::Zero();  // integral of x x^T

    // the tetrahedron a b c d, with its signed volume, or its absolute one
    void addTetrahedron(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, bool absolute)
    {
        double vol = (b - a).dot((c - a).cross(d - a)) / 6.0;
        if (absolute) vol = std::abs(vol);
        const Vec3 s = a + b + c + d;
        v += vol;
        m1 += vol * s / 4.0;
        m2 += vol / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + d * d.transpose() +
                            s * s.transpose());
    }
};

// The angle between two unit vectors, accurate at 0 and pi.
double angleBetween(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

struct EdgeFaces {
    int first = -1, second = -1; // the triangles on either side
};

// Each triangle's outward unit normal and area.
struct FaceGeometry {
    std::vector<Vec3> normal;
    std::vector<double> area;
};

FaceGeometry faceGeometry(const HullMesh& core)
{
    const auto& P = core.vertices;
    const auto& T = core.triangles;
    FaceGeometry g;
    g.normal.resize(T.size());
    g.area.resize(T.size());
    for (std::size_t t = 0; t < T.size(); ++t) {
        const Vec3 c = (P[T[t][1]] - P[T[t][0]]).cross(P[T[t][2]] - P[T[t][0]]);
        g.area[t] = 0.5 * c.norm();
        g.normal[t] = c.normalized();
    }
    return g;
}

// The core, as tetrahedra from its vertices' mean, and the prism over each face; returns the
// core's surface.
double addCoreAndFacePrisms(Moments& m, const HullMesh& core, const FaceGeometry& faces, double r)
{
    const auto& P = core.vertices;
    const auto& T = core.triangles;
    Vec3 inside = Vec3::Zero();
    for (const Vec3& p : P) inside += p;
    inside /= static_cast<double>(P.size());
    double faceArea = 0;
    for (std::size_t t = 0; t < T.size(); ++t) {
        const Vec3 &a = P[T[t][0]], &b = P[T[t][1]], &c = P[T[t][2]];
        m.addTetrahedron(inside, a, b, c, false);
        faceArea += faces.area[t];
        if (r > 0.0) {
            const Vec3 h = r * faces.normal[t];
            m.addTetrahedron(a, b, c, a + h, true);
            m.addTetrahedron(b, c, a + h, b + h, true);
            m.addTetrahedron(c, a + h, b + h, c + h, true);
        }
    }
    return faceArea;
}

// Each undirected edge with its two triangles.
std::map<std::pair<int, int>, EdgeFaces> edgesOf(const HullMesh& core)
{
    const auto& T = core.triangles;
    std::map<std::pair<int, int>, EdgeFaces> edges;
    for (std::size_t t = 0; t < T.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const int i = T[t][k], j = T[t][(k + 1) % 3];
            EdgeFaces& e = edges[{std::min(i, j), std::max(i, j)}];
            (e.first < 0 ? e.first : e.second) = static_cast<int>(t);
        }
    return edges;
}

// The cylinder wedge of radius r along each edge, between its faces' normals; returns the sum
// over the edges of L phi (the mean width's term of the surface).
double addEdgeWedges(Moments& m, const HullMesh& core, const FaceGeometry& faces, double r)
{
    const auto& P = core.vertices;
    double meanWidthTerm = 0;
    for (const auto& [ij, sides] : edgesOf(core)) {
        if (sides.second < 0) throw DemError("roundedMassProperties: the core's mesh is not closed");
        const Vec3 a = P[ij.first];
        const Vec3 d = P[ij.second] - a;
        const double L = d.norm();
        const Vec3 e = d / L;
        const Vec3 p = faces.normal[sides.first];
        const Vec3 n2 = faces.normal[sides.second];
        const double phi = angleBetween(p, n2);
        meanWidthTerm += L * phi;
        if (!(r > 0.0) || phi < 1e-14) continue; // coplanar triangles: no wedge
        const Vec3 q = (n2 - n2.dot(p) * p).normalized();
        const double A = 0.5 * phi * r * r;
        const Vec3 y1 = r * r * r / 3.0 * (std::sin(phi) * p + (1.0 - std::cos(phi)) * q);
        const double s2 = std::sin(2.0 * phi), sp = std::sin(phi);
        const Mat3 y2 = std::pow(r, 4) / 4.0 *
                        ((0.5 * phi + 0.25 * s2) * p * p.transpose() + (0.5 * phi - 0.25 * s2) * q * q.transpose() +
                         0.5 * sp * sp * (p * q.transpose() + q * p.transpose()));
        const Vec3 g = L * a + 0.5 * L * L * e; // integral of a + s e over the edge
        m.v += L * A;
        m.m1 += A * g + L * y1;
        m.m2 += A * (L * a * a.transpose() + 0.5 * L * L * (a * e.transpose() + e * a.transpose()) +
                     L * L * L / 3.0 * e * e.transpose()) +
                g * y1.transpose() + y1 * g.transpose() + L * y2;
    }
    return meanWidthTerm;
}

// The normal cone of corner V: the normals of the faces around it, in turn. AROUND maps each
// next vertex b to the triangle v b c.
std::vector<Vec3> normalCone(const HullMesh& core, const FaceGeometry& faces, const std::map<int, int>& around,
                             std::size_t v)
{
    const auto& T = core.triangles;
    std::vector<Vec3> cone;
    int t = around.begin()->second;
    for (std::size_t guard = 0; guard <= around.size(); ++guard) {
        cone.push_back(faces.normal[t]);
        int k = 0;
        while (T[t][k] != static_cast<int>(v)) ++k;
        const int c = T[t][(k + 2) % 3]; // the next triangle around v starts at v c
        t = around.at(c);
        if (t == around.begin()->second) break;
    }
    return cone;
}

// The ball sector of radius r at corner X over its normal cone: its volume and first moment
// from the cone's solid angle and the integral of the unit vector over it.
void addCornerSector(Moments& m, const Vec3& x, const std::vector<Vec3>& cone, double r)
{
    Vec3 mid = Vec3::Zero();
    for (const Vec3& n : cone) mid += n;
    double omega = 0;
    Vec3 unitIntegral = Vec3::Zero();
    const std::size_t nc = cone.size();
    for (std::size_t k = 0; k < nc; ++k) {
        const Vec3 &nk = cone[k], &nl = cone[(k + 1) % nc];
        if (k >= 1 && k + 1 < nc) {
            const Vec3& n0 = cone[0];
            omega += 2.0 * std::atan2(std::abs(n0.dot(nk.cross(nl))), 1.0 + n0.dot(nk) + nk.dot(nl) + nl.dot(n0));
        }
        const Vec3 side = nk.cross(nl);
        const double sn = side.norm();
        if (sn < 1e-15) continue;
        Vec3 inward = side / sn;
        if (inward.dot(mid) < 0.0) inward = -inward;
        unitIntegral += 0.5 * angleBetween(nk, nl) * inward;
    }
    const double vol = r * r * r / 3.0 * omega;
    const Vec3 y1 = std::pow(r, 4) / 4.0 * unitIntegral;
    m.v += vol;
    m.m1 += vol * x + y1;
    m.m2 += vol * x * x.transpose() + x * y1.transpose() + y1 * x.transpose();
}

// Every corner's sector, and their second moments about their corners, which add up to one
// ball's.
void addCornerSectors(Moments& m, const HullMesh& core, const FaceGeometry& faces, double r)
{
    const auto& P = core.vertices;
    const auto& T = core.triangles;
    std::vector<std::map<int, int>> around(P.size()); // vertex -> (next vertex b -> triangle v b c)
    for (std::size_t t = 0; t < T.size(); ++t)
        for (int k = 0; k < 3; ++k) around[T[t][k]][T[t][(k + 1) % 3]] = static_cast<int>(t);
    for (std::size_t v = 0; v < P.size(); ++v) {
        if (around[v].empty()) continue;
        addCornerSector(m, P[v], normalCone(core, faces, around[v], v), r);
    }
    m.m2 += 4.0 * M_PI * std::pow(r, 5) / 15.0 * Mat3::Identity();
}
} // namespace

RoundedMassProperties roundedMassProperties(const HullMesh& core, double r)
{
    const FaceGeometry faces = faceGeometry(core);
    Moments m;
    const double faceArea = addCoreAndFacePrisms(m, core, faces, r);
    const double meanWidthTerm = addEdgeWedges(m, core, faces, r);
    if (r > 0.0) addCornerSectors(m, core, faces, r);

    RoundedMassProperties out;
    out.volume = m.v;
    out.surface = faceArea + r * meanWidthTerm + 4.0 * M_PI * r * r;
    out.centroid = m.m1 / m.v;
    out.secondMoment = m.m2 - m.v * out.centroid * out.centroid.transpose();
    return out;
}

} // namespace sinterbed::dem
