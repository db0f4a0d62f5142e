// Capillary liquid bridge between two unequal spheres (Soulie et al. 2006, as
// the impact-plate study uses it):
//   F = pi sigma sqrt(R1 R2) [c + exp(a D / R2 + b)]
//   a = -1.1 (V/R2^3)^-0.53
//   b = (-0.148 ln(V/R2^3) - 0.96) theta^2 - 0.0082 ln(V/R2^3) + 0.48
//   c = 0.0018 ln(V/R2^3) + 0.078
// R2 is the larger radius, D the gap (0 while the spheres overlap), V the
// bridge volume, theta the contact angle (rad), sigma the surface tension.
//
// Bridge life cycle (history entry 0 holds V):
// * it forms when two particles first touch and at least one carries free
//   liquid; each gives `bridge_fraction` of its free liquid (default 0.1),
//   capped at `max_bridge_volume` in total (the recipe sets the default from
//   the wettest, largest particle);
// * it ruptures when the gap exceeds the Lian et al. (1993) distance
//   S_rup = (1 + theta/2) V^(1/3), and its liquid returns to the two
//   particles in equal halves (the impact-plate study's rule).
// Formation and rupture are posted as events and applied serially after the
// force pass, so the liquid bookkeeping is independent of the thread count.
// Particle-particle only: Soulie's fit is for two spheres.
#include "sinterbed/dem/contact/contact_law.hpp"

#include <cmath>

namespace sinterbed::dem {
namespace {

class AdhesionCapillarySoulie final : public AdhesionLaw {
public:
    AdhesionCapillarySoulie(const PairProperties&, const LawParams& q)
        // up to 1e3 N/m: a calibrated or coarse-grained sigma (the impact-plate study calibrated
        // 0-20 N/m; coarse graining scales it with the particle size) is far above water's 0.072
        : sigma_(q.require("surface_tension", 0.0, 1e3)),
          theta_(q.get("contact_angle", 0.0, 0.0, 1.5707963267948966)),
          fraction_(q.get("bridge_fraction", 0.1, 0.0, 0.5)),
          vmax_(q.require("max_bridge_volume", 1e-30, 1.0))
    {
        q.rejectUnused();
    }
    bool allowsWalls() const override { return false; }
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

    void apply(ContactBatch& b, std::size_t begin, std::size_t end, int off, const LawContext&) const override
    {
        for (std::size_t c = begin; c < end; ++c) {
            double* h = b.hist[c] + off;
            const double V = h[0];
            const double gap = -b.delta[c];
            b.fadh[c] = 0.0;
            if (V <= 0.0) {
                if (gap <= 0.0 && b.events && b.liquid &&
                    b.liquid[b.i[c]] + b.liquid[b.j[c]] > 0.0 && h[0] == 0.0) {
                    h[0] = -1.0; // formation pending; set by the event pass
                    b.events->push_back({b.slot[c], b.i[c], static_cast<std::uint32_t>(b.j[c]), h, false, fraction_, vmax_});
                }
                continue;
            }
            if (gap > ruptureDistance(V)) {
                if (b.events) b.events->push_back({b.slot[c], b.i[c], static_cast<std::uint32_t>(b.j[c]), h, true, fraction_, vmax_});
                continue;
            }
            b.fadh[c] = force(V, gap, b.ri[c], b.rj[c]);
        }
    }

    double fraction() const { return fraction_; }
    double maxVolume() const { return vmax_; }

private:
    double sigma_, theta_, fraction_, vmax_;
};

} // namespace

void registerAdhesionCapillarySoulie() { registerLaw<AdhesionLaw, AdhesionCapillarySoulie>("capillary"); }

} // namespace sinterbed::dem
