// DemSystem: set-up (particles, interaction tables) and the bed diagnostics.
// The time step, neighbour lists, forces and the fused force loops have their
// own files (system_step.cpp, system_neighbors.cpp, system_forces.cpp,
// system_fused_hertz.cpp, system_fused_family.cpp).
#include "sinterbed/dem/system.hpp"
#include "system_constants.hpp"
#include "sinterbed/dem/shape/rounded_solid.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

namespace sinterbed::dem {
using detail::kNoInteraction;

DemSystem::DemSystem() : shape(std::make_unique<SphereShape>()) {}

std::uint32_t DemSystem::addParticle(std::uint16_t material, double radius, const Vec3& x, const Vec3& v)
{
    if (material >= materials.size()) throw DemError(fmt::format("particle material {} is not defined", material));
    if (!(radius > 0.0)) throw DemError(fmt::format("particle radius {} must be > 0", radius));
    const Material& m = materials[material];
    if (shape->oriented()) return addShapedParticle(material, radius, x, v);
    const double vol = shape->volume(radius);
    const double mass = m.density * vol;
    const std::uint32_t pid = nextId++;
    // surface split: a film of one thickness on the particle's surface
    const double liquid = m.liquidSplit == LiquidSplit::Surface ? m.liquidFilm * shape->surface(radius) : m.liquidFraction * vol;
    p.add(pid, material, radius, mass, shape->inertia(mass, radius), x, v, liquid);
    needRebuild_ = true;
    return pid;
}

std::uint32_t DemSystem::addShapedParticle(std::uint16_t material, double radius, const Vec3& x, const Vec3& v)
{
    // radius: the equal-volume one; the unit solid scaled to the diameter d = 2 radius
    const RoundedSolid* s = shape->solid(material);
    if (!s) throw DemError(fmt::format("material {} has no shape", material));
    const Material& m = materials[material];
    const double d = 2.0 * radius;
    const double mass = m.density * s->volume * d * d * d;
    const double liquid =
        m.liquidSplit == LiquidSplit::Surface ? m.liquidFilm * s->surface * d * d : m.liquidFraction * s->volume * d * d * d;
    if (!p.oriented() && p.size() > 0)
        throw DemError("a shaped particle cannot join spheres added before the shapes were set");
    const std::uint32_t pid = nextId++;
    // inertia 0 for the scalar kick: the rotation is the rigid-body pass's (principal moments)
    p.add(pid, material, d * s->boundingRadius, mass, 0.0, x, v, liquid);
    if (p.orientation.size() < p.size()) { // the first particle starts the arrays
        p.orientation.push_back(Eigen::Quaterniond::Identity());
        p.principalInertia.push_back(Vec3::Zero());
        p.scale.push_back(0.0);
    }
    p.principalInertia.back() = mass * d * d * s->principalInertiaPerMass;
    p.scale.back() = d;
    needRebuild_ = true;
    return pid;
}

namespace {
// One interaction's coefficients in the family loop (all zero but the laws' kinds
// unless it is of the contact family).
ContactFamilyCoefficients familyCoefficientsOf(const Interaction& it)
{
    ContactFamilyCoefficients c;
    if (!it.isContactFamily()) return c;
    const InteractionSpec& sp = it.spec();
    const std::string& normal = sp.normal.name;
    c.normal = normal == "hertz"               ? FamilyNormal::Hertz
               : normal == "linear-hysteretic" ? FamilyNormal::Hysteretic
                                               : FamilyNormal::LinearSize;
    if (c.normal == FamilyNormal::Hertz) c.hertzC = HertzHistoryCoefficients::of(sp.props);
    else if (c.normal == FamilyNormal::LinearSize)
        c.linear = LinearCoefficients::of(sp.props, sp.normal.params, true);
    else {
        c.linear = hystereticLoadingSpring(sp.props, sp.normal.params);
        c.stiffening = hystereticStiffening(sp.props.restitution, sp.normal.params.path());
    }
    c.mu = sp.props.friction;
    c.mur = sp.props.rollingFriction;
    c.rolling = sp.rolling.name == "constant-torque"   ? FamilyRolling::ConstantTorque
                : sp.rolling.name == "elastic-plastic" ? FamilyRolling::ElasticPlastic
                                                       : FamilyRolling::None;
    if (c.rolling == FamilyRolling::ElasticPlastic) c.rollingDamping = elasticPlasticRollingDamping(sp.rolling.params);
    if (sp.adhesion.name == "force-fraction") c.adhesion = ForceFractionAdhesion::of(sp.adhesion.params);
    return c;
}

// The family loop's spring constants, five per interaction (system.hpp, familySprings_).
std::vector<double> familySpringsOf(const std::vector<ContactFamilyCoefficients>& coeffs)
{
    std::vector<double> springs;
    for (const ContactFamilyCoefficients& c : coeffs) {
        if (c.normal == FamilyNormal::Hertz) {
            const HertzHistoryCoefficients& h = c.hertzC;
            springs.insert(springs.end(), {h.E, h.G, h.damp, h.shearRatio, 0.0});
        } else {
            const LinearCoefficients& l = c.linear;
            springs.insert(springs.end(), {l.fixedK > 0.0 ? 0.0 : l.sizeModulus, l.fixedK > 0.0 ? l.fixedK : 0.0,
                                           l.ktRatio, l.tDamp, 2.0 * l.beta});
        }
    }
    return springs;
}
} // namespace

void DemSystem::prepare()
{
    if (prepared_) return;
    if (interactions.size() == 0) throw DemError("no interactions defined");
    prepareInteractionTables();
    selectFusedLoops();
    if (shape->oriented()) checkShapedBed();
    prepareWallTables();
    prepared_ = true;
}

void DemSystem::prepareInteractionTables()
{
    const std::size_t nm = materials.size();
    // Each pair slot: the laws' history, then the shape's (a direction, so antisymmetric).
    const int lawStride = interactions.historyStride();
    const int shapeStride = shape->pairHistorySize();
    stride_ = std::max(1, lawStride + shapeStride);
    reachOfInteraction_.resize(interactions.size());
    antisym_.assign(interactions.size(), std::vector<std::uint8_t>(stride_, 0));
    for (std::size_t k = 0; k < interactions.size(); ++k) {
        reachOfInteraction_[k] = interactions[k].reach();
        const auto& a = interactions[k].antisymmetric();
        for (std::size_t q = 0; q < a.size(); ++q) antisym_[k][q] = a[q] ? 1 : 0;
        for (int q = lawStride; q < lawStride + shapeStride; ++q) antisym_[k][q] = 1;
    }
    ppInteraction_.assign(nm * nm, kNoInteraction);
    for (std::size_t a = 0; a < nm; ++a)
        for (std::size_t b = 0; b < nm; ++b)
            if (interactions.has(a, b, PairKind::ParticleParticle))
                ppInteraction_[a * nm + b] = interactions.index(a, b, PairKind::ParticleParticle);
    wallInteraction_.assign(walls.size(), std::vector<std::uint16_t>(nm, kNoInteraction));
    for (std::size_t w = 0; w < walls.size(); ++w)
        for (std::size_t a = 0; a < nm; ++a)
            if (interactions.has(a, walls[w]->material(), PairKind::ParticleWall))
                wallInteraction_[w][a] = interactions.index(a, walls[w]->material(), PairKind::ParticleWall);
    extra_ = interactions.maxReach() + skin;
    nl.stride = stride_;
}

void DemSystem::selectFusedLoops()
{
    // Fused kernel: every interaction hertz + history (no rolling, no adhesion).
    hertzHistoryAll_ = true;
    hhCoeffs_.clear();
    for (std::size_t k = 0; k < interactions.size(); ++k) {
        const Interaction& it = interactions[k];
        hertzHistoryAll_ = hertzHistoryAll_ && it.isHertzHistory() && it.tangentialOffset() == 0 &&
                           it.reach() == 0.0;
        hhCoeffs_.push_back(HertzHistoryCoefficients::of(it.spec().props));
    }
    // Fused loop of the contact family: one normal law and one rolling law for all.
    familyAll_ = !hertzHistoryAll_ && interactions.size() > 0;
    familyAdhesion_ = false;
    familyCoeffs_.clear();
    for (std::size_t k = 0; k < interactions.size(); ++k) {
        const Interaction& it = interactions[k];
        const ContactFamilyCoefficients c = familyCoefficientsOf(it);
        familyAdhesion_ = familyAdhesion_ || (it.isContactFamily() && it.spec().adhesion.name == "force-fraction");
        if (k == 0) {
            familyNormal_ = c.normal;
            familyRolling_ = c.rolling;
        }
        // The loop's history record: [d_max (hysteretic)][tangential spring][rolling spring].
        const int normalHistory = c.normal == FamilyNormal::Hysteretic ? 1 : 0;
        familyAll_ = familyAll_ && it.isContactFamily() && it.tangentialOffset() == normalHistory &&
                     c.normal == familyNormal_ && c.rolling == familyRolling_ &&
                     (c.rolling != FamilyRolling::ElasticPlastic || it.rollingOffset() == normalHistory + 3);
        familyCoeffs_.push_back(c);
    }
    familySprings_ = familySpringsOf(familyCoeffs_);
    // the fused loops take every contact point on the line of centres: spheres only
    if (shape->oriented()) hertzHistoryAll_ = familyAll_ = false;
}

void DemSystem::checkShapedBed() const
{
    for (const auto& w : walls)
        if (w->kind() != "plane" && w->kind() != "cylinder" && w->kind() != "mesh")
            throw DemError(fmt::format("a {} wall with shaped granules: only plane, cylinder and STL walls take "
                                       "shapes",
                                       w->kind()));
    if (embedding.enabled) throw DemError("embedded fines with shaped granules: embedding merges spheres only");
    for (const Material& m : materials)
        if (m.liquidFraction > 0.0 || m.liquidFilm > 0.0)
            throw DemError(fmt::format("material \"{}\" carries liquid with shaped granules: liquid bridges join "
                                       "spheres only", m.name));
}

void DemSystem::prepareWallTables()
{
    // wall history: one record per particle and wall, or per core corner of a shaped granule
    wallStride_ = stride_;
    if (shape->oriented()) {
        std::size_t corners = 1;
        for (std::size_t m = 0; m < materials.size(); ++m)
            corners = std::max(corners, shape->solid(static_cast<std::uint16_t>(m))->core.vertices.size());
        // with STL walls, one record more: a mesh feature that meets the core before a corner
        const bool mesh = std::any_of(walls.begin(), walls.end(), [](const auto& w) { return w->kind() == "mesh"; });
        wallStride_ = stride_ * static_cast<int>(corners + (mesh ? 1 : 0));
    }
    wallGeom_.assign(walls.size(), WallGeom{});
    for (std::size_t w = 0; w < walls.size(); ++w) {
        WallGeom& g = wallGeom_[w];
        if (const auto* pl = dynamic_cast<const PlaneWall*>(walls[w].get())) {
            g.kind = 0;
            g.point = pl->point();
            g.inward = pl->inward();
            g.towards = -pl->inward();
        } else if (const auto* cy = dynamic_cast<const CylinderWall*>(walls[w].get())) {
            g.kind = 1;
            g.cx = cy->cx();
            g.cy = cy->cy();
            g.radius = cy->radius();
        }
    }
}

std::string DemSystem::forceLoop()
{
    prepare();
    if (fusedKernel && hertzHistoryAll_) return "fused hertz-history";
    if (fusedKernel && familyAll_) {
        switch (familyNormal_) {
        case FamilyNormal::Hertz: return "fused hertz family";
        case FamilyNormal::Hysteretic: return "fused linear-hysteretic family";
        default: return "fused linear-size family";
        }
    }
    return "generic";
}

double DemSystem::kineticEnergy() const
{
    // Serial sum in particle order: reproducible.
    double e = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        e += 0.5 * p.mass[i] * p.v[i].squaredNorm();
        if (p.oriented()) {
            const Vec3 wb = p.orientation[i].conjugate() * p.w[i];
            e += 0.5 * wb.dot(p.principalInertia[i].cwiseProduct(wb));
        } else if (p.invInertia[i] > 0) {
            e += 0.5 / p.invInertia[i] * p.w[i].squaredNorm();
        }
    }
    return e;
}

