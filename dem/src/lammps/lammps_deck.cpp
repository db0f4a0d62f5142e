#include "sinterbed/dem/lammps/lammps_deck.hpp"

#include "sinterbed/dem/lammps/lammps_mapping.hpp"
#include "../pour/zone_placer.hpp"

#include <fmt/format.h>
#include <fmt/os.h>

#include <cmath>
#include <fstream>
#include <vector>

namespace sinterbed::dem::lammps {
namespace {

constexpr double kGravity = 9.81;
// The most solid a poured bed holds (a wide size distribution packs to about 0.7): a pour
// ended by its height is given batches for this much, and stops when the bed reaches it.
constexpr double kMostSolidFraction = 0.75;

struct Placed {
    Vec3 x;
    double r;
};

void writeBatchFile(const std::filesystem::path& path, std::size_t k, const std::vector<Placed>& b, double density,
                    const Recipe& r, double dmax, double vz)
{
    auto f = fmt::output_file(path.string());
    const double bx = 0.5 * r.potDiameter + dmax, bz = r.potHeight + dmax;
    f.print("batch {} of the pour (written by sinterbed pack)\n\n{} atoms\n1 atom types\n\n", k, b.size());
    f.print("{:.9g} {:.9g} xlo xhi\n{:.9g} {:.9g} ylo yhi\n{:.9g} {:.9g} zlo zhi\n\nAtoms # sphere\n\n", -bx, bx, -bx,
            bx, -dmax, bz);
    for (std::size_t i = 0; i < b.size(); ++i)
        f.print("{} 1 {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", i + 1, 2 * b[i].r, density, b[i].x.x(), b[i].x.y(),
                b[i].x.z());
    f.print("\nVelocities\n\n");
    for (std::size_t i = 0; i < b.size(); ++i) f.print("{} 0 0 {:.17g} 0 0 0\n", i + 1, vz);
}

// The pour's batches: this engine's mass rate and batch interval, each particle placed at
// random in the zone clear of the batch's others and of the earlier batches still falling
// through the zone, or, when the zone has no room for it, first in the next batch (as this
// engine delays a coarse particle, never drops it). Within a block of batches as long as the
// fall through the zone, the zone stays where it is, so the earlier batches are exactly where
// free fall puts them; the deck moves the zone after the bed only between blocks.
DeckSummary writeBatches(const Recipe& r, double interval, std::uint64_t blockBatches, const std::filesystem::path& dir)
{
    const PourSpec& P = r.pour;
    const auto sampler = r.sampler();
    const double dmax = sampler->maxDiameter();
    const double density = r.materials[r.particleMaterial].density;
    const double R = 0.5 * r.potDiameter;
    const double heightMass =
        P.targetHeight > 0 ? kMostSolidFraction * density * M_PI * R * R * P.targetHeight : INFINITY;
    const double massLimit = std::min(P.targetMass > 0 ? P.targetMass : INFINITY, heightMass);
    const std::uint64_t countLimit = P.targetCount > 0 ? P.targetCount : ~std::uint64_t(0);
    const double vz = P.initialVelocity.z();
    std::filesystem::create_directories(dir / "batches");
    Rng rng(r.seed);
    DeckSummary s;
    double owed = 0;
    bool havePending = false;
    double pending = 0;
    std::vector<std::pair<Placed, std::uint64_t>> falling; // released in this block, and in which batch
    std::uint64_t emptyRun = 0;
    while (s.massPrepared < massLimit && s.particlesPrepared < countLimit) {
        if (s.batches % blockBatches == 0) falling.clear();
        owed += P.massRate * interval;
        ZonePlacer placer(P, dmax, P.zoneBottom, P.zoneTop);
        for (const auto& [c, k] : falling) {
            const double t = static_cast<double>(s.batches - k) * interval;
            const Vec3 now = c.x + Vec3(0, 0, vz * t - 0.5 * kGravity * t * t);
            if (now.z() + c.r > P.zoneBottom - dmax) placer.occupy(now, c.r);
        }
        std::vector<Placed> batch;
        while (s.massPrepared < massLimit && s.particlesPrepared < countLimit) {
            const double d = havePending ? pending : sampler->sampleDiameter(rng);
            const double m = density * M_PI / 6 * d * d * d;
            if (m > owed * (1 + 1e-9)) {
                havePending = true, pending = d;
                break;
            }
            Placed c{Vec3::Zero(), 0.5 * d};
            if (!placer.place(c.r, rng, c.x)) {
                havePending = true, pending = d;
                break;
            }
            havePending = false;
            batch.push_back(c);
            owed -= m;
            s.massPrepared += m;
            ++s.particlesPrepared;
        }
        emptyRun = batch.empty() ? emptyRun + 1 : 0;
        if (emptyRun > 1000)
            throw RecipeError(fmt::format("{}: pour: a particle of {:g} mm finds no room in the pour zone (pour.zone_radius "
                                          "{:g} m, {:g} to {:g} m high) in 1000 batches of pour.max_attempts = {} tries",
                                          r.source, 1e3 * pending, P.zoneRadius, P.zoneBottom, P.zoneTop, P.maxAttempts));
        for (const auto& c : batch) falling.emplace_back(c, s.batches);
        ++s.batches;
        writeBatchFile(dir / "batches" / fmt::format("batch_{}.data", s.batches), s.batches, batch, density, r, dmax, vz);
    }
    return s;
}

} // namespace

double zoneFallTime(const PourSpec& p, double gravity)
{
    const double v0 = std::abs(p.initialVelocity.z()), h = p.zoneTop - p.zoneBottom;
    return (std::sqrt(v0 * v0 + 2 * gravity * h) - v0) / gravity;
}

namespace {

// The pour's and the settle's cadence in steps, which a resumed deck takes the same as the first.
struct Cadence {
    std::uint64_t stepsPerBatch = 0, blockBatches = 0, settleChunk = 0;
    std::uint64_t batchesPerCheckpoint = 0, chunksPerCheckpoint = 0; ///< 0: no checkpoints
    double interval = 0;
};

Cadence cadenceOf(const Recipe& r, double timeStep)
{
    const PourSpec& P = r.pour;
    Cadence c;
    // The batch interval in whole steps, as this engine's pour takes it.
    c.stepsPerBatch = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(P.batchInterval / timeStep)));
    c.interval = c.stepsPerBatch * timeStep;
    c.blockBatches =
        std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::ceil(zoneFallTime(P, kGravity) / c.interval - 1e-9)));
    c.settleChunk = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(r.settle.checkInterval / timeStep)));
    if (r.checkpointInterval > 0) {
        c.batchesPerCheckpoint = std::max<std::uint64_t>(1, std::llround(r.checkpointInterval / c.interval));
        c.chunksPerCheckpoint = std::max<std::uint64_t>(1, std::llround(r.checkpointInterval / (c.settleChunk * timeStep)));
    }
    return c;
}

