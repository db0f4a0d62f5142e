// The DEM engine: particles, walls, contact models, neighbour search and a
// velocity-Verlet integrator. One step is
//   half kick, drift  ->  (re)build neighbour list if two particles may have
//   closed the skin between them (the box around all displacements since the
//   build has a diagonal beyond the skin) or one a wall's (it moved a whole
//   skin)  ->  forces  ->  half kick.
// Forces are summed per particle in a fixed order (its own block's rows in
// index order, then the block below's), so a run is bit-identical for any
// thread count.
#pragma once
#include "sinterbed/dem/contact/hertz_history.hpp"
#include "sinterbed/dem/contact/interaction.hpp"
#include "sinterbed/dem/contact/contact_family.hpp"
#include "sinterbed/dem/material.hpp"
#include "sinterbed/dem/neighbor/hierarchical_grid.hpp"
#include "sinterbed/dem/neighbor/neighbor_list.hpp"
#include "sinterbed/dem/particles.hpp"
#include "sinterbed/dem/shape/shape_model.hpp"
#include "sinterbed/dem/wall/wall.hpp"

#include <memory>
#include <string>
#include <vector>

namespace sinterbed::dem {

struct ContactStats {
    std::size_t particles = 0;
    std::size_t pairContacts = 0;    ///< overlapping particle pairs
    std::size_t wallContacts = 0;
    double coordination = 0;         ///< 2 pairContacts / particles
    double meanOverlap = 0, maxOverlap = 0; ///< m, over overlapping pairs
};

struct BlowUpLimits {
    double maxOverlapRatio = 0.3; ///< overlap / smaller radius
    double maxSpeed = 50.0;       ///< m/s
};

class DemSystem {
public:
    DemSystem();

    // ---- setup (before the first step)
    std::vector<Material> materials;
    InteractionTable interactions;
    std::unique_ptr<ShapeModel> shape;
    std::vector<std::unique_ptr<Wall>> walls;
    Vec3 gravity{0.0, 0.0, -9.81};
    double dt = 1e-5;
    double skin = 1e-3;               ///< Verlet skin (m)
    Vec3 domainLo{-1, -1, -1}, domainHi{1, 1, 1}; ///< leaving this box is a blow-up
    BlowUpLimits limits;
    int checkInterval = 50;           ///< steps between blow-up checks
    std::size_t parallelMin = 2000;   ///< below this many particles a thread team costs more than it saves
    /// When every interaction is hertz + history without rolling or adhesion, or every one
    /// is of the contact family (linear-size or hertz + history, one rolling law of
    /// constant-torque, elastic-plastic or none, force-fraction adhesion or none), run that
    /// fused force loop (the generic path's forces to rounding, same order of contributions;
    /// 1.3x faster on the quiet 2-core EPYC test machine, see dem/README.md).
    bool fusedKernel = true;
    /// In the fused loop, a bed of one radius, mass and material (checked exactly at each
    /// list build) takes R*, m* and the coefficients as constants instead of per pair.
    bool uniformFastPath = true;
    /// Whether the last list build found such a bed.
    bool uniformBed() const { return uniform_; }
    /// Which force loop the interactions run: "fused hertz-history", "fused linear-size family",
    /// "fused hertz family" or "generic" (the law-by-law path every law combination takes).
    std::string forceLoop();

    /// Fines engulfed by a much larger granule become part of it (dem/README.md,
    /// "Embedded fines"): when a particle at least minSizeRatio times larger
    /// overlaps a fine by overlapOfRadius of the fine's radius or more, the fine
    /// is removed and its mass, volume, momentum, angular momentum and liquid
    /// go to the larger one. Off by default.
    struct Embedding {
        bool enabled = false;
        double minSizeRatio = 4.0;
        double overlapOfRadius = 1.0;
        /// Steps between scans: a fine approaching at 1.6 m/s closes 0.03 of a 0.125 mm
        /// fine's radius per step at the full distribution's time step, so captures come
        /// within 0.3 radii of the threshold, and the scan (a pass over every list slot,
        /// a quarter of the run time when done every step) costs 1/10.
        int interval = 10;
    } embedding;
    std::uint64_t embeddedCount = 0; ///< fines embedded so far
    double embeddedMass = 0.0;       ///< kg

    /// Add a particle; mass and inertia follow from its material and the shape.
    std::uint32_t addParticle(std::uint16_t material, double radius, const Vec3& x, const Vec3& v = Vec3::Zero());

    // ---- running
    void step();
    /// steps calls of step(), to the bit, in fewer sweeps of the particle arrays.
    void run(std::uint64_t steps);
    void computeForces();               ///< also called once before the first step
    void rebuildNeighbors();
    void requestRebuild() { needRebuild_ = true; }
    /// The embedding pass (run by step() after the forces when embedding.enabled):
    /// merges engulfed fines into their hosts; returns how many.
    std::size_t embedEngulfedFines();