double DemSystem::maxSpeed() const
{
    double m = 0.0;
    for (const Vec3& v : p.v) m = std::max(m, v.squaredNorm());
    return std::sqrt(m);
}

ContactStats DemSystem::contactStats() const
{
    ContactStats s;
    s.particles = p.size();
    double sum = 0;
    for (std::size_t i = 0; i < nl.rows() && i < p.size(); ++i)
        for (std::uint32_t q = nl.offset[i]; q < nl.offset[i + 1]; ++q) {
            const std::uint32_t j = nl.partner[q];
            const double d = shape->pairOverlap(p, i, j);
            if (d > 0) {
                ++s.pairContacts;
                sum += d;
                s.maxOverlap = std::max(s.maxOverlap, d);
            }
        }
    for (std::size_t i = 0; i < p.size(); ++i)
        for (const auto& w : walls)
            if (shape->wallOverlap(p, i, *w) > 0) ++s.wallContacts;
    s.meanOverlap = s.pairContacts ? sum / s.pairContacts : 0.0;
    s.coordination = s.particles ? 2.0 * s.pairContacts / s.particles : 0.0;
    return s;
}

std::size_t DemSystem::memoryBytes() const
{
    std::size_t b = nl.memoryBytes() + wallHistory.capacity() * 8 + wallActive.capacity();
    // the rebuild's workspace, kept between rebuilds
    b += spareList_.memoryBytes() + grid_.memoryBytes() + (order_.capacity() + rowFill_.capacity()) * 4;
    for (const auto& f : found_) b += f.capacity() * sizeof(f[0]);
    b += permuteScratch_.memoryBytes() + wallMovedTo_.capacity() * sizeof(std::size_t) +
         wallMovedHistory_.capacity() * 8 + wallMovedActive_.capacity();
    b += p.id.capacity() * 4 + p.material.capacity() * 2;
    b += (p.radius.capacity() + p.mass.capacity() + p.invMass.capacity() + p.invInertia.capacity() +
          p.liquid.capacity()) * 8;
    b += (p.x.capacity() + p.v.capacity() + p.w.capacity() + p.f.capacity() + p.t.capacity() +
          p.xAtBuild.capacity() + p.fExt.capacity()) * sizeof(Vec3);
    return b;
}

