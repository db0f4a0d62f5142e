// An interaction is the contact model of one material pair and kind
// (particle-particle or particle-wall): one law per slot plus the layout of
// their history in one record. The table maps (material, material, kind) to it.
#pragma once
#include "sinterbed/dem/contact/contact_law.hpp"

#include <memory>
#include <string>
#include <vector>

namespace sinterbed::dem {

enum class PairKind { ParticleParticle, ParticleWall };

struct LawChoice {
    std::string name;
    LawParams params;
};

struct InteractionSpec {
    PairKind kind = PairKind::ParticleParticle;
    PairProperties props;
    LawChoice normal{"hertz", LawParams()}, tangential{"history", LawParams()}, rolling{"none", LawParams()},
        adhesion{"none", LawParams()};
};

class Interaction {
public:
    explicit Interaction(const InteractionSpec& spec);
    void apply(ContactBatch& b, std::size_t begin, std::size_t end, const LawContext& ctx) const;
    double reach() const { return reach_; }
    int historySize() const { return historySize_; }
    const std::vector<bool>& antisymmetric() const { return antisym_; }
    const NormalLaw& normal() const { return *normal_; }
    const InteractionSpec& spec() const { return spec_; }
    /// normal hertz + tangential history, no rolling, no adhesion: the engine's fused kernel applies.
    bool isHertzHistory() const
    {
        return spec_.normal.name == "hertz" && spec_.tangential.name == "history" && spec_.rolling.name == "none" &&
               spec_.adhesion.name == "none";
    }
    /// normal linear-size, linear-hysteretic or hertz + tangential history, rolling constant-torque,
    /// elastic-plastic or none, adhesion force-fraction or none: the engine's fused
    /// family loop applies (contact_family.hpp).
    bool isContactFamily() const
    {
        const auto& r = spec_.rolling.name;
        const auto& nm = spec_.normal.name;
        return (nm == "linear-size" || nm == "linear-hysteretic" || nm == "hertz") &&
               spec_.tangential.name == "history" &&
               (r == "none" || r == "constant-torque" || r == "elastic-plastic") &&
               (spec_.adhesion.name == "none" || spec_.adhesion.name == "force-fraction");
    }
    int rollingOffset() const { return offRolling_; }
    int tangentialOffset() const { return offTangential_; }
    /// Where a capillary bridge keeps its liquid volume in the history record, or -1 when
    /// the adhesion law holds no liquid (the embedding of a fine returns its bridges' liquid).
    int bridgeVolumeOffset() const { return spec_.adhesion.name == "capillary" ? offAdhesion_ : -1; }

private:
    InteractionSpec spec_;
    std::unique_ptr<NormalLaw> normal_;
    std::unique_ptr<TangentialLaw> tangential_;
    std::unique_ptr<RollingLaw> rolling_;
    std::unique_ptr<AdhesionLaw> adhesion_;
    int offTangential_ = 0, offRolling_ = 0, offAdhesion_ = 0, historySize_ = 0;
    std::vector<bool> antisym_;
    double reach_ = 0;
};

class InteractionTable {
public:
    /// Number of materials must be known before adding interactions.
    explicit InteractionTable(std::size_t nMaterials = 0) : nMat_(nMaterials) {}
    void resize(std::size_t nMaterials);
    /// Add (or replace) the interaction for an unordered material pair and kind.
    void set(std::size_t a, std::size_t b, const InteractionSpec& spec);
    /// Index of the interaction, or throws DemError if none is defined.
    std::uint16_t index(std::size_t a, std::size_t b, PairKind kind) const;
    bool has(std::size_t a, std::size_t b, PairKind kind) const;
    const Interaction& operator[](std::size_t k) const { return *items_[k]; }
    std::size_t size() const { return items_.size(); }
    int historyStride() const;
    double maxReach() const;

private:
    std::size_t key(std::size_t a, std::size_t b, PairKind kind) const;
    std::size_t nMat_;
    std::vector<std::unique_ptr<Interaction>> items_;
    std::vector<int> lookup_; // -1 = undefined
};

} // namespace sinterbed::dem
