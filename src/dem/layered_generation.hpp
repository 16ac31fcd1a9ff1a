#pragma once
// The schedule of the multi-layer under-compaction method (Jiang, Konrad & Leroueil 2003,
// Computers and Geotechnics 30, 579-597), written once for every particle shape.  The
// disk bed (bed_generation.cpp) and the sector of spheres (spheres/sphere_bed_generation.cpp)
// each bind it with a small adapter, `Bed`, that answers for its own geometry:
//
//   std::size_t n_particles() const;
//   double solid_of(double diameter_m) const;        // a particle's area (2D) or volume (3D)
//   double cross_section() const;                    // the container's width [m] or area [m^2]
//   double placement_solid_fraction() const;         // of the zone a layer is placed in
//   double bed_top() const;                          // highest particle top (floor if empty)
//   void place_layer(Random&, std::span<const double> diameters, double zone_bottom_m,
//                    double zone_height_m, double max_diameter_m);   // adds the layer
//   void add_platen(double y_m, double max_diameter_m);  // temporary platen, facing down
//   double platen_y() const;
//   void move_platen(double velocity_y_m_per_s);     // drive the platen at this speed
//   void fix_platen();
//   std::size_t platen_contacts() const;
//   void remove_platen();
//   void use_generation_damping(double local_damping);   // local only, no dashpots
//   void use_generation_time_step(double safety);        // safety x the critical step
//   void restore_caller_settings();
//   void step(std::size_t n);  double settling_ratio() const;  std::size_t n_list_builds() const;
//   double time_step_s() const;  double contact_wave_speed_m_per_s() const;
//   double min_radius_m() const;  void stop_particles();
//   BedReport measure() const;  double weight_carried_fraction() const;
//
// Everything else (the layer counts, U_k, the platen's speed profile, the hold, the release,
// the final settling, the stage records, the progress shares) is this file's.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "dem/bed_generation.hpp"
#include "dem/progress.hpp"
#include "dem/random.hpp"

namespace hgmf::dem {

/// U_k of Jiang et al. (2003): falls linearly from U_1 at the bottom layer (0-based 0) to 0
/// at the top one; 0 for a single layer.
[[nodiscard]] inline double layer_under_compaction(const double bottom_under_compaction,
                                                   const std::size_t n_layers,
                                                   const std::size_t layer) noexcept {
  return n_layers > 1 ? bottom_under_compaction * static_cast<double>(n_layers - 1 - layer) /
                            static_cast<double>(n_layers - 1)
                      : 0.0;
}

namespace layered_generation_detail {

/// Shares of the generation for the progress display: layer k (0-based) costs about k + 1
/// (the steps are as many per layer, the particles in the system grow layer by layer), the
/// final settling about half the last layer; within a layer the compaction takes the first
/// 60 %, the hold the next 30 %, the release the rest.
class GenerationProgress {
 public:
  GenerationProgress(const ProgressCallback& progress, const std::size_t n_layers)
      : progress_(progress), n_layers_(n_layers) {
    const auto n = static_cast<double>(n_layers);
    total_ = 0.5 * n * (n + 1.0) + 0.5 * n;
  }
  /// `within`: the fraction done of the layer's stage, in [0, 1].
  void layer(const std::size_t layer, const BedStageKind kind, const double within) const {
    if (!progress_) return;
    const auto k = static_cast<double>(layer);
    const double before = 0.5 * k * (k + 1.0);
    const double share = k + 1.0;
    const double start = kind == BedStageKind::compaction ? 0.0
                         : kind == BedStageKind::hold     ? 0.6
                                                          : 0.9;
    const double width = kind == BedStageKind::compaction ? 0.6
                         : kind == BedStageKind::hold     ? 0.3
                                                          : 0.1;
    report(
        before + share * (start + width * std::clamp(within, 0.0, 1.0)),
        fmt::format("bed generation: layer {} of {}, {}", layer + 1, n_layers_, stage_name(kind)));
  }
  void final_settling(const double within) const {
    if (!progress_) return;
    const auto n = static_cast<double>(n_layers_);
    report(0.5 * n * (n + 1.0) + 0.5 * n * std::clamp(within, 0.0, 1.0),
           "bed generation: final settling under gravity");
  }

