#include "sinterbed/cfd/particle_bed.hpp"
#include "stored_shapes.hpp"

#include "sinterbed/dem/io/bed_file.hpp"
#include "sinterbed/dem/io/hdf5_file.hpp"
#include "sinterbed/dem/shape/body_samples.hpp"
#include "sinterbed/granulation/sauter_mean.hpp"

#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace sinterbed::coupling {

namespace {
std::array<double, 3> triple(const dem::Vec3& v) { return {v.x(), v.y(), v.z()}; }
}  // namespace

std::vector<BodyShape> bodyShapes(const std::vector<dem::StoredShape>& stored)
{
    std::vector<BodyShape> out;
    for (const auto& shape : stored) {
        BodyShape body;
        for (const auto& v : shape.coreVertices) body.coreVertices.push_back(triple(v));
        body.rounding = shape.rounding;
        body.sphericity = shape.sphericity;
        body.boundingRadius = shape.boundingRadius;
        out.push_back(std::move(body));
    }
    return out;
}

double ParticleBed::sauterDiameter() const
{
    std::vector<double> diameter(radius.size());
    for (std::size_t i = 0; i < radius.size(); ++i) diameter[i] = 2 * radius[i];
    return granulation::sauterMeanOfSample(diameter);
}

ParticleBed readParticleBed(const std::string& path)
{
    if (!std::filesystem::exists(path)) throw std::runtime_error("bed file " + path + " does not exist");
    // The DEM's reader refuses every impossible bed (schema, sizes, non-finite values, a bed
    // outside its pot) with a message naming the file.
    const dem::StoredBed s = dem::readBedFile(path);
    ParticleBed bed;
    bed.schema = s.schema;
    const std::size_t n = s.particles.size();
    bed.radius = s.particles.radius;
    bed.material = s.particles.material;
    bed.position.reserve(n);
    bed.velocity.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        bed.position.push_back(triple(s.particles.x[i]));
        bed.velocity.push_back(triple(s.particles.v[i]));
    }
    for (const auto& q : s.orientation) bed.orientation.push_back({q.w(), q.x(), q.y(), q.z()});
    bed.shapes = bodyShapes(s.shapes);
    bed.bedHeight = s.report.bedHeight;
    bed.porosityOverall = s.report.porosityOverall;
    bed.potDiameter = s.potDiameter;
    if (!(std::isfinite(bed.bedHeight) && bed.bedHeight > 0) ||
        !(std::isfinite(bed.porosityOverall) && bed.porosityOverall > 0 && bed.porosityOverall < 1))
        throw std::runtime_error("bed file " + path + ": its /report has no usable bed_height and porosity_overall "
                                 "(run `sinterbed analyse " + path + " --update` to write them)");
    return bed;
}

std::vector<std::array<double, 3>> bodySamplePoints(const BodyShape& body, int count)
{
    dem::ConvexCore core;
    for (const auto& v : body.coreVertices) core.vertices.emplace_back(v[0], v[1], v[2]);
    std::vector<std::array<double, 3>> out;
    for (const dem::Vec3& p : dem::bodySamples(core, body.rounding, body.boundingRadius, count)) out.push_back(triple(p));
    return out;
}

void writeParticleForces(const std::string& path, const std::string& bedPath,
                         const std::vector<std::array<double, 3>>& force, double time)
{
    {
        auto f = dem::H5File::create(path);
        f.attr("/", "schema", std::string("sinterbed-particle-forces/1"));
        f.attr("/", "bed_file", bedPath);
        f.attr("/", "time", time);
        f.group("/particles");
        std::vector<double> flat;
        flat.reserve(3 * force.size());
        double total[3] = {0, 0, 0};
        for (const auto& F : force) {
            for (int k = 0; k < 3; ++k) {
                flat.push_back(F[k]);
                total[k] += F[k];
            }
        }
        f.write("/particles/drag_force", flat, 3);
        f.attr("/particles", "total_drag_force_x", total[0]);
        f.attr("/particles", "total_drag_force_y", total[1]);
        f.attr("/particles", "total_drag_force_z", total[2]);
        f.close(); // written to path.tmp and renamed: a reader never sees half a file
    }
}

}  // namespace sinterbed::coupling
