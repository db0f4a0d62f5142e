// Outputs of a pour: the bed as HDF5 (schema in dem/README.md) with its XDMF
// description for ParaView, and checkpoints that restart bit-exactly. (The
// particle VTP files are io/vtp_writer.hpp's.)
#pragma once
#include "sinterbed/dem/bed_analysis.hpp"
#include "sinterbed/dem/pour/pour_settle.hpp"
#include "sinterbed/dem/system.hpp"

#include <optional>
#include <string>

namespace sinterbed::dem {

struct RunMetadata {
    std::string recipeText;
    std::string recipePath;
    std::uint64_t seed = 0;
    double wallSeconds = 0; ///< of the whole pack, every resumed part included
    int threads = 1;
    bool settled = true; ///< the settle ended on its thresholds (not by reaching max_time)
};

/// Schema "sinterbed-bed/1": /particles/{id,material,radius,position,velocity,
/// angular_velocity,liquid}, /report/{radial_porosity,axial_porosity} and
/// attributes on / and /report. Written to PATH.tmp and renamed (H5File::close), so a
/// failed write (a full disk) leaves an earlier PATH as it was and throws DemError
/// naming PATH and the system's reason.
void writeBedHdf5(const std::string& path, const DemSystem& sys, const BedReport& rep, const ContactStats& cs,
                  const RunMetadata& meta);

/// What a bed file holds: the particles' ids, materials, radii, positions and velocities
/// (their other fields are zero), the recipe (empty if absent), the pot its [pot] table
/// names (empty where the recipe names none), the code version that wrote it, and the
/// report stored with it: a value that is absent or unreadable is NaN (sauterDiameter in
/// beds written before it was stored), a profile that is, empty.
/// A material's granule body at equal-volume diameter 1, in its principal frame: a granule of
/// equal-volume radius r is this body scaled by 2 r, turned by its orientation and moved to
/// its position.
struct StoredShape {
    std::vector<Vec3> coreVertices;
    double rounding = 0.5;
    double sphericity = 1;
    double boundingRadius = 0.5;
    /// principal moments of inertia over the mass, ascending (NaN in files without them)
    Vec3 principalInertiaPerMass = Vec3::Constant(NAN);
};

struct StoredBed {
    ParticleStore particles; ///< radius: the equal-volume radius of a shaped granule
    /// A bed of shaped granules: each one's orientation (body to world) and each material's
    /// body; both empty for a bed of spheres.
    std::vector<Eigen::Quaterniond> orientation;
    std::vector<StoredShape> shapes;
    std::string schema;
    std::string recipeText;
    std::string codeVersion;
    std::optional<double> potDiameter, potHeight; ///< m
    BedReport report;
};

/// Read a bed file: the one reader of schema "sinterbed-bed/1", for `sinterbed analyse`,
/// the CFD coupling (coupling::readParticleBed) and the live bed alike. Throws DemError
/// naming the file and what is wrong, before anything else is done with the bed, for: a
/// file that is missing, truncated or not HDF5; another schema (naming both); a missing
/// /particles dataset among id, material, radius, position, velocity; /particles datasets
/// of different lengths; no particles; a radius that is not positive and finite; a
/// position or velocity that is not finite (naming the particle and the value); a
/// degenerate bed (the spheres' volume exceeds the box around them: all at one point);
/// a stored recipe whose [pot] diameter or height is not a number in the range a pack recipe
/// allows (naming the field and the value); and, where the stored recipe names the pot, a
/// particle that does not fit it (checkBedFitsPot). A shaped bed's orientation that is not a
/// unit quaternion, and a material of its granules without a body under /shapes (or one that
/// is no rounded body at unit size), are refused as well.
StoredBed readBedFile(const std::string& path);

/// Throws DemError (naming PATH, the particle and the numbers) for a particle whose
/// diameter is not smaller than the pot's, that lies wholly outside the pot's radius
/// (its centre farther from the axis than the wall by more than its radius: soft
/// contacts press particles into the wall a little), wholly below the floor z = 0 or,
/// with a pot height, wholly above the pot's top.
void checkBedFitsPot(const ParticleStore& particles, double potDiameter, std::optional<double> potHeight,
                     const std::string& path);

/// Replace the bed analysis in a bed file's /report (bed height, diameters,
/// porosities, first minimum, both profiles) by REP, keeping everything else
/// (contact statistics, wall time, settled, the particles); marks /report with
/// reanalysed_by = this code version. Written to a copy that is flushed, closed and
/// renamed over the file (a link's target), so an error (a full disk, a read-only
/// file) leaves the file as it was.
void updateBedReport(const std::string& path, const BedReport& rep);

/// The whole pack's wall time stored in a bed file (/report wall_time, every resumed
/// part included). Throws DemError for a file without it.
double bedPackWallTime(const std::string& path);

/// The complete state (particles, neighbour list with contact history, wall
/// history, pour state and generator), with a checksum over every dataset.
/// Written to PATH.tmp and renamed, so a crash never leaves half a file.
void writeCheckpoint(const std::string& path, const DemSystem& sys, const PourState& pour, const RunMetadata& meta);

/// Restore into a system already built from the same recipe. Refuses (DemError
/// with the reason) a file that is not a sinterbed checkpoint, is truncated or
/// corrupted (checksum), or was written from a different recipe. Returns the
/// pack's wall time up to the checkpoint (0 for one written before it was
/// stored), for a resumed pack to carry on counting.
double readCheckpoint(const std::string& path, DemSystem& sys, PourState& pour, const std::string& recipeText);

} // namespace sinterbed::dem
