#pragma once
// The run driver of `hgmf run`: builds the process model, advances it with the chosen
// coupling scheme (concurrent_scheme.hpp, staggered_scheme.hpp), records the history and
// the saved stages, checks the stop rules and the FLC, writes checkpoints through a
// callback, and resumes from one.  No files are touched here: io writes what the callbacks
// hand over (io/run_outputs.hpp).
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/vec2.hpp"
#include "coupling/force_balance.hpp"
#include "coupling/process_model.hpp"
#include "coupling/stop_rules.hpp"
#include "dem/progress.hpp"
#include "dem/spheres/sphere_store.hpp"
#include "flc/forming_limit_curve.hpp"

namespace hgmf::coupling {

/// One row of history.csv (docs/outputs.md columns first, then ours).
struct HistoryRow {
  double stroke_m = 0.0;
  double forming_height_m = 0.0;
  double punch_force_N = 0.0;  ///< whole axisymmetric part (ring loads), mean over the interval
  double flange_diameter_ratio = 1.0;
  double physical_time_s = 0.0;
  double max_flc_ratio = 0.0;
  double min_thickness_m = 0.0;
  double inertial_number = 0.0;
  double sheet_kinetic_to_internal = 0.0;
  ForceBalance balance{};
  // The flange's wrinkling (docs/wrinkling.md).
  double wrinkling_load_ratio = 0.0;          ///< >= 1: the flange wrinkles
  int wrinkle_waves = 0;                      ///< waves of the critical mode
  double wrinkle_height_max_m = 0.0;          ///< peak-to-peak, the largest over the flange
  double wrinkle_restraint_bending_N = 0.0;   ///< ring force of bending and unbending
  double wrinkle_restraint_friction_N = 0.0;  ///< ring force of friction on both tools
};

/// One element of a saved stage (a row of sheet.csv).
struct SheetRow {
  double initial_radius_m = 0.0;
  double r_m = 0.0;
  double z_m = 0.0;
  double arc_m = 0.0;
  double thickness_m = 0.0;
  double major_strain = 0.0;
  double minor_strain = 0.0;
  double eq_plastic_strain = 0.0;
  double flc_ratio = 0.0;
  double wrinkle_height_m = 0.0;  ///< peak-to-peak wrinkle height (0 off the flange)
  /// Through-thickness mean of sigma_33 (fe::ElementResult), <= 0 [Pa].
  double through_thickness_stress_Pa = 0.0;
  std::string zone;
};

struct Stage {
  int index = 0;
  double stroke_m = 0.0;
  double forming_height_m = 0.0;
  std::vector<SheetRow> sheet;
  std::vector<PressurePoint> pressure;
};

/// A contact line for force-chain pictures: particle centre to centre, or particle centre
/// to the wall contact point [m], and the normal force [N/m].
struct ContactLine {
  Vec2 from_m;
  Vec2 to_m;
  double force_N_per_m = 0.0;
};

/// The heavy per-stage data that is written once and not kept.
struct StageSnapshot {
  std::vector<ContactLine> contacts;
  struct Particle {
    Vec2 position_m;
    double radius_m;
    Vec2 velocity_m_per_s;
    double force_N_per_m;         ///< sum of its contacts' normal forces
    double mean_stress_Pa;        ///< its mean stress, half the trace of the average stress
    std::uint32_t id = 0;         ///< the DEM's particle id (stable over the run)
    double spin_rad_per_s = 0.0;  ///< angular velocity about the slice's normal
    Vec2 contact_force_N_per_m;   ///< resultant of its contact forces (without its weight)
  };
  std::vector<Particle> particles;
  /// Per sheet element (the order of Stage::sheet): the through-thickness mean stresses
  /// sigma_11 (meridional) and sigma_22 (hoop) [Pa].
  std::vector<double> meridional_stress_Pa;
  std::vector<double> hoop_stress_Pa;
  /// A sphere bed's spheres in stored order (empty for the slice), and how its sector is
  /// closed, for the copies drawn round the axis: Theta of the periodic faces, or 0 for the
  /// quadrant's two mirror planes.
  dem::SphereStore spheres;
  double sphere_periodic_sector_rad = 0.0;
};

struct Fracture {
  bool predicted = false;
  double forming_height_m = 0.0;
  double stroke_m = 0.0;
  double initial_radius_m = 0.0;
  std::string zone;
  /// The element's true strains (in the sheet's plane) when it reached the FLC: the strain
  /// path that tore it (minor / major: 1 equibiaxial, 0 plane strain, < 0 drawing).
  double major_strain = 0.0;
  double minor_strain = 0.0;
};

/// The first record point at which the flange wrinkled.
struct WrinklingOnset {
  bool predicted = false;
  double forming_height_m = 0.0;
  double stroke_m = 0.0;
  int waves = 0;
};

/// Everything the run accumulates; checkpointed whole.
struct RunRecord {
  double stroke_m = 0.0;
  double next_record_m = 0.0;
  double next_stage_m = 0.0;
  long dem_steps = 0;
  long fe_steps = 0;
  int n_increments = 0;
  double last_increment_strain_rate_per_s = 0.0;  ///< staggered: the last increment's physical rate
  double dem_seconds = 0.0;                       ///< wall-clock split (accumulated over resumes)
  double fe_seconds = 0.0;
  double other_seconds = 0.0;
  double bed_seconds = 0.0;  ///< generating and settling the bed
  double punch_force_max_N = 0.0;
  double max_inertial_number = 0.0;
  double max_balance_error = 0.0;        ///< largest |total_error| once H >= 1 mm
  double max_kinetic_to_internal = 0.0;  ///< of the sheet, once H >= 1 mm
  double porosity = 0.0;
  double porosity_spread = 0.0;
  Fracture fracture;
  WrinklingOnset wrinkling;
  double wrinkle_height_max_m = 0.0;  ///< the largest over the run
  std::string stop_reason;            ///< stop_reason_key, empty while running
  std::vector<HistoryRow> history;
  std::vector<Stage> stages;
};

/// What the caller learns while the run goes.
struct RunCallbacks {
  std::function<void(std::string_view line)> log;  ///< a line for run.log
  /// Called once, before anything else is handed out: when a checkpoint to resume from was
  /// read and its model restored (a refused checkpoint never gets here), or when a fresh
  /// run starts.
  std::function<void()> on_start;
  /// The bed generation's progress (fraction of the generation, its layer and stage).
  dem::ProgressCallback bed_progress;
  /// The bed cache (io/bed_cache.hpp): find_bed returns a stored bed of the spec's bed
  /// inputs, or nullopt (the bed is then generated), and may leave a line for the log in
  /// its argument (a damaged entry); store_bed keeps a generated bed and returns a line for
  /// the log.  Empty: no cache, the bed is generated.
  std::function<std::optional<BedState>(std::string& note)> find_bed;
  std::function<std::string(const BedState& bed)> store_bed;
  /// The stroke's progress: the fraction done towards the nearer of the stop limits
  /// (stroke, forming height) and the state ("stroke 12.00 mm  H 10.31 mm ...").
  dem::ProgressCallback progress;
  /// A new history row / a new stage (with all earlier ones in `record`).
  std::function<void(const RunRecord& record)> on_record;
  std::function<void(const RunRecord& record, const Stage& stage, const StageSnapshot& snapshot)>
      on_stage;
  /// Stage 0: the settled bed on the flat sheet before the stroke, once the bed is generated
  /// (not in `record`: the tables' stages start at 1; not again when a run is resumed past
  /// the bed generation).
  std::function<void(const Stage& stage, const StageSnapshot& snapshot)> on_settled;
  /// A checkpoint to be written atomically: the last record point's state, every
  /// coupling.checkpoint_interval of wall time and when the run is interrupted.
  std::function<void(const std::string& bytes)> on_checkpoint;
  /// Polled at least every 100 DEM steps, in the bed generation too: true asks the run to
  /// stop.  The run then hands the last record point's checkpoint to on_checkpoint (the
  /// stateless one while the bed is not complete) and returns RunStatus::interrupted.
  dem::InterruptCheck interrupt_requested;
};

/// What a checkpoint belongs to.  The caller computes it (io/case_fingerprint.hpp: a hash
/// of the whole resolved case with the program's and the checkpoint format's versions,
/// and the resolved case as text for the caller's messages); the run stores it in every
/// checkpoint and refuses a checkpoint whose fingerprint differs, and reads neither.
struct CheckpointIdentity {
  std::uint64_t fingerprint = 0;
  std::string description;
};

enum class RunStatus { finished, interrupted };

struct RunOutcome {
  RunStatus status = RunStatus::finished;
  /// Interrupted: in which phase ("during the bed generation", "during the stroke"), and
  /// the stroke of the checkpoint a resume continues from (0 when the bed must be made
  /// again).
  std::string interrupted_during;
  double resume_stroke_m = 0.0;
  RunRecord record;
  /// Where this invocation's bed came from: "generated", "reused" (the bed cache) or
  /// "checkpoint" (a resume); and the bed's cache key (bed_state.hpp), with or without a
  /// cache.
  std::string bed_source;
  std::string bed_cache_key;
  std::size_t n_particles = 0;
  int n_elements = 0;
  double wall_time_s = 0.0;  ///< this invocation
  double dem_time_step_s = 0.0;
  double fe_stable_step_s = 0.0;
  double time_scale = 1.0;
  double mass_scaling = 1.0;  ///< sheet mass with scaling over its physical mass
};

/// Runs (or, with `checkpoint`, resumes) the coupled simulation of a validated spec
/// (validate(), which io's make_coupled_spec calls); `identity` goes into every checkpoint
/// it hands out and must match the one in `checkpoint`.  Throws hgmf::InputError for a
/// checkpoint of another case (or damaged), hgmf::RunError when the model diverges.
[[nodiscard]] RunOutcome run_coupled(const CoupledSpec& spec, const flc::FormingLimitCurve& flc,
                                     const RunCallbacks& callbacks,
                                     const std::optional<std::string>& checkpoint = std::nullopt,
                                     const CheckpointIdentity& identity = {});

/// The forming height of the current sheet: depth of the lowest point of its lower face
/// below the die face (z = 0) [m].
[[nodiscard]] double forming_height_m(const fe::SheetSolver& sheet);

}  // namespace hgmf::coupling