void DemSystem::checkBlowUp() const
{
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec3& x = p.x[i];
        if (!x.allFinite() || !p.v[i].allFinite())
            throw BlowUpError(fmt::format(
                "blow-up at t = {:.6g} s (step {}): particle {} has a non-finite position or velocity. Likely cause: "
                "the time step {:.3g} s is too large for the contact stiffness; lower time_step.safety_rayleigh "
                "or time_step.fixed",
                time, stepCount, p.id[i], dt));
        const double r = p.radius[i];
        if ((x.array() < domainLo.array() - r).any() || (x.array() > domainHi.array() + r).any())
            throw BlowUpError(fmt::format(
                "blow-up at t = {:.6g} s (step {}): particle {} left the domain at ({:.4g}, {:.4g}, {:.4g}) m "
                "(domain {:.4g}..{:.4g}, {:.4g}..{:.4g}, {:.4g}..{:.4g}). Likely cause: it passed through a wall "
                "because the time step is too large or the wall too soft, or it was inserted overlapping a wall",
                time, stepCount, p.id[i], x.x(), x.y(), x.z(), domainLo.x(), domainHi.x(), domainLo.y(),
                domainHi.y(), domainLo.z(), domainHi.z()));
    }
    if (lastMaxOverlapRatio_ > limits.maxOverlapRatio)
        throw BlowUpError(fmt::format(
            "blow-up at t = {:.6g} s (step {}): an overlap reached {:.1f} % of the smaller {} (limit {:.1f} %). "
            "Likely cause: the time step {:.3g} s is too large, or the Young's modulus is too low for the impact "
            "speed{}, or particles were inserted overlapping",
            time, stepCount, 100 * lastMaxOverlapRatio_, p.oriented() ? "rounding radius" : "radius",
            100 * limits.maxOverlapRatio, dt, p.oriented() ? " (or the shapes' rounding too small for it)" : ""));
    const double vmax = maxSpeed();
    if (vmax > limits.maxSpeed)
        throw BlowUpError(fmt::format(
            "blow-up at t = {:.6g} s (step {}): a particle reached {:.3g} m/s (limit {:.3g} m/s), i.e. kinetic "
            "energy was created. Likely cause: the time step {:.3g} s is too large for the contact stiffness",
            time, stepCount, vmax, limits.maxSpeed, dt));
}

} // namespace sinterbed::dem
