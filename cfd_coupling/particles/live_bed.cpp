#include "sinterbed/cfd/live_bed.hpp"
#include "stored_shapes.hpp"

#include "sinterbed/dem/bed_analysis.hpp"
#include "sinterbed/dem/io/bed_file.hpp"
#include "sinterbed/dem/pour/pour_settle.hpp"
#include "sinterbed/dem/recipe.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace sinterbed::coupling {

struct LiveBed::Impl {
    dem::Recipe recipe;
    dem::DemSystem sys;
    dem::PourState pour;
    std::string bedFile;
    std::vector<BodyShape> shapes; // a shaped bed's bodies, per material (empty for spheres)
    std::vector<std::uint32_t> ids;  // snapshot row -> particle id (the bed file's order)
    std::unordered_map<std::uint32_t, std::size_t> rowOfId;

    std::vector<std::size_t> indexOfRows() const
    {
        // The DEM re-sorts particles for locality; find each row's current index.
        std::vector<std::size_t> at(ids.size());
        for (std::size_t i = 0; i < sys.p.size(); ++i) at[rowOfId.at(sys.p.id[i])] = i;
        return at;
    }
};

LiveBed::LiveBed(const std::string& bedFile, const std::string& checkpointFile, int threads) : impl_(new Impl)
{
    if (threads > 0) omp_set_num_threads(threads);
    Impl& m = *impl_;
    m.bedFile = bedFile;
    dem::StoredBed stored;
    try {
        stored = dem::readBedFile(bedFile);
    } catch (const std::exception& e) {
        throw std::runtime_error(std::string("live DEM bed: ") + e.what());
    }
    try {
        m.recipe = dem::parseRecipe(stored.recipeText, bedFile + " (its stored recipe)");
        dem::buildSystem(m.recipe, m.sys);
        dem::readCheckpoint(checkpointFile, m.sys, m.pour, m.recipe.text);
    } catch (const std::exception& e) {
        throw std::runtime_error("live DEM bed from " + checkpointFile + ": " + e.what());
    }
    // Rows in the bed file's order, which is the particle order at the end of the pack.
    const std::vector<std::uint32_t>& fileIds = stored.particles.id;
    if (fileIds.size() != m.sys.p.size())
        throw std::runtime_error("bed file " + bedFile + " has " + std::to_string(fileIds.size()) +
                                 " particles, its checkpoint " + checkpointFile + " " + std::to_string(m.sys.p.size()));
    m.ids = fileIds;
    m.shapes = bodyShapes(stored.shapes);
    for (std::size_t k = 0; k < m.ids.size(); ++k) m.rowOfId[m.ids[k]] = k;
    for (std::size_t i = 0; i < m.sys.p.size(); ++i)
        if (!m.rowOfId.count(m.sys.p.id[i]))
            throw std::runtime_error("particle id " + std::to_string(m.sys.p.id[i]) + " of " + checkpointFile +
                                     " is not in " + bedFile);
    m.sys.p.fExt.assign(m.sys.p.size(), dem::Vec3::Zero());
}

LiveBed::~LiveBed() = default;

std::size_t LiveBed::size() const { return impl_->ids.size(); }
double LiveBed::timeStep() const { return impl_->sys.dt; }
double LiveBed::time() const { return impl_->sys.time; }

ParticleBed LiveBed::snapshot() const
{
    const Impl& m = *impl_;
    const auto at = m.indexOfRows();
    ParticleBed b;
    const std::size_t n = at.size();
    b.position.resize(n);
    b.velocity.resize(n);
    b.radius.resize(n);
    b.material.resize(n);
    // a shaped granule's radius is its bounding ball's in the DEM, its equal-volume one here
    const std::vector<double> radius = m.sys.p.equalVolumeRadii();
    const bool shaped = m.sys.p.oriented();
    if (shaped) {
        b.orientation.resize(n);
        b.shapes = m.shapes;
    }
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t i = at[k];
        b.position[k] = {m.sys.p.x[i].x(), m.sys.p.x[i].y(), m.sys.p.x[i].z()};
        b.velocity[k] = {m.sys.p.v[i].x(), m.sys.p.v[i].y(), m.sys.p.v[i].z()};
        b.radius[k] = radius[i];
        b.material[k] = m.sys.p.material[i];
        if (shaped) {
            const auto& q = m.sys.p.orientation[i];
            b.orientation[k] = {q.w(), q.x(), q.y(), q.z()};
        }
    }
    const dem::BedReport rep = dem::analyseBed(m.sys.p, 0.0, 0.0, 0.5 * m.recipe.potDiameter, 0.0);
    b.bedHeight = rep.bedHeight;
    b.porosityOverall = rep.porosityOverall;
    b.schema = "sinterbed-bed/1 (live)";
    return b;
}

void LiveBed::setExternalForces(const std::vector<std::array<double, 3>>& force)
{
    Impl& m = *impl_;
    if (force.size() != m.ids.size())
        throw std::runtime_error("setExternalForces: " + std::to_string(force.size()) + " forces for " +
                                 std::to_string(m.ids.size()) + " particles");
    const auto at = m.indexOfRows();
    for (std::size_t k = 0; k < at.size(); ++k) {
        const auto& F = force[k];
        if (!std::isfinite(F[0]) || !std::isfinite(F[1]) || !std::isfinite(F[2]))
            throw std::runtime_error("setExternalForces: non-finite force on particle " + std::to_string(m.ids[k]));
        m.sys.p.fExt[at[k]] = dem::Vec3(F[0], F[1], F[2]);
    }
    m.sys.computeForces();  // the next half kick sees the new force
}

AdvanceReport LiveBed::advance(double seconds)
{
    Impl& m = *impl_;
    const auto t0 = std::chrono::steady_clock::now();
    std::unordered_map<std::uint32_t, dem::Vec3> start;
    start.reserve(m.sys.p.size());
    for (std::size_t i = 0; i < m.sys.p.size(); ++i) start[m.sys.p.id[i]] = m.sys.p.x[i];
    const auto steps = static_cast<std::uint64_t>(std::max(1.0, std::round(seconds / m.sys.dt)));
    m.sys.run(steps);
    AdvanceReport r;
    r.steps = steps;
    r.simulatedTime = steps * m.sys.dt;
    double sumDz = 0, sumVolume = 0, sumVolumeMoved = 0;
    const std::vector<double> radius = m.sys.p.equalVolumeRadii(); // a shaped granule's own volume
    for (std::size_t i = 0; i < m.sys.p.size(); ++i) {
        const dem::Vec3 d = m.sys.p.x[i] - start.at(m.sys.p.id[i]);
        const double rad = radius[i], volume = rad * rad * rad;
        r.maxDisplacement = std::max(r.maxDisplacement, d.norm());
        sumDz += d.z();
        sumVolume += volume;
        sumVolumeMoved += volume * d.norm();
    }
    r.meanDisplacementZ = sumDz / std::max<std::size_t>(1, m.sys.p.size());
    r.skeletonDisplacement = sumVolume > 0 ? sumVolumeMoved / sumVolume : 0.0;
    r.kineticEnergy = m.sys.kineticEnergy();
    r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

void LiveBed::writeBed(const std::string& path) const
{
    const Impl& m = *impl_;
    const dem::BedReport rep = dem::analyseBed(m.sys.p, 0.0, 0.0, 0.5 * m.recipe.potDiameter, 0.0);
    dem::RunMetadata meta{m.recipe.text, m.bedFile, m.recipe.seed, 0.0, omp_get_max_threads()};
    dem::writeBedHdf5(path, m.sys, rep, m.sys.contactStats(), meta);
}

}  // namespace sinterbed::coupling
