#include "sinterbed/dem/contact/interaction.hpp"

#include <fmt/core.h>

#include <algorithm>

namespace sinterbed::dem {

namespace {

// The law of one slot; its parameters in the spec are checked (defaults filled) too, for
// whatever reads them from the spec (the engine's fused loops).
template <class Law>
std::unique_ptr<Law> createLaw(LawChoice& choice, const PairProperties& props)
{
    const auto& registry = LawRegistry<Law>::instance();
    std::unique_ptr<Law> law = registry.create(choice.name, props, choice.params);
    choice.params.check(registry.params(choice.name));
    return law;
}

} // namespace

Interaction::Interaction(const InteractionSpec& spec) : spec_(spec)
{
    registerBuiltinLaws();
    normal_ = createLaw<NormalLaw>(spec_.normal, spec.props);
    tangential_ = createLaw<TangentialLaw>(spec_.tangential, spec.props);
    rolling_ = createLaw<RollingLaw>(spec_.rolling, spec.props);
    adhesion_ = createLaw<AdhesionLaw>(spec_.adhesion, spec.props);
    if (spec.kind == PairKind::ParticleWall && !adhesion_->allowsWalls())
        throw RecipeError(fmt::format("{} = \"{}\": not allowed for particle-wall pairs", spec.adhesion.params.path(),
                                      spec.adhesion.name));
    // One history record: [normal][tangential][rolling][adhesion].
    const ContactLaw* laws[] = {normal_.get(), tangential_.get(), rolling_.get(), adhesion_.get()};
    int* offsets[] = {nullptr, &offTangential_, &offRolling_, &offAdhesion_};
    for (int k = 0; k < 4; ++k) {
        const HistoryLayout h = laws[k]->history();
        if (offsets[k]) *offsets[k] = historySize_;
        historySize_ += h.size;
        antisym_.insert(antisym_.end(), h.antisymmetric.begin(), h.antisymmetric.end());
        reach_ = std::max(reach_, laws[k]->reach());
    }
}

void Interaction::apply(ContactBatch& b, std::size_t begin, std::size_t end, const LawContext& ctx) const
{
    // Order matters: the normal law gives Fn, kn, kt, gt; tangential and
    // rolling laws cap with |Fn|; adhesion adds its attraction separately.
    normal_->apply(b, begin, end, 0, ctx);
    tangential_->apply(b, begin, end, offTangential_, ctx);
    rolling_->apply(b, begin, end, offRolling_, ctx);
    adhesion_->apply(b, begin, end, offAdhesion_, ctx);
}

void InteractionTable::resize(std::size_t nMaterials)
{
    nMat_ = nMaterials;
    items_.clear();
    lookup_.assign(nMat_ * nMat_ * 2, -1);
}

std::size_t InteractionTable::key(std::size_t a, std::size_t b, PairKind kind) const
{
    if (a > b) std::swap(a, b);
    return (a * nMat_ + b) * 2 + (kind == PairKind::ParticleWall ? 1 : 0);
}

void InteractionTable::set(std::size_t a, std::size_t b, const InteractionSpec& spec)
{
    if (lookup_.size() != nMat_ * nMat_ * 2) lookup_.assign(nMat_ * nMat_ * 2, -1);
    if (a >= nMat_ || b >= nMat_) throw DemError("interaction refers to an unknown material index");
    const std::size_t k = key(a, b, spec.kind);
    if (lookup_[k] >= 0) {
        items_[lookup_[k]] = std::make_unique<Interaction>(spec);
        return;
    }
    if (items_.size() >= 65535) throw DemError("too many interactions");
    lookup_[k] = static_cast<int>(items_.size());
    items_.push_back(std::make_unique<Interaction>(spec));
}

bool InteractionTable::has(std::size_t a, std::size_t b, PairKind kind) const
{
    return a < nMat_ && b < nMat_ && lookup_.size() == nMat_ * nMat_ * 2 && lookup_[key(a, b, kind)] >= 0;
}

std::uint16_t InteractionTable::index(std::size_t a, std::size_t b, PairKind kind) const
{
    if (!has(a, b, kind))
        throw DemError(fmt::format("no {} interaction defined between materials {} and {}",
                                   kind == PairKind::ParticleWall ? "particle-wall" : "particle-particle", a, b));
    return static_cast<std::uint16_t>(lookup_[key(a, b, kind)]);
}

int InteractionTable::historyStride() const
{
    int s = 0;
    for (const auto& it : items_) s = std::max(s, it->historySize());
    return s;
}

double InteractionTable::maxReach() const
{
    double r = 0;
    for (const auto& it : items_) r = std::max(r, it->reach());
    return r;
}

} // namespace sinterbed::dem
