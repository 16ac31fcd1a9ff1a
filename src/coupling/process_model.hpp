#pragma once
// The coupled process model of the conical part (docs/README.md, the default process), assembled
// from a plain spec struct: the DEM slice (the half section with a symmetry wall on the axis, or
// the full section wall to wall; the chamber wall with the blank holder's inner round and face, the
// punch, the sheet's granule-side face as a deformable polyline, the bed) and the FE sheet (blank
// on the die face, die and holder as rigid tools). io maps the case onto CoupledSpec
// (io/coupled_from_case.hpp); nothing here reads files.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/vec2.hpp"
#include "coupling/bed_model.hpp"
#include "coupling/bed_state.hpp"
#include "coupling/flange_analysis.hpp"
#include "coupling/force_balance.hpp"
#include "coupling/ring_loads.hpp"
#include "coupling/sector_bed.hpp"
#include "coupling/slice_bed.hpp"
#include "coupling/stop_rules.hpp"
#include "dem/bed_generation.hpp"
#include "dem/dem_system.hpp"
#include "dem/progress.hpp"
#include "fe/conical_tooling.hpp"
#include "fe/sheet_solver.hpp"
#include "material/sheet_material.hpp"

namespace hgmf::coupling {

enum class CouplingScheme { concurrent, staggered };

/// The lattice bed's settling (the quick generator of the tests): numerical settings of the
/// method, not case keys.
struct LatticeSettling {
  /// Gravity raised by this factor while the lattice settles (the bed's own weight is tiny
  /// against its stiffness, so this only shortens the settling).
  double gravity_factor = 100.0;
  /// Settled: mean unbalanced over mean contact force below this (a bed under its own
  /// weight only; the stroke's first steps load it far more) and the walls carrying the
  /// weight within 2 %.
  double settle_ratio = 1e-2;
  long max_steps = 40000;  ///< per settling phase (raised, then real gravity)
};

/// The bed in the chamber.  No defaults for what the case sets: io builds it from bed.*
/// (io/coupled_from_case.hpp); the coupling adds the geometry (the container, the count).
struct BedParameters {
  double height_m{};  ///< bed height above the sheet before the stroke
  dem::Material particle{};
  /// The walls' stiffness (bed.wall_*) with the chamber wall's friction.  The sheet and the
  /// punch take the same stiffness with sheet_friction and the particle's friction; the
  /// symmetry wall on the axis is frictionless.
  dem::WallMaterial chamber_wall{};
  double sheet_friction{};  ///< bead-sheet
  /// Contact model, damping, gravity, time-step safety (the coupling sets the threads).
  dem::DemSettings dem{};
  /// Sizes (real diameters, number ratio, size amplification), seed, and the
  /// under-compaction's settings (layers, porosity, U_1, its damping and time step); the
  /// coupling sets the count and the container.  The lattice takes the sizes and the seed.
  dem::BedGenerationParams bed_generation{};
  /// How the chamber is filled: the multi-layer under-compaction method of Jiang, Konrad
  /// and Leroueil (2003) (docs/dem.md; about two minutes for the default case on one
  /// core), or a lattice settled under gravity (quicker, looser; docs/coupling.md).
  enum class Generation { lattice, under_compaction };
  Generation generation{};
  LatticeSettling lattice{};
  /// The planar section: half (axis to chamber wall, a frictionless symmetry wall on the
  /// axis) or full (chamber wall to chamber wall, twice the particles for the same depth).
  SliceSection section{};
  /// A bed estimated at more particles than this is refused (estimate_bed, validate).
  std::size_t max_particles{};

