#pragma once
// The coupled process model of the conical part (spec section 4), assembled from a plain
// spec struct: the DEM slice (the half section with a symmetry wall on the axis, or the
// full section wall to wall; the chamber wall with the blank holder's inner round and face,
// the punch, the sheet's granule-side face as a deformable polyline, the bed) and the FE
// sheet (blank on the die face, die and holder as rigid tools).
// io maps the case onto CoupledSpec (io/coupled_from_case.hpp); nothing here reads files.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/vec2.hpp"
#include "coupling/flange_analysis.hpp"
#include "coupling/force_balance.hpp"
#include "coupling/ring_loads.hpp"
#include "coupling/stop_rules.hpp"
#include "dem/dem_system.hpp"
#include "fe/conical_tooling.hpp"
#include "fe/sheet_solver.hpp"
#include "material/sheet_material.hpp"

namespace hgmf::coupling {

enum class CouplingScheme { concurrent, staggered };

/// The source's medium (spec section 2): real diameters 0.117, 0.125, 0.140 mm amplified
/// 2.5 times, number ratio 1 : 2 : 1.
inline constexpr std::array<double, 3> source_number_ratio{1.0, 2.0, 1.0};
[[nodiscard]] std::vector<double> source_diameters_m();

struct BedParameters {
  double height_m = 0.060;  ///< bed height above the sheet before the stroke (assumed)
  /// Simulated diameters (real diameter x size amplification) and their number ratio.
  std::vector<double> diameters_m = source_diameters_m();
  std::vector<double> number_ratio =
      std::vector<double>(source_number_ratio.begin(), source_number_ratio.end());
  dem::Material particle{};
  dem::ContactModel contact_model = dem::LinearModel{};
  dem::DampingParams damping{};
  double wall_normal_stiffness_N_per_m2 = 2.5e8;
  double wall_shear_stiffness_N_per_m2 = 1.0e8;
  double chamber_wall_friction = 0.15;  ///< (assumed)
  double sheet_friction = 0.15;         ///< bead-sheet (assumed)
  double gravity_m_per_s2 = 9.81;
  std::uint64_t seed = 1;
  double time_step_safety = 0.2;  ///< DEM step over the critical step
  /// Bed generation: gravity raised by this factor while the lattice settles (the bed's
  /// own weight is tiny against its stiffness, so this only shortens the settling).
  double settling_gravity_factor = 100.0;
  /// Settled: mean unbalanced over mean contact force below this (a bed under its own
  /// weight only; the stroke's first steps load it far more).
  double settle_ratio = 1e-2;
  long max_settling_steps = 40000;  ///< per settling phase (raised, then real gravity)
  /// How the chamber is filled: the multi-layer under-compaction method of Jiang, Konrad
  /// and Leroueil (2003) (spec section 2; about two minutes for the default case on one
  /// core), or a lattice settled under gravity (quicker, looser; docs/coupling.md).
  enum class Generation { lattice, under_compaction };
  Generation generation = Generation::under_compaction;
  /// The planar section: half (axis to chamber wall, a frictionless symmetry wall on the
  /// axis) or full (chamber wall to chamber wall, twice the particles for the same depth).
  SliceSection section = SliceSection::half;
  std::size_t n_layers = 6;               ///< under-compaction layers
  double bottom_under_compaction = 0.10;  ///< U_1 of Jiang et al. (2003)
  double target_porosity = 0.18;          ///< 2D (area) porosity aimed at by the layers
};

struct SheetParameters {
  material::SheetMaterial material{};
  int n_elements = 250;
  int n_thickness_points = 7;
};

struct ProcessParameters {
  double temperature_C = 250.0;
  double press_punch_speed_m_per_s = 1e-3;     ///< the press (sets physical time)
  double simulated_punch_speed_m_per_s = 0.5;  ///< the simulation
  StopLimits limits{};
};

struct CouplingParameters {
  CouplingScheme scheme = CouplingScheme::concurrent;
  double stroke_increment_m = 0.5e-3;      ///< staggered: dS
  double settle_ratio = 1e-3;              ///< staggered: DEM settled below this
  long max_settle_steps = 20000;           ///< staggered: per increment
  double fe_equilibrium_tolerance = 1e-3;  ///< staggered: FE residual
  long max_fe_steps = 200000;              ///< staggered: per increment
  double record_interval_m = 0.25e-3;      ///< concurrent: a history row every this much stroke
  double stage_interval_m = 5e-3;          ///< a saved stage (sheet.csv ...) every this much stroke
  /// Mass-proportional damping of the sheet as a fraction of its lowest membrane frequency
  /// (with the mass scaling) [-] (concurrent scheme).
  double sheet_damping_fraction = 0.1;
  double checkpoint_interval_s = 60.0;  ///< wall-clock seconds between checkpoints
  /// The flange's wrinkling in the holder clearance (docs/wrinkling.md).
  FlangeWrinklingModel flange_wrinkling = FlangeWrinklingModel::restraint;
};

struct CoupledSpec {
  fe::ConicalToolingParameters tooling{};
  SheetParameters sheet{};
  BedParameters bed{};
  ProcessParameters process{};
  CouplingParameters coupling{};
  int n_threads = 0;  ///< 0: OpenMP default
};

/// Throws hgmf::InputError for a set-up that cannot be built: the tooling checks of
/// fe::validate (blank smaller than the die opening, gap thinner than the sheet ...), a bed
/// that does not fit the chamber (too low, particles too wide for the chamber, fewer than
/// one size), speeds, counts.
void validate(const CoupledSpec& spec);

/// A particle as the checkpoint stores it.
struct ParticleRecord {
  Vec2 position_m;
  Vec2 velocity_m_per_s;
  double spin_rad_per_s = 0.0;
  double radius_m = 0.0;
  dem::ParticleId id = 0;
};

/// The assembled model.  Build with build_process_model (a generated bed) or
/// rebuild_process_model (particles from a checkpoint).
struct ProcessModel {
  dem::DemSystem dem;
  std::unique_ptr<fe::SheetSolver> sheet;
  dem::MaterialIndex bed_material = 0;
  SliceSection section = SliceSection::half;
  std::optional<dem::WallId> axis_wall;  ///< the symmetry wall (half section only)
  /// Chamber wall, holder round and holder face: at x = +R, and in the full section its
  /// mirror image at x = -R.
  std::vector<dem::WallId> chamber_walls;
  dem::WallId punch_wall = 0;
  /// The sheet's face: FE node k is vertex sheet_axis_vertex + k (x = +r) and, in the full
  /// section, also vertex sheet_axis_vertex - k (x = -r).
  dem::WallId sheet_wall = 0;
  std::size_t sheet_axis_vertex = 0;
  int die_tool = 0;
  int holder_tool = 0;
  double punch_start_y_m = 0.0;  ///< the punch face at stroke 0
  double chamber_radius_m = 0.0;
  /// The slice's width: the chamber radius (half section) or diameter (full) [m].
  [[nodiscard]] double slice_width_m() const noexcept {
    return section == SliceSection::full ? 2.0 * chamber_radius_m : chamber_radius_m;
  }
  double porosity = 0.0;         ///< of the generated bed
  double porosity_spread = 0.0;  ///< standard deviation over 5 height bands
  long settling_steps = 0;
  bool bed_settled = true;            ///< the bed generation reached its settling criteria
  fe::FacePolyline face;              ///< scratch: the sheet's face
  fe::FacePolyline face_across_axis;  ///< scratch: the face over the slice's width
};

/// A polyline of the half section (x >= 0, its first vertex on the axis) over the whole
/// section: itself (half), or its mirror image through the axis walked towards the axis,
/// then itself, the axis vertex shared (full).  Positions and velocities alike (both mirror
/// as (x, y) -> (-x, y)).  The one place where the full section's geometry is made.
void across_section(SliceSection section, std::span<const Vec2> half, std::vector<Vec2>& whole);

/// The sheet wall's segment of element `element` on side +1 (x = +r) or -1 (x = -r, full
/// section only; the half section has side +1 only).
[[nodiscard]] std::size_t sheet_wall_segment(const ProcessModel& model, int element, int side);

/// Builds the tools, the sheet and the walls, fills the chamber with a bed and settles it,
/// and places the punch on the bed.  Bed: the particles' sizes drawn by number ratio
/// (seeded), laid on a triangular lattice of the largest diameter up to the bed height,
/// then settled under raised gravity and then normal gravity (an interim generator until
/// the DEM's multi-layer under-compaction lands; docs/coupling.md).
[[nodiscard]] std::unique_ptr<ProcessModel> build_process_model(const CoupledSpec& spec);

/// The same model with the bed taken from `particles` (in their stored order) and the
/// punch at punch_y_m: the starting point of a resumed run.
[[nodiscard]] std::unique_ptr<ProcessModel> rebuild_process_model(
    const CoupledSpec& spec, const std::vector<ParticleRecord>& particles, double punch_start_y_m);

/// Copies the sheet's granule-side (+n) face into the DEM sheet wall.  velocities: the
/// face's own (concurrent) or zero (staggered: the frozen rigid wall).
void update_sheet_wall(ProcessModel& model, bool with_velocities);

/// The DEM contact forces on the sheet wall's vertices as ring loads on the FE nodes
/// (ring_loads.hpp); returns their sum [N].
Vec2 apply_bed_loads(ProcessModel& model);

/// The axial forces of the model over the last step, as ring loads of the whole part [N]
/// (force_balance.hpp), without the bed's weight.
[[nodiscard]] ForceBalance measure_forces(const ProcessModel& model);
/// The bed's weight as a ring load, sum m g 2 pi r [N].
[[nodiscard]] double bed_weight_N(const ProcessModel& model, double gravity_m_per_s2);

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
    mean.slice_punch_N_per_m *= w;
    mean.slice_sheet_N_per_m *= w;
    mean.slice_chamber_N_per_m *= w;
    mean.slice_bed_carried_N_per_m *= w;
    return mean;
  }
};

}  // namespace hgmf::coupling