// The filled-slab top of the particles that the 0/1 atom variable v_SELECTED picks: binned by
// centre into the slabs, the highest particle top in the slabs they fill to THRESHOLD (m3).
// Its sums are computes PREFIXslabvolume and PREFIXslabtop; the top is variable TOP.
void printFilledSlabTop(fmt::ostream& f, const std::string& selected, const std::string& prefix,
                        const std::string& top, double threshold)
{
    f.print("variable        {0}volume atom \"v_{1}*4.1887902047863905*c_radius^3\"\n"
            "variable        {0}particletop atom \"v_{1}*(z+c_radius)\"\n"
            "compute         {0}slabvolume all reduce/chunk slabs sum v_{0}volume\n"
            "compute         {0}slabtop all reduce/chunk slabs max v_{0}particletop\n"
            "variable        {0}filledtop vector \"(c_{0}slabvolume>={2:.17g})*c_{0}slabtop\"\n"
            "variable        {3} equal max(v_{0}filledtop)\n",
            prefix, selected, threshold, top);
}

// A checkpoint every EVERY passes of loop variable LOOP: a restart file (two in turn, so that
// one is always whole) and, once it is written, the line of checkpoint.txt that says where to
// go on from it.
void printCheckpoint(fmt::ostream& f, const std::string& loop, std::uint64_t every, const std::string& phase)
{
    f.print("if \"$(v_{0}%{1}) != 0\" then \"jump SELF {2}done\"\n"
            "write_restart   restart.$(v_{0}%2)\n"
            "print           \"{2} ${{{0}}} $(v_dz:%.17g) restart.$(v_{0}%2)\" file checkpoint.txt screen no\n"
            "label           {2}done\n",
            loop, every, phase);
}