  /// The simulated diameters: real ones times the size amplification [m].
  [[nodiscard]] std::vector<double> diameters_m() const;
  /// |g| [m/s^2].
  [[nodiscard]] double gravity_m_per_s2() const noexcept { return -dem.gravity_m_per_s2.y; }
};

/// No defaults: io builds it (sheet.*, process.temperature, the punch speeds).
struct SheetParameters {
  material::SheetMaterial material{};
  int n_elements{};
  /// Thickness, temperature, thickness points and time scale from the case; the coupling
  /// adds the mass scaling and the damping.
  fe::SheetSolverSettings solver{};
};

/// No defaults (process.*).
struct ProcessParameters {
  double temperature_C{};
  double press_punch_speed_m_per_s{};      ///< the press (sets physical time)
  double simulated_punch_speed_m_per_s{};  ///< the simulation
  StopLimits limits{};
};

/// No defaults (coupling.*).
struct CouplingParameters {
  CouplingScheme scheme{};
  double stroke_increment_m{};        ///< staggered: dS
  double settle_ratio{};              ///< staggered: DEM settled below this
  long max_settle_steps{};            ///< staggered: per increment
  double fe_equilibrium_tolerance{};  ///< staggered: FE residual
  long max_fe_steps{};                ///< staggered: per increment
  double record_interval_m{};         ///< concurrent: a history row every this much stroke
  double stage_interval_m{};          ///< a saved stage (sheet.csv ...) every this much stroke
  /// Mass-proportional damping of the sheet as a fraction of its lowest membrane frequency
  /// (with the mass scaling) [-] (concurrent scheme).
  double sheet_damping_fraction{};
  double checkpoint_interval_s{};  ///< wall-clock seconds between checkpoints
  /// The flange's wrinkling in the holder clearance (docs/wrinkling.md).
  FlangeWrinklingModel flange_wrinkling{};
};

/// Which bed the coupled run puts in the chamber (docs/coupling.md).
enum class BedGeometry {
  slice,   ///< the planar slice of disks (BedParameters::section)
  sector,  ///< a sector of spheres (CoupledSpec::sector)
};

struct CoupledSpec {
  fe::ConicalToolingParameters tooling{};
  SheetParameters sheet{};
  BedParameters bed{};
  BedGeometry bed_geometry = BedGeometry::slice;
  /// The sphere bed's own settings, read for bed_geometry = sector only.
  SectorBedParameters sector{};
  ProcessParameters process{};
  CouplingParameters coupling{};
  int n_threads = 0;  ///< 0: OpenMP default
};

/// The fields of CoupledSpec that the coupling's own checks name (ParameterError); the
/// modules' structs inside it have their own validate() and fields.
enum class CoupledField {
  bed_height,
  particle_sizes,  ///< the diameters with their amplification
  chamber,         ///< the chamber's radius (the holder's inner radius)
  holder_gap,
  sheet_thickness,
  cone_depth,
  slice,
  max_particles,
  n_elements,
  press_punch_speed,
  simulated_punch_speed,
  target_forming_height,
  max_stroke,
  stroke_increment,
  record_interval,
  stage_interval,
  max_settle_steps,
  max_fe_steps,
  count
};

/// The bed the case asks for, before it is made: how many particles fill the slice and
/// about how much memory the run takes with them.
struct BedEstimate {
  std::size_t n_particles = 0;
  double memory_bytes = 0.0;
};

/// The count of the bed generation (under-compaction: the bed's solid area at the target
/// porosity over the mean particle area; lattice: the lattice sites in the slice) and the
/// memory (dem::estimated_bytes_per_particle).  Cheap: no particle is made.
[[nodiscard]] BedEstimate estimate_bed(const CoupledSpec& spec);

/// Throws ParameterError<CoupledField> for a set-up the coupling cannot build from valid
/// module structs: a bed lower than 5 particle diameters or higher than the chamber
/// allows, particles too wide for the chamber or small enough to slip under the holder, a
/// bed estimated above max_particles, a simulated punch slower than the press, non-positive
/// increments, a target deeper than the cone.  The module structs inside (tooling,
/// material, solver settings, DEM settings, materials, generation) are checked by their
/// own validate(), which io calls; build_process_model and run_coupled expect all of them
/// validated.
void validate(const CoupledSpec& spec);

/// validate()'s checks less those of the sector bed itself (validate_sector and its sphere
/// count against max_particles), for bed_geometry = sector where the caller has refused the
/// sector already (hgmf run refuses a sector its chamber cannot hold, io::run_sector_refusal)
/// and other commands, which do not make the run's bed, still need the rest checked.
void validate_except_sector_bed(const CoupledSpec& spec);

/// The assembled model.  Build with build_process_model (a generated bed) or
/// rebuild_process_model (particles from a checkpoint).  The bed sits behind the seam of
/// bed_model.hpp: the schemes and the run reach it only through `bed`.
struct ProcessModel {
  std::unique_ptr<BedModel> bed;
  std::unique_ptr<fe::SheetSolver> sheet;
  int die_tool = 0;
  int holder_tool = 0;
  double punch_start_y_m = 0.0;  ///< the punch face at stroke 0
  double chamber_radius_m = 0.0;
  double porosity = 0.0;         ///< of the generated bed
  double porosity_spread = 0.0;  ///< standard deviation over 5 height bands
  /// A sphere bed's bulk porosity at 0, 1, ... largest diameters from its walls, axis and
  /// top (dem::bulk_porosity_by_inset); empty for disks.
  std::vector<double> bulk_porosity_by_inset;
  long settling_steps = 0;
  bool bed_settled = true;  ///< the bed generation reached its settling criteria
  /// The under-compaction generation's report (its stages, their steps and times).
  std::optional<dem::BedReport> bed_report;
  fe::FacePolyline face;           ///< scratch: the sheet's face
  std::vector<Vec2> ring_loads_N;  ///< scratch: the bed's ring load per FE node