 private:
  void report(const double done, const std::string& what) const {
    report_progress(progress_, done / total_, what);
  }
  const ProgressCallback& progress_;
  std::size_t n_layers_;
  double total_ = 1.0;
};

/// Steps in one period 4 H / c of the lowest elastic mode of a bed of height H, with the
/// contact wave speed c of the bed.
template <class Bed>
std::size_t bed_period_steps(const Bed& bed, const double height_m) {
  return static_cast<std::size_t>(std::ceil(4.0 * std::max(height_m, 2.0 * bed.min_radius_m()) /
                                            bed.contact_wave_speed_m_per_s() / bed.time_step_s()));
}

inline std::size_t periods_to_steps(const double periods, const std::size_t period_steps) {
  return static_cast<std::size_t>(std::ceil(periods * static_cast<double>(period_steps)));
}

/// The generator's settling (run_until_settled's rule) in chunks of 100 steps, with the
/// caller's interrupt polled and `on_chunk(steps done)` told after each chunk.
template <class Bed, class OnChunk>
std::size_t settle(Bed& bed, const double ratio, const std::size_t max_steps,
                   const InterruptCheck& interrupted, const OnChunk& on_chunk) {
  constexpr std::size_t chunk = 100;
  std::size_t steps = 0;
  while (steps < max_steps) {
    stop_if_interrupted(interrupted, "during the bed generation");
    const std::size_t n = std::min(chunk, max_steps - steps);
    bed.step(n);
    steps += n;
    on_chunk(steps);
    if (bed.settling_ratio() < ratio) break;
  }
  return steps;
}

/// Measures one stage: steps, list builds and wall-clock time between construction and end().
template <class Bed>
class StageClock {
 public:
  StageClock(const Bed& bed, const std::size_t layer, const BedStageKind kind)
      : bed_(bed),
        layer_(layer),
        kind_(kind),
        builds_(bed.n_list_builds()),
        start_(std::chrono::steady_clock::now()) {}
  BedStageRecord end(const std::size_t n_steps) const {
    BedStageRecord record;
    record.layer = layer_;
    record.kind = kind_;
    record.n_particles = bed_.n_particles();
    record.n_steps = n_steps;
    record.n_list_builds = bed_.n_list_builds() - builds_;
    record.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    record.settling_ratio = bed_.settling_ratio();
    return record;
  }