// The deck's head: where it comes from, and the box, from scratch or from a restart file.
void printDeckStart(fmt::ostream& f, const Recipe& r, const DeckStart& start, double dmax)
{
    const double bx = 0.5 * r.potDiameter + dmax, bz = r.potHeight + dmax;
    f.print("# LAMMPS deck of the pack recipe {} (written by sinterbed pack; rerun by hand with\n"
            "#   lmp -in in.pack   or   mpirun -np N lmp -in in.pack\n"
            "# in this folder). SI units. Contact laws: Hertz with Mindlin's tangential spring, explicit\n"
            "# coefficients per pair (k_n = 4/3 E*, k_t = 8 G*, x_gamma = sqrt(4 G*/E*)) and Tsuji's damping\n"
            "# with the coefficient whose alpha equals the recipe's restitution-derived one, sqrt(5)|beta|.\n",
            r.source);
    if (start.resume) {
        // The box and the atoms come from the restart file; the fixes take their wall histories
        // back from it under the same IDs.
        f.print("# resumed from {} ({})\nread_restart    {}\ncomm_modify     vel yes\n", start.restartFile,
                start.settling ? fmt::format("settle chunk {}", start.nextChunk - 1)
                               : fmt::format("pour batch {}", start.nextBatch - 1),
                start.restartFile);
    } else {
        f.print("units           si\natom_style      sphere\natom_modify     map array\nboundary        f f f\n"
                "newton          off\ncomm_modify     vel yes\n");
        f.print("region          box block {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} units box\n", -bx, bx, -bx, bx,
                -dmax, bz);
        f.print("create_box      1 box\n");
    }
}

// The neighbour lists, the contact laws of the granules, the grid, the cylinder and the lid,
// gravity and the integrator.
void printContactModel(fmt::ostream& f, const Recipe& r, double timeStep, double dmin)
{
    const auto pp = coefficientsOf(interactionWith(r, r.particleMaterial, PairKind::ParticleParticle));
    const auto grid = coefficientsOf(interactionWith(r, r.gridMaterial, PairKind::ParticleWall));
    const auto wall = coefficientsOf(interactionWith(r, r.wallMaterial, PairKind::ParticleWall));
    f.print("neighbor        {:.17g} bin\nneigh_modify    delay 0 every 1 check yes\n", r.skinFraction * dmin);
    // LAMMPS 2022's restart file does not bring the granular pair style back: it is given again.
    f.print("pair_style      granular\n# granule-granule: e = {:g}, mu = {:g}\npair_coeff      * * {}\n", pp.restitution,
            pp.friction, pp.lammpsArgs());
    f.print("timestep        {:.17g}\nfix gravity all gravity {:.17g} vector 0.0 0.0 -1.0\n", timeStep, kGravity);
    f.print("# grid (e = {:g}, mu = {:g}), cylinder (e = {:g}, mu = {:g})\n", grid.restitution, grid.friction,
            wall.restitution, wall.friction);
    f.print("fix grid all wall/gran granular {} zplane 0.0 NULL\n", grid.lammpsArgs());
    f.print("fix cylinder all wall/gran granular {} zcylinder {:.17g}\n", wall.lammpsArgs(), 0.5 * r.potDiameter);
    if (r.topPlane) {
        const auto top = coefficientsOf(interactionWith(r, r.topMaterial, PairKind::ParticleWall));
        f.print("fix lid all wall/gran granular {} zplane NULL {:.17g}\n", top.lammpsArgs(), r.potHeight);
    }
    f.print("fix integrate all nve/sphere\n");
}

// The bed top, the fastest particle and the thermo line that computes them every batch.
void printBedMeasures(fmt::ostream& f, const Recipe& r, const DeckStart& start, double dmax,
                      std::uint64_t stepsPerBatch)
{
    const PourSpec& P = r.pour;
    // The bed top, as this engine's pour finds it: particles at rest below the zone (slower
    // than 0.5 m/s, 0.2 m/s within 1 cm of it, so that one just released is not taken for the
    // bed), binned by centre into slabs one largest diameter thick; the top is the highest
    // particle top in the slabs that such particles fill to 5 % of the zone's cross-section, so
    // that a lone particle at the top of its bounce is no bed.
    const double slabThreshold = 0.05 * M_PI * P.zoneRadius * P.zoneRadius * dmax;
    f.print("variable        zbelow equal {:.17g}\n", P.zoneBottom - 0.01);
    f.print("variable        dz equal {:.17g}\n",
            start.resume ? start.dz : P.followGap > 0 ? -std::max(0.0, P.zoneBottom - P.followGap) : 0.0);
    f.print("compute         radius all property/atom radius\n");
    f.print("variable        atrest atom \"(z<v_zbelow)*((vx*vx+vy*vy+vz*vz)<(0.25-0.21*(z>=v_zbelow-0.01)))\"\n");
    f.print("compute         slabs all chunk/atom bin/1d z 0.0 {0:.17g} units box bound z 0.0 {1:.17g} discard yes\n",
            dmax, r.potHeight + dmax);
    printFilledSlabTop(f, "atrest", "rest", "bedtop", slabThreshold);
    // The same rule without the zone's limit: whether the bed at rest has grown into the zone.
    f.print("variable        still atom \"(vx*vx+vy*vy+vz*vz)<0.04\"\n");
    printFilledSlabTop(f, "still", "still", "stilltop", slabThreshold);
    f.print("variable        speed atom \"sqrt(vx*vx+vy*vy+vz*vz)\"\ncompute         vmax all reduce max v_speed\n");
    f.print("compute         rke all erotate/sphere\n");
    // The chunk sums come first in the thermo line: a variable of them between runs needs them
    // computed on the run's last step.
    f.print("thermo_style    custom step time atoms ke c_rke c_restslabvolume[1] c_restslabtop[1] c_stillslabvolume[1] "
            "c_stillslabtop[1] v_bedtop c_vmax cpu\n"
            "thermo          {}\nthermo_modify   lost warn norm no flush yes\n",
            stepsPerBatch);
}