    // ---- state
    ParticleStore p;
    NeighborList nl;
    std::vector<double> wallHistory;     ///< per particle x wall x stride
    std::vector<std::uint8_t> wallActive; ///< per particle x wall
    double time = 0.0;
    std::uint64_t stepCount = 0;
    std::uint64_t rebuilds = 0;
    std::uint32_t nextId = 0;
    std::uint64_t particleSteps = 0;    ///< sum over steps of the particle count
    /// Wall-clock seconds spent in each part of step() (diagnostics, not checkpointed).
    struct PhaseTimes {
        double rebuild = 0, forces = 0, integrate = 0, checks = 0;
        /// Per thread of the force pass, the seconds spent on its contact blocks (not
        /// waiting at the pass's barriers); empty on one thread.
        std::vector<double> forceBusy;
        /// Mean over the slowest thread's busy time: 1 when the blocks are shared evenly.
        double forceBalance() const;
    } phaseTimes;

    // ---- diagnostics
    double kineticEnergy() const;       ///< translational + rotational, J
    double maxSpeed() const;
    ContactStats contactStats() const;
    double lastMaxOverlapRatio() const { return lastMaxOverlapRatio_; }
    std::size_t memoryBytes() const;
    int historyStride() const { return stride_; }
    /// Whether the last list build flagged particle i as able to reach wall w before the next
    /// one (meaningful while no rebuild is pending: particles added or embedded since are not in it).
    bool nearWall(std::size_t i, std::size_t w) const { return wallNear_.at(i * walls.size() + w) != 0; }
    /// Throws BlowUpError naming the likely cause; run by step() every checkInterval steps.
    void checkBlowUp() const;

private:
    void prepare();
    // prepare()'s steps (system.cpp): the interaction tables and the history stride,
    // which fused force loop the interactions allow, what a shaped bed cannot take,
    // and the walls' history stride and geometry.
    void prepareInteractionTables();
    void selectFusedLoops();
    void checkShapedBed() const;
    void prepareWallTables();
    // rebuildNeighbors()'s steps (system_neighbors.cpp), in the order it runs them.
    void checkNewWallInteractions() const;
    void sortSpatially(int team);
    void searchCandidatePairs();
    void fillListRows();
    void carryPairHistory(const NeighborList& old, std::size_t oldRows);
    void flagNearWalls();
    /// A particle of a shaped material (radius: its equal-volume one).
    std::uint32_t addShapedParticle(std::uint16_t material, double radius, const Vec3& x, const Vec3& v);
    /// The rigid-body rotation of every particle of a shaped bed: the closing and the opening
    /// half kick of the torque, and the free flight over dt, each where asked.
    void turnBodies(bool closingKick, bool openingKick, bool drift);
    /// Drops the particles marked in removed from every per-particle array and
    /// from the neighbour list, keeping the others' order and contact history.
    void compactRemoved(const std::vector<std::uint8_t>& removed);
    /// Before compactRemoved: the liquid of the removed particles' bridges goes back to the
    /// particles (a removed one's share to hostOf[it]).
    void returnBridgeLiquid(const std::vector<std::uint8_t>& removed, const std::vector<std::uint32_t>& hostOf);
    /// Wall-contact history and flags follow the particles: new k takes old order[k].
    void permuteWallContacts(const std::vector<std::uint32_t>& order);
    /// closingKickPending: the last step's closing half kick was deferred to this pass.
    void kickDrift(bool closingKickPending);
    void kick();
    /// One step; returns whether its closing half kick was deferred (only if mayDeferKick).
    bool advance(bool closingKickPending, bool mayDeferKick);
    void processBridgeEvents();
    void forceChunk(std::uint32_t i0, std::uint32_t i1, std::uint32_t blockEnd, ContactBatch& b,
                    const LawContext& ctx);
    void forceChunkHertzHistory(std::uint32_t i0, std::uint32_t i1, double& maxRatio);
    template <bool Uniform>
    void forceChunkHertzHistoryOf(std::uint32_t i0, std::uint32_t i1, double& maxRatio);
    /// The fused loop of the contact family (system_fused_family.cpp).
    void forceChunkFamily(std::uint32_t i0, std::uint32_t i1, double& maxRatio);
    template <FamilyNormal Normal, FamilyRolling Rolling, bool Adhesion>
    void forceChunkFamilyOf(std::uint32_t i0, std::uint32_t i1, double& maxRatio);
    /// At the last list build: every particle of one radius, mass and material (a
    /// monodisperse bead bed), so the fused loop takes R*, m* and the coefficients as constants.
    bool uniform_ = false;
    bool uniformKnown_ = false; ///< uniform_ holds for the particles as they are
    void detectUniformBed();
    double uniformRadius_ = 0, uniformMass_ = 0;
    std::uint16_t uniformInteraction_ = 0;
    /// Distance and direction to wall w, without virtual dispatch for planes and cylinders.
    inline double wallDistance(std::size_t w, const Vec3& x, Vec3& n) const;