  /// The planar slice of disks, or nullptr where the bed is another kind: what only the
  /// slice has (its particle files, its checkpoint state) goes through this.
  [[nodiscard]] SliceBed* slice() noexcept { return dynamic_cast<SliceBed*>(bed.get()); }
  [[nodiscard]] const SliceBed* slice() const noexcept {
    return dynamic_cast<const SliceBed*>(bed.get());
  }
  /// The sphere bed, or nullptr for the slice.
  [[nodiscard]] const SectorBed* sector() const noexcept {
    return dynamic_cast<const SectorBed*>(bed.get());
  }
  /// The planar slice; throws std::logic_error where the bed is another kind (a caller
  /// that only a slice reaches).
  [[nodiscard]] SliceBed& slice_bed();
  [[nodiscard]] const SliceBed& slice_bed() const;
};

/// Fills the generation's container (bed_state.hpp: the chamber's side walls down to a
/// flat floor at the sheet's upper face) with a bed and settles it: by the multi-layer
/// under-compaction method (dem/bed_generation.hpp), or the particles' sizes drawn by
/// number ratio (seeded), laid on a triangular lattice of the largest diameter up to the
/// bed height, then settled under raised gravity and then normal gravity
/// (docs/coupling.md).  A sector of spheres (bed_geometry = sector):
/// generate_sector_bed_state.  Reads only what bed_inputs lists.  `progress` hears the
/// generation's stages; `interrupted` is polled at least every few hundred steps and stops
/// the generation with hgmf::Interrupted (a seeded bed generated again is the same).
[[nodiscard]] BedState generate_bed_state(const CoupledSpec& spec,
                                          const dem::ProgressCallback& progress = {},
                                          const dem::InterruptCheck& interrupted = {});

/// The run's model with `bed` in the chamber: the tools, the sheet and the walls built, the
/// particles put in (their stored order, ids, velocities and spins; no contact springs:
/// the first step finds the contacts afresh) and the punch placed on the bed; a sector's
/// sphere state by sector_model_for_state (its springs kept).  The one way from a bed to a
/// model, for a generated bed and a cached one alike.  Throws InputError for a bed of the
/// other geometry, or a sphere state the sector's system does not take.
[[nodiscard]] std::unique_ptr<ProcessModel> model_from_bed(const CoupledSpec& spec,
                                                           const BedState& bed);

/// The sector bed's own checks (validate calls it for bed_geometry = sector): throws
/// InputError for a sector angle outside (0, pi], a core that leaves no room for a bead
/// before the chamber wall, or a generation other than the lattice.
void validate_sector(const CoupledSpec& spec);

/// The lattice sites of the sector bed (sector_model.cpp): its sphere count.
[[nodiscard]] std::size_t sector_lattice_sites(const CoupledSpec& spec);

/// The spheres the under-compaction puts in the sector (sector_model.cpp): as many as fill
/// the bed height at SectorBedParameters::target_porosity (a volume porosity),
/// (1 - n) Theta / 2 (R^2 - r_core^2) h over the mean sphere volume by number ratio.
[[nodiscard]] double sector_under_compaction_spheres(const CoupledSpec& spec);

/// The model with a sector of spheres (bed_geometry = sector): the tools turned about the
/// axis, a seeded lattice settled under gravity in the chamber, the punch on it, the sheet.
/// Throws InputError for a generation other than the lattice.
[[nodiscard]] std::unique_ptr<ProcessModel> build_sector_model(
    const CoupledSpec& spec, const dem::ProgressCallback& progress = {},
    const dem::InterruptCheck& interrupted = {});

/// The sector's model for a checkpoint's state (checkpoint.cpp): its tools as
/// build_sector_model makes them (the under-compaction's parked platen included), the punch
/// at its start, the sheet on the saved time step; then the spheres' state and the punch's
/// height and speed put back.  The caller restores the sheet.  Throws InputError (from
/// dem::SphereSystem::restore_state) for a state of another system.
[[nodiscard]] std::unique_ptr<ProcessModel> sector_model_for_state(
    const CoupledSpec& spec, const dem::SphereSystemState& state, double punch_start_y_m,
    double punch_y_m, double punch_speed_m_per_s);

/// The sector bed's volume porosity in its bulk, at insets of 0 to 4 largest diameters
/// from the floor, the chamber, the axis (core or planes) and the top
/// (dem::bulk_porosity_by_inset in the run's sector container).
[[nodiscard]] std::vector<double> sector_bulk_porosity_by_inset(const CoupledSpec& spec,
                                                                const dem::SphereStore& spheres);

/// The sector's bed as the bed cache keeps it: build_sector_model, then its sphere system's
/// state right after a list rebuild (the punch on its top), with the porosity, the steps and
/// the generation's report.  model_from_bed makes the run's model of it by
/// sector_model_for_state, for a bed generated now and a cached one alike.
[[nodiscard]] BedState generate_sector_bed_state(const CoupledSpec& spec,
                                                 const dem::ProgressCallback& progress = {},
                                                 const dem::InterruptCheck& interrupted = {});

/// generate_bed_state, then model_from_bed (the slice and the sector alike).
[[nodiscard]] std::unique_ptr<ProcessModel> build_process_model(
    const CoupledSpec& spec, const dem::ProgressCallback& progress = {},
    const dem::InterruptCheck& interrupted = {});

/// The same model with the bed taken from `particles` (in their stored order) and the
/// punch at punch_y_m: the starting point of a resumed run.
[[nodiscard]] std::unique_ptr<ProcessModel> rebuild_process_model(
    const CoupledSpec& spec, const std::vector<ParticleRecord>& particles, double punch_start_y_m);

/// Copies the sheet's granule-side (+n) face into the bed's sheet wall.  velocities: the
/// face's own (concurrent) or zero (staggered: the frozen rigid wall).
void update_sheet_wall(ProcessModel& model, bool with_velocities);

/// The bed's contact forces on the sheet wall's vertices as ring loads on the FE nodes
/// (BedModel::sheet_ring_loads); returns their sum [N].
Vec2 apply_bed_loads(ProcessModel& model);

/// The axial forces of the model over the last step, as ring loads of the whole part [N]
/// (force_balance.hpp), without the bed's weight.
[[nodiscard]] ForceBalance measure_forces(ProcessModel& model);
/// The bed's weight as a ring load, sum m g 2 pi r [N].
[[nodiscard]] double bed_weight_N(const ProcessModel& model, double gravity_m_per_s2);
/// The beads whose centre lies below height y_m: below the die cone's tip they have left the
/// chamber.
[[nodiscard]] std::size_t beads_below_m(const ProcessModel& model, double y_m);

/// Sum of forces over an interval, for means that smooth the step-to-step noise of the bed.
struct ForceAccumulator {
  ForceBalance sum{};
  long n = 0;
  void add(const ForceBalance& sample) noexcept {
    sum.punch_N += sample.punch_N;
    sum.bed_on_sheet_N += sample.bed_on_sheet_N;
    sum.chamber_N += sample.chamber_N;
    sum.bed_weight_N += sample.bed_weight_N;
    sum.die_N += sample.die_N;
    sum.holder_N += sample.holder_N;
    sum.bed_on_free_sheet_N += sample.bed_on_free_sheet_N;
    sum.bed_on_backed_sheet_N += sample.bed_on_backed_sheet_N;
    sum.slice_punch_N_per_m += sample.slice_punch_N_per_m;
    sum.slice_sheet_N_per_m += sample.slice_sheet_N_per_m;
    sum.slice_chamber_N_per_m += sample.slice_chamber_N_per_m;
    sum.slice_bed_carried_N_per_m += sample.slice_bed_carried_N_per_m;
    ++n;
  }
  [[nodiscard]] ForceBalance mean() const noexcept {
    if (n == 0) return {};
    const double w = 1.0 / static_cast<double>(n);
    ForceBalance mean = sum;
    mean.punch_N *= w;
    mean.bed_on_sheet_N *= w;
    mean.chamber_N *= w;
    mean.bed_weight_N *= w;
    mean.die_N *= w;
    mean.holder_N *= w;
    mean.bed_on_free_sheet_N *= w;
    mean.bed_on_backed_sheet_N *= w;
    mean.slice_punch_N_per_m *= w;
    mean.slice_sheet_N_per_m *= w;
    mean.slice_chamber_N_per_m *= w;
    mean.slice_bed_carried_N_per_m *= w;
    return mean;
  }
};

}  // namespace hgmf::coupling