// The pour: a batch, then the zone follows the bed (never downwards), until a target is reached.
void printPourLoop(fmt::ostream& f, const Recipe& r, const DeckSummary& s, const Cadence& cad, const DeckStart& start)
{
    const PourSpec& P = r.pour;
    const std::string gap = fmt::format("{:.17g}", P.followGap);
    if (start.settling) f.print("jump            SELF settle\n");
    f.print("variable        b loop {} {}\nlabel           pour\n", start.nextBatch, s.batches);
    f.print("read_data       batches/batch_${{b}}.data add append shift 0.0 0.0 ${{dz}}\n");
    f.print("run             {} post no\n", cad.stepsPerBatch);
    if (P.followGap > 0) {
        // At the end of a block of batches (the zone is then clear of falling particles) the
        // zone moves to the bed top plus the gap, never downwards. LAMMPS 2022 has neither
        // max(a, b) nor ternary(): its comparisons give 0 or 1.
        f.print("variable        blockend equal $(v_b%{}==0)\n", s.blockBatches);
        f.print("if \"${{blockend}} == 1\" then &\n"
                "   \"variable follow equal $((v_bedtop+{1}<{0:.17g})*(v_bedtop+{1}-{0:.17g}))\" &\n"
                "   \"variable dz equal $(v_dz+(v_follow>v_dz)*(v_follow-v_dz))\"\n",
                P.zoneBottom, gap);
    }
    // The next block starts with the zone clear of the bed at rest: LAMMPS would read a batch
    // into particles already there, where this engine's pour waits for room.
    f.print("if \"$(v_b%{}) == 0 && $(v_stilltop) > $({:.17g}+v_dz)\" then \"jump SELF zonefull\"\n", s.blockBatches,
            P.zoneBottom);
    f.print("print           \"SINTERBED pour batch ${{b}} of {} atoms $(atoms) mass $(mass(all):%.9g) bed_top "
            "$(v_bedtop:%.9g) time $(time:%.9g) step $(step)\"\n",
            s.batches);
    std::vector<std::string> ends;
    if (P.targetHeight > 0) ends.push_back(fmt::format("$(v_bedtop) >= {:.17g}", P.targetHeight));
    if (P.targetMass > 0) ends.push_back(fmt::format("$(mass(all)) >= {:.17g}", P.targetMass * (1 - 1e-9)));
    if (P.targetCount > 0) ends.push_back(fmt::format("$(atoms) >= {}", P.targetCount));
    std::string cond;
    for (const auto& e : ends) cond += (cond.empty() ? "" : " || ") + e;
    f.print("if \"{}\" then \"jump SELF settle\"\n", cond);
    if (cad.batchesPerCheckpoint) printCheckpoint(f, "b", cad.batchesPerCheckpoint, "pour");
    f.print("next            b\njump            SELF pour\n");
    f.print("print           \"SINTERBED pour ran out of batches\"\n");
}

