// Capillary liquid bridges, between two spheres and between a sphere and a wall.
//
// Two unequal spheres: Soulie et al. (2006), as the impact-plate study uses it:
//   F = pi sigma sqrt(R1 R2) [c + exp(a D / R2 + b)]
//   a = -1.1 (V/R2^3)^-0.53
//   b = (-0.148 ln(V/R2^3) - 0.96) theta^2 - 0.0082 ln(V/R2^3) + 0.48
//   c = 0.0018 ln(V/R2^3) + 0.078
// R2 is the larger radius, D the gap (0 while the spheres overlap), V the
// bridge volume, theta the contact angle (rad), sigma the surface tension.
//
// Sphere and wall: Soulie's fit does not reach the plane (R2 -> infinity sends
// V/R2^3 -> 0, ln of it to -infinity, and sqrt(R1 R2) to infinity), so a wall
// takes the sphere-plate closed form of Rabinovich et al. (2005, Langmuir 21,
// 10992), without its small filling-angle term sin(alpha) sin(theta + alpha):
//   F = 4 pi R sigma cos(theta) / (1 + D / d),   d = D (-1 + sqrt(1 + V / (pi R D^2)))
// d is the immersion height of the sphere in the bridge (V = pi R (d^2 + 2 D d)
// for the parabolic cap); at contact F = 4 pi R sigma cos(theta), the Derjaguin
// limit. A wall is taken as a plane: the pot's cylinder (35 mm) against a 5 mm
// granule raises the Derjaguin radius by 1/(1 - 5/35), 17 %, which is neglected.
//
// Bridge life cycle (history entry 0 holds V):
// * it forms when the surfaces first touch and a particle carries free liquid:
//   each particle gives `bridge_fraction` of its free liquid (default 0.1), a
//   wall none, capped at `max_bridge_volume` in total (the recipe sets the
//   default from the wettest, largest particle);
// * it ruptures when the gap exceeds the Lian et al. (1993) distance
//   S_rup = (1 + theta/2) V^(1/3) (derived for two spheres; taken for the wall
//   too) and its liquid goes back: half to each of two particles (the
//   impact-plate study's rule), all of it to the particle at a wall (a wall
//   keeps no liquid, so the blend's liquid is conserved).
// Formation and rupture are posted as events and applied serially after the
// force pass, so the liquid bookkeeping is independent of the thread count.
#include "sinterbed/dem/contact/contact_law.hpp"

#include <cmath>

namespace sinterbed::dem {
namespace {

class AdhesionCapillarySoulie final : public AdhesionLaw {
public:
    AdhesionCapillarySoulie(const PairProperties&, const LawParams& q)
        // up to 1e3 N/m: a calibrated or coarse-grained sigma (the impact-plate study calibrated
        // 0-20 N/m; coarse graining scales it with the particle size) is far above water's 0.072
        : sigma_(q.value("surface_tension")), theta_(q.value("contact_angle")), fraction_(q.value("bridge_fraction")),
          vmax_(q.value("max_bridge_volume")), cosTheta_(std::cos(theta_))
    {
    }
    HistoryLayout history() const override { return {1, {false}}; }
    double reach() const override { return ruptureDistance(vmax_); }
    double ruptureDistance(double V) const { return (1.0 + 0.5 * theta_) * std::cbrt(V); }

    double force(double V, double gap, double r1, double r2) const
    {
        const double R2 = std::max(r1, r2);
        const double Vs = V / (R2 * R2 * R2);
        const double lnV = std::log(Vs);
        const double a = -1.1 * std::pow(Vs, -0.53);
        const double b = (-0.148 * lnV - 0.96) * theta_ * theta_ - 0.0082 * lnV + 0.48;
        const double c = 0.0018 * lnV + 0.078;
        const double D = std::max(gap, 0.0);
        return M_PI * sigma_ * std::sqrt(r1 * r2) * (c + std::exp(a * D / R2 + b));
    }

    double wallForce(double V, double gap, double R) const
    {
        const double F0 = 4.0 * M_PI * R * sigma_ * cosTheta_;
        if (gap <= 0.0) return F0;
        // D/d = (1 + sqrt(1 + x)) / x with x = V / (pi R D^2): no cancellation in -1 + sqrt(1 + x) for small x
        const double x = V / (M_PI * R * gap * gap);
        return F0 * x / (x + 1.0 + std::sqrt(1.0 + x));
    }

    void apply(ContactBatch& b, std::size_t begin, std::size_t end, int off, const LawContext&) const override
    {
        for (std::size_t c = begin; c < end; ++c) {
            double* h = b.hist[c] + off;
            const double V = h[0];
            const double gap = -b.delta[c];
            const bool wall = b.j[c] < 0;
            const std::uint32_t j = wall ? 0u : static_cast<std::uint32_t>(b.j[c]);
            b.fadh[c] = 0.0;
            if (V <= 0.0) {
                const double wet = b.liquid ? b.liquid[b.i[c]] + (wall ? 0.0 : b.liquid[j]) : 0.0;
                if (gap <= 0.0 && b.events && wet > 0.0 && h[0] == 0.0) {
                    h[0] = -1.0; // formation pending; set by the event pass
                    b.events->push_back({b.slot[c], b.i[c], j, h, false, fraction_, vmax_, wall});
                }
                continue;
            }
            if (gap > ruptureDistance(V)) {
                if (b.events) b.events->push_back({b.slot[c], b.i[c], j, h, true, fraction_, vmax_, wall});
                continue;
            }
            b.fadh[c] = wall ? wallForce(V, gap, b.ri[c]) : force(V, gap, b.ri[c], b.rj[c]);
        }
    }

private:
    double sigma_, theta_, fraction_, vmax_, cosTheta_;
};

} // namespace

void registerAdhesionCapillarySoulie()
{
    registerLaw<AdhesionLaw, AdhesionCapillarySoulie>(
        "capillary",
        {{"surface_tension", "N/m", 0.0, 1e3, std::nullopt, "the liquid's surface tension (water: 0.072)"},
         {"contact_angle", "rad", 0.0, 1.5707963267948966, 0.0, "the liquid's contact angle on the solid"},
         {"bridge_fraction", "", 0.0, 0.5, 0.1, "the share of each particle's free liquid a new bridge takes"},
         {"max_bridge_volume", "m3", 1e-30, 1.0, std::nullopt, "the largest bridge",
          "two bridges of the wettest, largest particles"}});
}

} // namespace sinterbed::dem