    struct WallGeom {
        int kind = 2;             ///< 0 plane, 1 cylinder, 2 other (virtual call)
        Vec3 point, inward, towards; ///< plane
        double cx = 0, cy = 0, radius = 0; ///< cylinder
    };
    std::vector<WallGeom> wallGeom_;
    std::vector<HertzHistoryCoefficients> hhCoeffs_; ///< per interaction
    bool hertzHistoryAll_ = false;
    std::vector<ContactFamilyCoefficients> familyCoeffs_; ///< per interaction
    /// The family loop's spring constants, five per interaction: linear-size kn = [0] R* + [1]
    /// (a size modulus, or a given k), kt ratio [2], tangential damping [3], 2 beta [4];
    /// hertz E* [0], G* [1], damping [2], shear ratio [3].
    std::vector<double> familySprings_;
    bool familyAll_ = false, familyAdhesion_ = false;
    FamilyNormal familyNormal_ = FamilyNormal::LinearSize;
    FamilyRolling familyRolling_ = FamilyRolling::None;
    /// Owner-computes: thread t takes the blocks [ownerBlock_[t], ownerBlock_[t + 1]) in
    /// the force pass and their particles in the kicks, drift and body forces, so that a
    /// particle's arrays stay in one core's cache (dem/README.md, "Threads").
    std::vector<std::size_t> ownerBlock_;
    std::uint64_t ownerAtRebuild_ = ~std::uint64_t(0);
    /// What each particle receives from the rows of the block below its own, summed into
    /// p.f and p.t after the pass: a block writes only its own particles' forces and this
    /// buffer of the next block's, so neighbouring blocks run at once on different threads,
    /// and every particle adds the same terms in the same order on any number of threads.
    std::vector<Vec3> belowForce_, belowTorque_;
    /// The cut between the threads' runs balances the measured force time of their
    /// coarse z layers (dem/README.md, "Threads").
    /// Only where the work goes depends on it, never what is computed.
    std::vector<std::uint32_t> blockLayer_;    ///< coarse z layer of each block being timed
    std::vector<std::uint32_t> blockLayerNew_; ///< the same for the list just built
    std::vector<double> blockSeconds_;         ///< force time of each block since the last cut
    std::uint64_t blockTimedSteps_ = 0;
    std::vector<double> layerCost_;            ///< seconds per step of each z layer (smoothed), < 0 unknown
    void assignOwners(int nt);
    std::vector<double> blockCosts();
    /// Particle range [first, second) of thread t of nt (covers [0, n) whatever the blocks).
    std::pair<std::size_t, std::size_t> ownedParticles(int t, int nt) const;

    HierarchicalGrid grid_;
    /// Rebuild workspace, kept from one list rebuild to the next: a fresh allocation of
    /// these megabyte arrays every few steps faults its pages in anew, and on the
    /// 24,500-bead peer pour that took a third of the rebuild time (dem/README.md,
    /// "Rebuild workspace"). The spare list is the one before last, whose memory the
    /// next list reuses (the old list is needed while the new one takes its history).
    NeighborList spareList_;
    std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> found_; ///< pairs per chunk of rows of the candidate search
    std::vector<std::uint32_t> order_, rowFill_;
    ParticleStore::PermuteScratch permuteScratch_;
    /// The wall contacts that hold something, while permuteWallContacts moves them.
    std::vector<std::size_t> wallMovedTo_;
    std::vector<double> wallMovedHistory_;
    std::vector<std::uint8_t> wallMovedActive_;
    /// A list that lived this many steps or more was rebuilt rarely (a settled bed): the
    /// workspace is then given back instead of kept, as its memory would buy little time.
    static constexpr std::uint64_t kKeepWorkspaceSteps = 200;
    std::uint64_t lastRebuildStep_ = 0;
    void releaseRebuildWorkspace();
    std::vector<double> reachOfInteraction_;
    std::vector<std::vector<std::uint16_t>> wallInteraction_;
    std::vector<std::vector<std::uint8_t>> antisym_;
    std::vector<std::uint8_t> wallNear_;       ///< per particle x wall, set at list build
    std::vector<std::uint16_t> ppInteraction_; ///< [matA * nMat + matB]
    std::vector<ContactBatch> batches_;
    std::vector<std::vector<BridgeEvent>> events_;
    int stride_ = 0;
    int wallStride_ = 0; ///< stride_ times the most core corners of a shaped material (1 for spheres)
    double extra_ = 0;
    bool prepared_ = false;
    bool needRebuild_ = true;
    bool forcesValid_ = false;
    double maxDisp2_ = 0;   ///< largest |x - xAtBuild|^2
    double dispSpread2_ = 0; ///< squared diagonal of the box around all x - xAtBuild
    double lastMaxOverlapRatio_ = 0;
    std::size_t listRows_ = 0;

    friend void writeCheckpoint(const std::string&, const DemSystem&, const struct PourState&,
                                const struct RunMetadata&);
    friend double readCheckpoint(const std::string&, DemSystem&, struct PourState&, const std::string&);
};

} // namespace sinterbed::dem