// The settle: after min_time, until the kinetic energy per particle and the fastest particle
// are below the recipe's thresholds, or max_time; then the bed's dump and the last restart.
void printSettleLoop(fmt::ostream& f, const Recipe& r, const Cadence& cad, const DeckStart& start, double timeStep)
{
    const SettleSpec& S = r.settle;
    const std::uint64_t settleChunk = cad.settleChunk;
    const std::uint64_t minChunks = static_cast<std::uint64_t>(std::ceil(S.minTime / (settleChunk * timeStep) - 1e-9));
    const std::uint64_t maxChunks =
        std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::ceil(S.maxTime / (settleChunk * timeStep) - 1e-9)));
    f.print("label           settle\nvariable        s loop {} {}\nlabel           settling\n",
            start.settling ? start.nextChunk : 1, maxChunks);
    f.print("run             {} post no\n", settleChunk);
    f.print("print           \"SINTERBED settle chunk ${{s}} of {} atoms $(atoms) ke $((ke+c_rke)/atoms:%.6g) vmax "
            "$(c_vmax:%.6g) time $(time:%.9g) step $(step)\"\n",
            maxChunks);
    f.print("if \"${{s}} >= {} && $((ke+c_rke)/atoms) < {:.17g} && $(c_vmax) < {:.17g}\" then \"jump SELF done\"\n",
            std::max<std::uint64_t>(1, minChunks), S.kineticEnergyPerParticle, S.maxSpeed);
    if (cad.chunksPerCheckpoint) printCheckpoint(f, "s", cad.chunksPerCheckpoint, "settle");
    f.print("next            s\njump            SELF settling\n");
    f.print("print           \"SINTERBED settle reached max_time\"\nlabel           done\n");
    f.print("print           \"SINTERBED done atoms $(atoms) time $(time:%.9g) step $(step)\"\n");
    f.print("write_dump      all custom bed.dump id type radius mass x y z vx vy vz omegax omegay omegaz modify sort id "
            "format float %.17g\n");
    f.print("write_restart   final.restart\njump            SELF finished\n");
    f.print("label           zonefull\nprint           \"SINTERBED the bed reached the pour zone at batch ${{b}}\"\n"
            "quit            3\nlabel           finished\n");
}

// The deck itself: from scratch (start.resume false) or from a checkpoint's restart file.
void writeDeckFile(const Recipe& r, const DeckSummary& s, const Cadence& cad, const std::filesystem::path& path,
                   const DeckStart& start)
{
    const auto sampler = r.sampler();
    const double dmax = sampler->maxDiameter(), dmin = sampler->minDiameter();
    auto f = fmt::output_file(path.string());
    printDeckStart(f, r, start, dmax);
    printContactModel(f, r, s.timeStep, dmin);
    printBedMeasures(f, r, start, dmax, cad.stepsPerBatch);
    printPourLoop(f, r, s, cad, start);
    printSettleLoop(f, r, cad, start, s.timeStep);
}

std::size_t countBatchFiles(const std::filesystem::path& dir)
{
    std::size_t n = 0;
    while (std::filesystem::exists(dir / "batches" / fmt::format("batch_{}.data", n + 1))) ++n;
    return n;
}

void setCadence(DeckSummary& s, const Cadence& cad, double timeStep, const std::filesystem::path& input)
{
    s.blockBatches = cad.blockBatches;
    s.input = input;
    s.batchInterval = cad.interval;
    s.stepsPerBatch = cad.stepsPerBatch;
    s.timeStep = timeStep;
}

} // namespace

DeckSummary writeLammpsDeck(const Recipe& r, double timeStep, const std::filesystem::path& dir)
{
    requireLammpsSupport(r);
    const Cadence cad = cadenceOf(r, timeStep);
    DeckSummary s = writeBatches(r, cad.interval, cad.blockBatches, dir);
    setCadence(s, cad, timeStep, dir / "in.pack");
    writeDeckFile(r, s, cad, s.input, DeckStart{});
    return s;
}

DeckSummary writeLammpsResumeDeck(const Recipe& r, double timeStep, const std::filesystem::path& dir,
                                  const DeckStart& start)
{
    requireLammpsSupport(r);
    const Cadence cad = cadenceOf(r, timeStep);
    DeckSummary s;
    s.batches = countBatchFiles(dir);
    setCadence(s, cad, timeStep, dir / "in.resume");
    if (s.batches == 0) throw DemError(fmt::format("{}: no batches/batch_1.data to resume the pour from", dir.string()));
    writeDeckFile(r, s, cad, s.input, start);
    return s;
}

std::optional<DeckStart> readCheckpoint(const std::filesystem::path& dir)
{
    std::ifstream in(dir / "checkpoint.txt");
    std::string phase, file;
    std::uint64_t k = 0;
    double dz = 0;
    if (!(in >> phase >> k >> dz >> file) || (phase != "pour" && phase != "settle") ||
        !std::filesystem::exists(dir / file))
        return std::nullopt;
    DeckStart st;
    st.resume = true;
    st.restartFile = file;
    st.dz = dz;
    st.settling = phase == "settle";
    (st.settling ? st.nextChunk : st.nextBatch) = k + 1;
    return st;
}

} // namespace sinterbed::dem::lammps
