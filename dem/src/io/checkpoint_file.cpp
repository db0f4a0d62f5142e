// The checkpoint (schema sinterbed-checkpoint/2): everything a pack needs to continue
// bit for bit, with a checksum over all of it.
#include "sinterbed/dem/io/bed_file.hpp"

#include "sinterbed/dem/io/checksum.hpp"
#include "sinterbed/dem/io/hdf5_file.hpp"
#include "sinterbed/dem/recipe.hpp"
#include "bed_layout.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <optional>
#include <sstream>

#ifndef SINTERBED_DEM_VERSION
#define SINTERBED_DEM_VERSION "unknown"
#endif

namespace sinterbed::dem {
using namespace bed_layout;

// /2: the embedded-fines counters (embedded_mass, embedded_count) joined the state.
constexpr const char* kCheckpointSchema = "sinterbed-checkpoint/2";

void writeCheckpoint(const std::string& path, const DemSystem& sys, const PourState& pour, const RunMetadata& meta)
{
    {
        H5File f = H5File::create(path, H5File::Layout::Checked);
        const auto& p = sys.p;
        Checksum cs;
        writeParticles(f, p, false);
        f.write("/particles/mass", p.mass);
        f.write("/particles/inv_mass", p.invMass);
        f.write("/particles/inv_inertia", p.invInertia);
        f.write("/particles/force", flat(p.f), 3);
        f.write("/particles/torque", flat(p.t), 3);
        f.write("/particles/position_at_list_build", flat(p.xAtBuild), 3);
        // a shaped bed's rigid bodies: orientation (w, x, y, z), principal moments, core scale
        const std::vector<double> q = p.orientationComponents();
        if (p.oriented()) {
            f.write("/particles/orientation", q, 4);
            f.write("/particles/principal_inertia", flat(p.principalInertia), 3);
            f.write("/particles/scale", p.scale);
        }
        f.group("/contacts");
        f.write("/contacts/offset", sys.nl.offset);
        f.write("/contacts/partner", sys.nl.partner);
        f.write("/contacts/interaction", sys.nl.inter);
        f.write("/contacts/history", sys.nl.history);
        f.write("/contacts/active", sys.nl.active);
        f.write("/contacts/block_start", sys.nl.blockStart);
        f.write("/contacts/wall_history", sys.wallHistory);
        f.write("/contacts/wall_active", sys.wallActive);
        f.write("/contacts/wall_near", sys.wallNear_);
        cs.add(p.id), cs.add(p.material), cs.add(p.radius), cs.add(p.liquid), cs.add(flat(p.x)), cs.add(flat(p.v)),
            cs.add(flat(p.w)), cs.add(p.mass), cs.add(p.invMass), cs.add(p.invInertia), cs.add(flat(p.f)),
            cs.add(flat(p.t)), cs.add(flat(p.xAtBuild));
        if (p.oriented()) cs.add(q), cs.add(flat(p.principalInertia)), cs.add(p.scale);
        cs.add(sys.nl.offset), cs.add(sys.nl.partner), cs.add(sys.nl.inter), cs.add(sys.nl.history),
            cs.add(sys.nl.active), cs.add(sys.nl.blockStart), cs.add(sys.wallHistory), cs.add(sys.wallActive),
            cs.add(sys.wallNear_);
        std::ostringstream rng;
        rng << pour.rng;
        const std::vector<std::pair<const char*, double>> d = {
            {"time", sys.time}, {"dt", sys.dt}, {"last_max_overlap", sys.lastMaxOverlapRatio_},
            {"mass_owed", pour.massOwed}, {"mass_inserted", pour.massInserted}, {"embedded_mass", sys.embeddedMass}};
        const std::vector<std::pair<const char*, std::uint64_t>> u = {
            {"step_count", sys.stepCount}, {"rebuilds", sys.rebuilds}, {"next_id", sys.nextId},
            {"particle_steps", sys.particleSteps}, {"list_rows", sys.listRows_},
            {"phase", static_cast<std::uint64_t>(pour.phase)}, {"next_batch_step", pour.nextBatchStep},
            {"phase_start_step", pour.phaseStartStep}, {"batches", pour.batches},
            {"failed_placements", pour.failedPlacements}, {"embedded_count", sys.embeddedCount}};
        for (const auto& [k, v] : d) f.attr("/", k, v), cs.add(v);
        for (const auto& [k, v] : u) f.attr("/", k, v), cs.add(v);
        f.attr("/", "rng", rng.str());
        const std::string walls = wallSignatures(sys);
        writeText(f, "recipe", meta.recipeText);
        writeText(f, "walls", walls);
        f.attr("/", "wall_time", meta.wallSeconds);
        cs.add(rng.str());
        cs.add(meta.recipeText);
        cs.add(walls);
        cs.add(meta.wallSeconds);
        // A step that embedded fines leaves the list to be rebuilt at the next one (the
        // wall flags still have the old particle count): the restart must rebuild there too.
        const std::uint64_t needRebuild = sys.needRebuild_ ? 1 : 0;
        f.attr("/", "need_rebuild", needRebuild);
        cs.add(needRebuild);
        f.attr("/", "schema", std::string(kCheckpointSchema));
        f.attr("/", "code_version", std::string(SINTERBED_DEM_VERSION));
        f.attr("/", "checksum", cs.h);
        f.close(); // a checkpoint that did not reach the disk must not replace the last good one
    }
}

namespace {

// What a checkpoint holds, as read and checked against its checksum, before any of it
// reaches the system: the arrays flat, the counters in the order the writer lists them.
struct CheckpointContents {
    ParticleStore p;
    std::vector<double> x, v, w, force, torque, xAtBuild;
    bool oriented = false;
    std::vector<double> orientation, principal;
    NeighborList nl;
    std::vector<double> wallHistory;
    std::vector<std::uint8_t> wallActive, wallNear;
    double d[6] = {};        // time, dt, last_max_overlap, mass_owed, mass_inserted, embedded_mass
    std::uint64_t u[11] = {}; // step_count ... embedded_count, as the writer's list
    std::string rng, recipe;
    std::optional<std::string> walls;
    std::optional<double> wallTime;
    bool rebuildPending = false;
};

void requireCheckpointSchema(const H5File& f)
{
    std::string schema;
    try {
        schema = f.attrString("/", "schema");
    } catch (const DemError&) {
    }
    if (schema != kCheckpointSchema)
        throw DemError(fmt::format("schema is \"{}\", expected \"{}\"", schema, kCheckpointSchema));
}

void readParticleArrays(const H5File& f, CheckpointContents& c, Checksum& cs)
{
    ParticleStore& p = c.p;
    p.id = f.read<std::uint32_t>("/particles/id");
    p.material = f.read<std::uint16_t>("/particles/material");
    p.radius = f.read<double>("/particles/radius");
    p.liquid = f.read<double>("/particles/liquid");
    c.x = f.read<double>("/particles/position", 3);
    c.v = f.read<double>("/particles/velocity", 3);
    c.w = f.read<double>("/particles/angular_velocity", 3);
    p.mass = f.read<double>("/particles/mass");
    p.invMass = f.read<double>("/particles/inv_mass");
    p.invInertia = f.read<double>("/particles/inv_inertia");
    c.force = f.read<double>("/particles/force", 3);
    c.torque = f.read<double>("/particles/torque", 3);
    c.xAtBuild = f.read<double>("/particles/position_at_list_build", 3);
    cs.add(p.id), cs.add(p.material), cs.add(p.radius), cs.add(p.liquid), cs.add(c.x), cs.add(c.v), cs.add(c.w),
        cs.add(p.mass), cs.add(p.invMass), cs.add(p.invInertia), cs.add(c.force), cs.add(c.torque), cs.add(c.xAtBuild);
    c.oriented = f.exists("/particles/orientation");
    if (c.oriented) {
        c.orientation = f.read<double>("/particles/orientation", 4);
        c.principal = f.read<double>("/particles/principal_inertia", 3);
        p.scale = f.read<double>("/particles/scale");
        cs.add(c.orientation), cs.add(c.principal), cs.add(p.scale);
    }
}

void readContactArrays(const H5File& f, CheckpointContents& c, Checksum& cs)
{
    NeighborList& nl = c.nl;
    nl.offset = f.read<std::uint32_t>("/contacts/offset");
    nl.partner = f.read<std::uint32_t>("/contacts/partner");
    nl.inter = f.read<std::uint16_t>("/contacts/interaction");
    nl.history = f.read<double>("/contacts/history");
    nl.active = f.read<std::uint8_t>("/contacts/active");
    nl.blockStart = f.read<std::uint32_t>("/contacts/block_start");
    c.wallHistory = f.read<double>("/contacts/wall_history");
    c.wallActive = f.read<std::uint8_t>("/contacts/wall_active");
    c.wallNear = f.read<std::uint8_t>("/contacts/wall_near");
    cs.add(nl.offset), cs.add(nl.partner), cs.add(nl.inter), cs.add(nl.history), cs.add(nl.active),
        cs.add(nl.blockStart), cs.add(c.wallHistory), cs.add(c.wallActive), cs.add(c.wallNear);
}

// An attribute that older checkpoints lack: nothing then.
template <class T, class Read>
std::optional<T> optionalAttr(Read read)
{
    try {
        return read();
    } catch (const DemError&) {
        return std::nullopt;
    }
}

// The counters, the generator's state and the texts the run was made from.
void readRunState(const H5File& f, CheckpointContents& c, Checksum& cs)
{
    const char* dn[6] = {"time", "dt", "last_max_overlap", "mass_owed", "mass_inserted", "embedded_mass"};
    for (int k = 0; k < 6; ++k) cs.add(c.d[k] = f.attrDouble("/", dn[k]));
    const char* un[11] = {"step_count", "rebuilds", "next_id", "particle_steps", "list_rows",
                          "phase", "next_batch_step", "phase_start_step", "batches", "failed_placements",
                          "embedded_count"};
    for (int k = 0; k < 11; ++k) cs.add(c.u[k] = f.attrUint("/", un[k]));
    c.rng = f.attrString("/", "rng");
    const std::optional<std::string> storedRecipe = storedText(f, "recipe");
    if (!storedRecipe) throw DemError("it stores no recipe (/metadata/recipe)");
    c.recipe = *storedRecipe;
    cs.add(c.rng);
    cs.add(c.recipe);
    // Checkpoints written before walls were recorded have no "walls": the recipe text alone decides there.
    c.walls = storedText(f, "walls");
    if (c.walls) cs.add(*c.walls);
    // ... and none before the pack's wall time was: 0 s then, unchecked.
    c.wallTime = optionalAttr<double>([&] { return f.attrDouble("/", "wall_time"); });
    if (c.wallTime) cs.add(*c.wallTime);
    // ... and none before a pending rebuild was: none was pending then, or the restart was refused.
    const std::optional<std::uint64_t> needRebuild =
        optionalAttr<std::uint64_t>([&] { return f.attrUint("/", "need_rebuild"); });
    if (needRebuild) cs.add(*needRebuild);
    c.rebuildPending = needRebuild.value_or(0) != 0;
}

// Everything the file holds, refused when its checksum does not match.
CheckpointContents readContents(const H5File& f)
{
    requireCheckpointSchema(f);
    CheckpointContents c;
    Checksum cs;
    readParticleArrays(f, c, cs);
    readContactArrays(f, c, cs);
    readRunState(f, c, cs);
    if (cs.h != f.attrUint("/", "checksum")) throw DemError("checksum mismatch: the file is corrupted");
    return c;
}

// The arrays' lengths against the particle count and the recipe's NW walls; a pending
// rebuild sets the wall flags anew, so their old length does not count.
// Every array the run continues from holds one entry per particle (per slot, per particle and
// wall), and the list's indices stay inside it: the checksum only proves the file is the one
// written, not that its writer was right.
bool consistentSizes(const CheckpointContents& c, std::size_t nw)
{
    const std::size_t n = c.p.id.size();
    const ParticleStore& p = c.p;
    const NeighborList& nl = c.nl;
    for (std::size_t size : {p.material.size(), p.radius.size(), p.liquid.size(), p.mass.size(), p.invMass.size(),
                             p.invInertia.size()})
        if (size != n) return false;
    for (std::size_t size : {c.x.size(), c.v.size(), c.w.size(), c.force.size(), c.torque.size(), c.xAtBuild.size()})
        if (size != 3 * n) return false;
    if (nl.offset.size() != n + 1 || nl.offset.front() != 0 || nl.partner.size() != nl.offset.back() ||
        nl.inter.size() != nl.partner.size() || nl.active.size() != nl.partner.size())
        return false;
    if (!std::is_sorted(nl.offset.begin(), nl.offset.end())) return false;
    for (std::uint32_t j : nl.partner)
        if (j >= n) return false;
    if (!nl.blockStart.empty() && (nl.blockStart.back() != n || !std::is_sorted(nl.blockStart.begin(), nl.blockStart.end())))
        return false;
    return c.wallActive.size() == n * nw && (c.wallNear.size() == n * nw || c.rebuildPending);
}

void requireConsistentSizes(CheckpointContents& c, std::size_t nw)
{
    if (!consistentSizes(c, nw)) throw DemError("inconsistent array sizes");
    if (c.rebuildPending) c.wallNear.assign(c.p.id.size() * nw, 0); // rebuilt before any use
}

void requireSameInputs(const CheckpointContents& c, const DemSystem& sys, const std::string& recipeText)
{
    // Compared as parsed TOML: `sinterbed run` writes the user's recipe path into a comment of the
    // pack recipe, so the same run started from another working directory must still resume.
    if (!sameRecipeInputs(c.recipe, recipeText))
        throw DemError("it was written from a different recipe (restart with the recipe it was made from)");
    if (c.walls && *c.walls != wallSignatures(sys))
        throw DemError("it was written with other walls (an STL file of the recipe has changed since)");
}

// A shaped bed's orientations and principal moments, once the recipe is known to pack one.
void restoreRigidBodies(CheckpointContents& c, const DemSystem& sys)
{
    const std::size_t n = c.p.id.size();
    if (c.oriented != sys.shape->oriented())
        throw DemError(c.oriented ? "it holds shaped granules and the recipe packs spheres"
                                  : "it holds spheres and the recipe packs shaped granules");
    if (c.oriented && (c.orientation.size() != 4 * n || c.principal.size() != 3 * n || c.p.scale.size() != n))
        throw DemError("inconsistent array sizes");
    const std::vector<double>& q = c.orientation;
    const std::vector<double>& principal = c.principal;
    for (std::size_t i = 0; c.oriented && i < n; ++i) {
        c.p.orientation.emplace_back(q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]);
        c.p.principalInertia.emplace_back(principal[3 * i], principal[3 * i + 1], principal[3 * i + 2]);
    }
}

// The counters that the system and the pour keep in public.
void restoreCounters(const CheckpointContents& c, DemSystem& sys, PourState& pour)
{
    sys.time = c.d[0];
    sys.dt = c.d[1];
    pour.massOwed = c.d[3];
    pour.massInserted = c.d[4];
    sys.embeddedMass = c.d[5];
    sys.embeddedCount = c.u[10];
    sys.stepCount = c.u[0];
    sys.rebuilds = c.u[1];
    sys.nextId = static_cast<std::uint32_t>(c.u[2]);
    sys.particleSteps = c.u[3];
    pour.phase = static_cast<PourPhase>(c.u[5]);
    pour.nextBatchStep = c.u[6];
    pour.phaseStartStep = c.u[7];
    pour.batches = c.u[8];
    pour.failedPlacements = c.u[9];
    std::istringstream rs(c.rng);
    rs >> pour.rng;
    if (!rs) throw DemError("random generator state is unreadable");
}

} // namespace

