// Simplified JKR (LIGGGHTS "sjkr", used particle-wall by the impact-plate
// study): attraction = cohesion energy density x contact area,
//   F_adh = Omega A,   A = pi a^2,
// with a the radius of the circle in which the two undeformed spheres
// intersect (the "contact circle of the overlap"):
//   sphere-sphere, centre distance s:  a^2 = ri^2 - ((s^2 + ri^2 - rj^2) / (2 s))^2
//   sphere-wall, overlap d:             a^2 = ri^2 - (ri - d)^2 = 2 ri d - d^2
// It acts only while the particles overlap (no reach beyond contact).
// Parameter: cohesion_energy_density (J/m3 = Pa, >= 0).
#include "sinterbed/dem/contact/contact_law.hpp"

#include <algorithm>
#include <cmath>

namespace sinterbed::dem {
namespace {

class AdhesionJkrSimplified final : public AdhesionLaw {
public:
    AdhesionJkrSimplified(const PairProperties&, const LawParams& q)
        : omega_(q.value("cohesion_energy_density"))
    {
    }
    void apply(ContactBatch& b, std::size_t begin, std::size_t end, int, const LawContext&) const override
    {
        for (std::size_t c = begin; c < end; ++c) {
            const double d = b.delta[c];
            if (d <= 0.0) { b.fadh[c] = 0.0; continue; }
            const double ri = b.ri[c];
            double a2;
            if (b.rj[c] > 0.0) {
                const double rj = b.rj[c];
                const double s = ri + rj - d;
                const double x = (s * s + ri * ri - rj * rj) / (2.0 * s);
                a2 = ri * ri - x * x;
            } else {
                a2 = 2.0 * ri * d - d * d;
            }
            b.fadh[c] = omega_ * M_PI * std::max(a2, 0.0);
        }
    }

private:
    double omega_;
};

} // namespace

void registerAdhesionJkrSimplified()
{
    registerLaw<AdhesionLaw, AdhesionJkrSimplified>(
        "jkr-simplified", {{"cohesion_energy_density", "J/m3", 0.0, 1e12, std::nullopt, "the cohesion energy density"}});
}

} // namespace sinterbed::dem
