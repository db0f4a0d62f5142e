// The checkpoint (schema sinterbed-checkpoint/2): everything a pack needs to continue
// bit for bit, with a checksum over all of it.
#include "sinterbed/dem/io/bed_file.hpp"

#include "sinterbed/dem/io/checksum.hpp"
#include "sinterbed/dem/io/hdf5_file.hpp"
#include "sinterbed/dem/recipe.hpp"
#include "bed_layout.hpp"

#include <fmt/core.h>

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

double readCheckpoint(const std::string& path, DemSystem& sys, PourState& pour, const std::string& recipeText)
{
    try {
        H5File f = H5File::open(path);
        std::string schema;
        try {
            schema = f.attrString("/", "schema");
        } catch (const DemError&) {
        }
        if (schema != kCheckpointSchema)
            throw DemError(fmt::format("schema is \"{}\", expected \"{}\"", schema, kCheckpointSchema));
        Checksum cs;
        ParticleStore p;
        p.id = f.read<std::uint32_t>("/particles/id");
        p.material = f.read<std::uint16_t>("/particles/material");
        p.radius = f.read<double>("/particles/radius");
        p.liquid = f.read<double>("/particles/liquid");
        const auto x = f.read<double>("/particles/position", 3), v = f.read<double>("/particles/velocity", 3),
                   w = f.read<double>("/particles/angular_velocity", 3);
        p.mass = f.read<double>("/particles/mass");
        p.invMass = f.read<double>("/particles/inv_mass");
        p.invInertia = f.read<double>("/particles/inv_inertia");
        const auto fo = f.read<double>("/particles/force", 3), to = f.read<double>("/particles/torque", 3),
                   xb = f.read<double>("/particles/position_at_list_build", 3);
        cs.add(p.id), cs.add(p.material), cs.add(p.radius), cs.add(p.liquid), cs.add(x), cs.add(v), cs.add(w),
            cs.add(p.mass), cs.add(p.invMass), cs.add(p.invInertia), cs.add(fo), cs.add(to), cs.add(xb);
        std::vector<double> q, principal;
        const bool oriented = f.exists("/particles/orientation");
        if (oriented) {
            q = f.read<double>("/particles/orientation", 4);
            principal = f.read<double>("/particles/principal_inertia", 3);
            p.scale = f.read<double>("/particles/scale");
            cs.add(q), cs.add(principal), cs.add(p.scale);
        }
        NeighborList nl;
        nl.offset = f.read<std::uint32_t>("/contacts/offset");
        nl.partner = f.read<std::uint32_t>("/contacts/partner");
        nl.inter = f.read<std::uint16_t>("/contacts/interaction");
        nl.history = f.read<double>("/contacts/history");
        nl.active = f.read<std::uint8_t>("/contacts/active");
        nl.blockStart = f.read<std::uint32_t>("/contacts/block_start");
        auto wh = f.read<double>("/contacts/wall_history");
        auto wa = f.read<std::uint8_t>("/contacts/wall_active");
        auto wn = f.read<std::uint8_t>("/contacts/wall_near");
        cs.add(nl.offset), cs.add(nl.partner), cs.add(nl.inter), cs.add(nl.history), cs.add(nl.active),
            cs.add(nl.blockStart), cs.add(wh), cs.add(wa), cs.add(wn);
        double d[6];
        const char* dn[6] = {"time", "dt", "last_max_overlap", "mass_owed", "mass_inserted", "embedded_mass"};
        for (int k = 0; k < 6; ++k) cs.add(d[k] = f.attrDouble("/", dn[k]));
        std::uint64_t u[11];
        const char* un[11] = {"step_count", "rebuilds", "next_id", "particle_steps", "list_rows",
                              "phase", "next_batch_step", "phase_start_step", "batches", "failed_placements",
                              "embedded_count"};
        for (int k = 0; k < 11; ++k) cs.add(u[k] = f.attrUint("/", un[k]));
        const std::string rng = f.attrString("/", "rng");
        const std::optional<std::string> storedRecipe = storedText(f, "recipe");
        if (!storedRecipe) throw DemError("it stores no recipe (/metadata/recipe)");
        const std::string& recipe = *storedRecipe;
        cs.add(rng);
        cs.add(recipe);
        // Checkpoints written before walls were recorded have no "walls": the recipe text alone decides there.
        const std::optional<std::string> walls = storedText(f, "walls");
        if (walls) cs.add(*walls);
        // ... and none before the pack's wall time was: 0 s then, unchecked.
        std::optional<double> wallTime;
        try {
            wallTime = f.attrDouble("/", "wall_time");
        } catch (const DemError&) {
        }
        if (wallTime) cs.add(*wallTime);
        // ... and none before a pending rebuild was: none was pending then, or the restart was refused.
        std::optional<std::uint64_t> needRebuild;
        try {
            needRebuild = f.attrUint("/", "need_rebuild");
        } catch (const DemError&) {
        }
        if (needRebuild) cs.add(*needRebuild);
        const bool rebuildPending = needRebuild.value_or(0) != 0;
        if (cs.h != f.attrUint("/", "checksum")) throw DemError("checksum mismatch: the file is corrupted");
        const std::size_t n = p.id.size();
        const std::size_t nw = sys.walls.size();
        if (p.material.size() != n || p.radius.size() != n || x.size() != 3 * n || nl.offset.size() != n + 1 ||
            nl.partner.size() != nl.offset.back() || nl.inter.size() != nl.partner.size() ||
            wa.size() != n * nw || (wn.size() != n * nw && !rebuildPending))
            throw DemError("inconsistent array sizes");
        if (rebuildPending) wn.assign(n * nw, 0); // rebuilt before any use
        // Compared as parsed TOML: `sinterbed run` writes the user's recipe path into a comment of the
        // pack recipe, so the same run started from another working directory must still resume.
        if (!sameRecipeInputs(recipe, recipeText))
            throw DemError("it was written from a different recipe (restart with the recipe it was made from)");
        if (walls && *walls != wallSignatures(sys))
            throw DemError("it was written with other walls (an STL file of the recipe has changed since)");
        sys.prepare();
        if (oriented != sys.shape->oriented())
            throw DemError(oriented ? "it holds shaped granules and the recipe packs spheres"
                                    : "it holds spheres and the recipe packs shaped granules");
        if (oriented && (q.size() != 4 * n || principal.size() != 3 * n || p.scale.size() != n))
            throw DemError("inconsistent array sizes");
        for (std::size_t i = 0; oriented && i < n; ++i) {
            p.orientation.emplace_back(q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]);
            p.principalInertia.emplace_back(principal[3 * i], principal[3 * i + 1], principal[3 * i + 2]);
        }
        if (nl.history.size() != nl.partner.size() * sys.stride_ || wh.size() != n * nw * sys.wallStride_)
            throw DemError("contact history does not match the recipe's contact laws");
        p.x = unflat(x), p.v = unflat(v), p.w = unflat(w), p.f = unflat(fo), p.t = unflat(to), p.xAtBuild = unflat(xb);
        nl.stride = sys.stride_;
        sys.p = std::move(p);
        sys.nl = std::move(nl);
        sys.wallHistory = std::move(wh);
        sys.wallActive = std::move(wa);
        sys.wallNear_ = std::move(wn);
        sys.time = d[0];
        sys.dt = d[1];
        sys.lastMaxOverlapRatio_ = d[2];
        pour.massOwed = d[3];
        pour.massInserted = d[4];
        sys.embeddedMass = d[5];
        sys.embeddedCount = u[10];
        sys.stepCount = u[0];
        sys.rebuilds = u[1];
        sys.nextId = static_cast<std::uint32_t>(u[2]);
        sys.particleSteps = u[3];
        sys.listRows_ = u[4];
        pour.phase = static_cast<PourPhase>(u[5]);
        pour.nextBatchStep = u[6];
        pour.phaseStartStep = u[7];
        pour.batches = u[8];
        pour.failedPlacements = u[9];
        std::istringstream rs(rng);
        rs >> pour.rng;
        if (!rs) throw DemError("random generator state is unreadable");
        sys.needRebuild_ = rebuildPending;
        sys.forcesValid_ = true;
        sys.uniformKnown_ = false;
        return wallTime.value_or(0.0);
    } catch (const DemError& e) {
        throw DemError(fmt::format("refusing checkpoint {}: {}", path, e.what()));
    }
}

} // namespace sinterbed::dem
