#include "sinterbed/dem/size_sampler.hpp"

#include "sinterbed/dem/types.hpp"
#include "sinterbed/granulation/log_uniform_law.hpp"
#include "sinterbed/granulation/number_log_uniform_law.hpp"

#include <algorithm>
#include <cmath>

namespace sinterbed::dem {
namespace {

namespace gran = sinterbed::granulation;

const gran::NumberLogUniformLaw kNumberLogUniform;
const gran::LogUniformLaw kMassLogUniform;

gran::SizeClass granulationClass(const SieveSampler::SizeClass& c) { return {c.lower, c.upper, 100.0 * c.massFraction}; }

// A class of one size (upper = lower) is monodisperse: the laws' means would be 0/0.
bool oneSize(const SieveSampler::SizeClass& c) { return c.upper <= c.lower * (1 + 1e-12); }

const gran::WithinClassSizeLaw& lawOf(SieveSampler::WithinClass w)
{
    if (w == SieveSampler::WithinClass::NumberLogUniform) return kNumberLogUniform;
    return kMassLogUniform;
}

} // namespace

double SieveSampler::classMeanCube(const SizeClass& c) const
{
    if (oneSize(c)) return c.lower * c.lower * c.lower;
    return 1.0 / lawOf(law_).massMeanOfInversePower(granulationClass(c), 3);
}

double SieveSampler::classMeanSquare(const SizeClass& c) const
{
    if (oneSize(c)) return c.lower * c.lower;
    const gran::WithinClassSizeLaw& law = lawOf(law_);
    const gran::SizeClass g = granulationClass(c);
    return law.massMeanOfInversePower(g, 1) / law.massMeanOfInversePower(g, 3);
}

SieveSampler::SieveSampler(std::vector<SizeClass> classes, WithinClass law)
    : classes_(std::move(classes)), law_(law)
{
    if (classes_.empty()) throw DemError("sieve table is empty");
    double total = 0;
    std::vector<double> w;
    for (const auto& c : classes_) {
        w.push_back(c.massFraction / classMeanCube(c)); // number weight
        total += w.back();
    }
    double acc = 0;
    for (double x : w) {
        acc += x / total;
        cumulative_.push_back(acc);
    }
    cumulative_.back() = 1.0;
}

double SieveSampler::sampleDiameter(Rng& rng) const
{
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double pick = u(rng);
    const std::size_t k = std::min<std::size_t>(
        classes_.size() - 1, std::upper_bound(cumulative_.begin(), cumulative_.end(), pick) - cumulative_.begin());
    const gran::SizeClass c = granulationClass(classes_[k]);
    const double t = u(rng);
    if (law_ == WithinClass::NumberLogUniform) return kNumberLogUniform.sizeAtNumberQuantile(c, t);
    return kMassLogUniform.sizeAtNumberQuantile(c, t);
}

double SieveSampler::minDiameter() const
{
    double m = 1e300;
    for (const auto& c : classes_)
        if (c.massFraction > 0) m = std::min(m, c.lower);
    return m;
}

double SieveSampler::maxDiameter() const
{
    double m = 0;
    for (const auto& c : classes_)
        if (c.massFraction > 0) m = std::max(m, c.upper);
    return m;
}

double SieveSampler::numberMean(double (SieveSampler::*classMean)(const SizeClass&) const) const
{
    double prev = 0, acc = 0;
    for (std::size_t k = 0; k < classes_.size(); ++k) {
        acc += (cumulative_[k] - prev) * (this->*classMean)(classes_[k]);
        prev = cumulative_[k];
    }
    return acc;
}

double SieveSampler::meanCube() const { return numberMean(&SieveSampler::classMeanCube); }

double SieveSampler::meanSquare() const { return numberMean(&SieveSampler::classMeanSquare); }

} // namespace sinterbed::dem