 private:
  const Bed& bed_;
  std::size_t layer_;
  BedStageKind kind_;
  std::size_t builds_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace layered_generation_detail

/// Runs the whole generation on `bed` with the schedule of `params` (its counts, porosity
/// target, U_1, platen speeds, hold and settling bounds, seed; the container is the
/// adapter's).  See generate_bed for the stages and the interrupt.
template <class Bed>
BedReport run_layered_generation(Bed& bed, const BedGenerationParams& params,
                                 const ProgressCallback& progress,
                                 const InterruptCheck& interrupted) {
  using namespace layered_generation_detail;
  const double cross_section = bed.cross_section();
  const std::vector<double> diameters = particle_diameters(params, params.n_particles, params.seed);
  const double max_diameter = *std::max_element(diameters.begin(), diameters.end());
  Random random(params.seed ^ 0x5DEECE66DULL);
  // The generation's damping (local only) and time step; the caller's come back at the end.
  bed.use_generation_damping(params.local_damping);
  std::size_t steps = 0;
  std::vector<BedStageRecord> stages;
  double target_top = bed.bed_top();
  std::size_t placed = 0;
  const std::size_t n_layers = params.n_layers;
  const GenerationProgress shown(progress, n_layers);
  const double floor_y = target_top;
  for (std::size_t layer = 0; layer < n_layers; ++layer) {
    shown.layer(layer, BedStageKind::compaction, 0.0);
    const std::size_t end = params.n_particles * (layer + 1) / n_layers;
    double solid = 0.0;
    for (std::size_t k = placed; k < end; ++k) solid += bed.solid_of(diameters[k]);
    const double under_compaction =
        layer_under_compaction(params.bottom_under_compaction, n_layers, layer);
    const double layer_porosity = params.target_porosity * (1.0 + under_compaction);
    target_top += solid / ((1.0 - layer_porosity) * cross_section);
    // Random sequential placement at a loose solid fraction above the bed.
    const double zone_bottom = bed.n_particles() > 0 ? bed.bed_top() : floor_y;
    // The placement takes well under a second per layer (the cell grid): one poll suffices.
    stop_if_interrupted(interrupted, "during the bed generation");
    const double zone_height =
        solid / (bed.placement_solid_fraction() * cross_section) + max_diameter;
    bed.place_layer(random, std::span(diameters).subspan(placed, end - placed), zone_bottom,
                    zone_height, max_diameter);
    placed = end;
    // The platen comes down from just above the highest particle of the new layer to the
    // layer's target top, then holds.
    const double start_y = bed.bed_top() + 0.05 * max_diameter;
    bed.add_platen(start_y, max_diameter);
    bed.move_platen(-params.platen_speed_m_per_s);
    bed.use_generation_time_step(params.time_step_safety);
    const double dt = bed.time_step_s();
    // Full speed down to slow_down_diameters above the target, then a speed falling in
    // proportion to the distance left, down to platen_final_speed: the layer jams at a
    // low strain rate and the platen stops without a shock.
    const double slow_zone = params.slow_down_diameters * max_diameter;
    const auto platen_speed = [&](const double remaining) {
      return std::clamp(params.platen_speed_m_per_s * remaining / slow_zone,
                        params.platen_final_speed_m_per_s, params.platen_speed_m_per_s);
    };
    const double travel = std::max(start_y - target_top, 0.0);
    std::size_t layer_steps = 0;
    StageClock compaction_clock(bed, layer, BedStageKind::compaction);
    while (bed.platen_y() > target_top && layer_steps < params.max_steps_per_stage) {
      stop_if_interrupted(interrupted, "during the bed generation");
      const double remaining = bed.platen_y() - target_top;
      const double speed = platen_speed(remaining);
      bed.move_platen(-speed);
      // Chunks of up to 100 steps, never past the target.
      const auto chunk =
          static_cast<std::size_t>(std::clamp(std::floor(remaining / (speed * dt)), 1.0, 100.0));
      bed.step(chunk);
      layer_steps += chunk;
      const double done = travel > 0.0 ? 1.0 - (bed.platen_y() - target_top) / travel : 1.0;
      shown.layer(layer, BedStageKind::compaction, done);
    }
    stages.push_back(compaction_clock.end(layer_steps));
    bed.fix_platen();
    // The hold: until the layer is quasi-static under the platen (hold_settled_ratio), at
    // most max_hold_periods.  See BedGenerationParams for why the hold is bounded.
    const StageClock hold_clock(bed, layer, BedStageKind::hold);
    const std::size_t max_hold_steps =
        periods_to_steps(params.max_hold_periods, bed_period_steps(bed, target_top - floor_y));
    const std::size_t hold_steps =
        settle(bed, params.hold_settled_ratio, max_hold_steps, interrupted,
               [&](const std::size_t steps_done) {
                 shown.layer(layer, BedStageKind::hold,
                             static_cast<double>(steps_done) / static_cast<double>(max_hold_steps));
               });
    stages.push_back(hold_clock.end(hold_steps));
    layer_steps += hold_steps;
    // Unload slowly: a platen pulled away at once would let the compacted layer spring up
    // and throw its top particles (gravity takes milliseconds, i.e. 1e4-1e5 steps, to
    // bring them back).  Raise it until nothing touches it, then stop the bed.
    bed.move_platen(params.platen_release_speed_m_per_s);
    const StageClock release_clock(bed, layer, BedStageKind::release);
    std::size_t release_steps = 0;
    shown.layer(layer, BedStageKind::release, 0.0);
    for (std::size_t k = 0; k < params.max_steps_per_stage; k += 10) {
      if (k % 100 == 0) stop_if_interrupted(interrupted, "during the bed generation");
      bed.step(10);
      release_steps += 10;
      if (bed.platen_contacts() == 0) break;
    }
    stages.push_back(release_clock.end(release_steps));
    layer_steps += release_steps;
    bed.remove_platen();
    bed.stop_particles();
    steps += layer_steps;
    shown.layer(layer, BedStageKind::release, 1.0);
  }
  // Under gravity alone the contact forces are small and the ratio falls slowly; the bed
  // is already at rest (stopped after the last layer), so a bounded settle suffices.
  const StageClock final_clock(bed, n_layers, BedStageKind::final_settling);
  const std::size_t max_final_steps = periods_to_steps(
      params.max_final_settle_periods, bed_period_steps(bed, bed.bed_top() - floor_y));
  const std::size_t final_steps = settle(
      bed, params.settled_ratio, max_final_steps, interrupted, [&](const std::size_t steps_done) {
        shown.final_settling(static_cast<double>(steps_done) /
                             static_cast<double>(max_final_steps));
      });
  stages.push_back(final_clock.end(final_steps));
  steps += final_steps;
  shown.final_settling(1.0);
  BedReport report = bed.measure();
  report.n_steps = steps;
  report.final_settling_ratio = bed.settling_ratio();
  report.weight_carried_fraction = bed.weight_carried_fraction();
  report.stages = std::move(stages);
  bed.restore_caller_settings();
  return report;
}

}  // namespace hgmf::dem