double readCheckpoint(const std::string& path, DemSystem& sys, PourState& pour, const std::string& recipeText)
{
    try {
        CheckpointContents c = readContents(H5File::open(path));
        const std::size_t n = c.p.id.size();
        const std::size_t nw = sys.walls.size();
        requireConsistentSizes(c, nw);
        requireSameInputs(c, sys, recipeText);
        sys.prepare();
        restoreRigidBodies(c, sys);
        if (c.nl.history.size() != c.nl.partner.size() * sys.stride_ || c.wallHistory.size() != n * nw * sys.wallStride_)
            throw DemError("contact history does not match the recipe's contact laws");
        ParticleStore& p = c.p;
        p.x = unflat(c.x), p.v = unflat(c.v), p.w = unflat(c.w), p.f = unflat(c.force), p.t = unflat(c.torque),
        p.xAtBuild = unflat(c.xAtBuild);
        c.nl.stride = sys.stride_;
        sys.p = std::move(p);
        sys.nl = std::move(c.nl);
        sys.wallHistory = std::move(c.wallHistory);
        sys.wallActive = std::move(c.wallActive);
        sys.wallNear_ = std::move(c.wallNear);
        sys.lastMaxOverlapRatio_ = c.d[2];
        sys.listRows_ = c.u[4];
        restoreCounters(c, sys, pour);
        sys.needRebuild_ = c.rebuildPending;
        sys.forcesValid_ = true;
        sys.uniformKnown_ = false;
        return c.wallTime.value_or(0.0);
    } catch (const DemError& e) {
        throw DemError(fmt::format("refusing checkpoint {}: {}", path, e.what()));
    }
}

} // namespace sinterbed::dem
