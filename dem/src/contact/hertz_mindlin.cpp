// Hertz-Mindlin normal law (no-slip Mindlin tangential stiffness), with the
// damping derived from the restitution coefficient as in LIGGGHTS and EDEM
// (Tsuji et al. 1992; Di Renzo & Di Maio 2004):
//   Sn = 2 E* sqrt(R* d),  St = 8 G* sqrt(R* d)
//   kn = 4/3 E* sqrt(R* d),  kt = St
//   beta = ln e / sqrt(ln^2 e + pi^2)
//   gn = -2 sqrt(5/6) beta sqrt(Sn m*),  gt = -2 sqrt(5/6) beta sqrt(St m*)
//   Fn = kn d + gn vn      (vn > 0 while approaching)
// Because the damping grows as d^(1/4), the restitution does not depend on
// the impact speed and equals e exactly when the contact ends at d = 0 (the
// small tensile force at the end of rebound is kept, as LIGGGHTS does).
#include "sinterbed/dem/contact/contact_law.hpp"
#include "sinterbed/dem/contact/hertz_history.hpp"
#include "sinterbed/dem/contact/restitution.hpp"

#include <cmath>

namespace sinterbed::dem {
namespace {

class HertzMindlin final : public NormalLaw {
public:
    HertzMindlin(const PairProperties& p, const LawParams& q)
        : E_(HertzHistoryCoefficients::of(p).E), G_(HertzHistoryCoefficients::of(p).G),
          damp_(HertzHistoryCoefficients::of(p).damp), shearRatio_(HertzHistoryCoefficients::of(p).shearRatio)
    {
    }

    void apply(ContactBatch& b, std::size_t begin, std::size_t end, int, const LawContext&) const override
    {
        for (std::size_t c = begin; c < end; ++c) {
            const double d = b.delta[c];
            if (d <= 0.0) {
                b.fn[c] = b.kn[c] = b.kt[c] = b.gt[c] = 0.0;
                continue;
            }
            const double sqrtRd = std::sqrt(b.rEff[c] * d);
            const double Sn = 2.0 * E_ * sqrtRd;
            const double St = 8.0 * G_ * sqrtRd;
            const double kn = (2.0 / 3.0) * Sn;
            const double gn = damp_ * std::sqrt(Sn * b.mEff[c]);
            b.kn[c] = kn;
            b.kt[c] = St;
            b.gt[c] = shearRatio_ * gn; // sqrt(St m*) = sqrt(4 G*/E*) sqrt(Sn m*)
            b.fn[c] = kn * d + gn * b.vn[c];
        }
    }

    double contactTime(double mEff, double rEff, double v) const override
    {
        // t = 2.9432 d_max / v, d_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5)
        const double dmax = std::pow(15.0 * mEff * v * v / (16.0 * E_ * std::sqrt(rEff)), 0.4);
        return 2.9432 * dmax / v;
    }

private:
    double E_, G_, damp_, shearRatio_;
};

} // namespace

void registerHertzMindlin() { registerLaw<NormalLaw, HertzMindlin>("hertz", {}); }

} // namespace sinterbed::dem
