#include "dem/bed_generation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <span>
#include <utility>

#include <fmt/format.h>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "dem/random.hpp"

namespace hgmf::dem {

namespace {

/// Area of a disk below height y: r^2 (asin(h/r) + pi/2) + h sqrt(r^2 - h^2), h = y - y_c.
double disk_area_below(const double y, const double centre_y, const double radius) noexcept {
  const double h = std::clamp(y - centre_y, -radius, radius);
  return radius * radius * (std::asin(h / radius) + 0.5 * pi) +
         h * std::sqrt(std::max(radius * radius - h * h, 0.0));
}

bool overlaps_walls(const DemSystem& system, const Vec2 centre, const double radius) {
  for (const Wall& wall : system.walls()) {
    if (!wall.active) continue;
    for (std::size_t s = 0; s < wall.n_segments(); ++s) {
      if (norm2(wall_closest_point(wall, s, centre).point_m - centre) < radius * radius) {
        return true;
      }
    }
  }
  return false;
}

/// Random sequential addition of one layer's disks in a zone above the bed: each disk at a
/// uniformly random spot where it overlaps neither the walls nor the disks placed before
/// it, tried 2000 times, then the zone grows by a fifth.  Returns the centres in the order
/// of `diameters`.  The disks are found through a grid of cells a little wider than the
/// largest disk (the margin covers the rounding of the cell index): every disk that can
/// overlap a new one is in its cell or a neighbouring one, so the placements, and the
/// random draws, are those of checking every disk.
std::vector<Vec2> place_layer(const DemSystem& system, Random& random,
                              const std::span<const double> diameters, const double x_min,
                              const double x_max, const double zone_bottom, double zone_height,
                              const double max_diameter) {
  std::vector<Vec2> centres;
  centres.reserve(diameters.size());
  const double cell = max_diameter * (1.0 + 1e-6);
  const auto n_x = static_cast<std::size_t>(std::ceil((x_max - x_min) / cell)) + 1;
  std::size_t n_y = 0;
  std::vector<std::int64_t> head;  // the last disk put in each cell, -1 for none
  std::vector<std::int64_t> next;  // per disk: the one put before it in its cell
  const auto cell_of = [&](const Vec2 point) {
    const auto cx = static_cast<std::size_t>(
        std::clamp((point.x - x_min) / cell, 0.0, static_cast<double>(n_x - 1)));
    const auto cy = static_cast<std::size_t>(
        std::clamp((point.y - zone_bottom) / cell, 0.0, static_cast<double>(n_y - 1)));
    return std::pair{cx, cy};
  };
  const auto insert = [&](const std::size_t q) {
    const auto [cx, cy] = cell_of(centres[q]);
    next[q] = head[cy * n_x + cx];
    head[cy * n_x + cx] = static_cast<std::int64_t>(q);
  };
  const auto make_grid = [&]() {
    n_y = static_cast<std::size_t>(std::ceil(zone_height / cell)) + 1;
    head.assign(n_x * n_y, -1);
    next.assign(diameters.size(), -1);
    for (std::size_t q = 0; q < centres.size(); ++q) insert(q);
  };
  const auto free_of_disks = [&](const Vec2 centre, const double radius) {
    const auto [cx, cy] = cell_of(centre);
    for (std::size_t y = cy > 0 ? cy - 1 : 0; y <= std::min(cy + 1, n_y - 1); ++y) {
      for (std::size_t x = cx > 0 ? cx - 1 : 0; x <= std::min(cx + 1, n_x - 1); ++x) {
        for (std::int64_t q = head[y * n_x + x]; q >= 0; q = next[static_cast<std::size_t>(q)]) {
          const auto other = static_cast<std::size_t>(q);
          const double reach = radius + 0.5 * diameters[other];
          if (norm2(centres[other] - centre) < reach * reach) return false;
        }
      }
    }
    return true;
  };
  make_grid();
  for (std::size_t k = 0; k < diameters.size(); ++k) {
    const double radius = 0.5 * diameters[k];
    bool done = false;
    while (!done) {
      for (int attempt = 0; attempt < 2000 && !done; ++attempt) {
        const Vec2 centre{random.uniform(x_min + radius, x_max - radius),
                          random.uniform(zone_bottom + radius, zone_bottom + zone_height - radius)};
        if (!overlaps_walls(system, centre, radius) && free_of_disks(centre, radius)) {
          centres.push_back(centre);
          insert(k);
          done = true;
        }
      }
      if (!done) {
        zone_height *= 1.2;  // crowded: give the layer more room
        make_grid();
      }
    }
  }
  return centres;
}

/// The generator's settling (run_until_settled's rule) in chunks of 100 steps, with the
/// caller's interrupt polled and `on_chunk(steps done)` told after each chunk.
template <class OnChunk>
std::size_t settle(DemSystem& system, const double ratio, const std::size_t max_steps,
                   const InterruptCheck& interrupted, const OnChunk& on_chunk) {
  constexpr std::size_t chunk = 100;
  std::size_t steps = 0;
  while (steps < max_steps) {
    stop_if_interrupted(interrupted, "during the bed generation");
    const std::size_t n = std::min(chunk, max_steps - steps);
    system.step(n);
    steps += n;
    on_chunk(steps);
    if (system.settling_ratio() < ratio) break;
  }
  return steps;
}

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

/// Zeroes all velocities and spins (the end of a quasi-static generation stage).
void stop_particles(DemSystem& system) {
  ParticleStore& p = system.edit_particles();
  std::fill(p.velocity_m_per_s.begin(), p.velocity_m_per_s.end(), Vec2{});
  std::fill(p.spin_rad_per_s.begin(), p.spin_rad_per_s.end(), 0.0);
}

/// Steps in one period 4 H / c of the lowest elastic mode of a bed of height H, with the
/// contact wave speed c = d_min sqrt(k_max / m_min) = d_min / recommended_time_step_s(1).
std::size_t bed_period_steps(const DemSystem& system, const double height_m) {
  const ParticleStore& p = system.particles();
  const double min_radius = *std::min_element(p.radius_m.begin(), p.radius_m.end());
  const double wave_speed = 2.0 * min_radius / system.recommended_time_step_s(1.0);
  return static_cast<std::size_t>(
      std::ceil(4.0 * std::max(height_m, 2.0 * min_radius) / wave_speed / system.time_step_s()));
}

std::size_t periods_to_steps(const double periods, const std::size_t period_steps) {
  return static_cast<std::size_t>(std::ceil(periods * static_cast<double>(period_steps)));
}

double bed_top(const DemSystem& system, const double floor_y) {
  double top = floor_y;
  const ParticleStore& p = system.particles();
  for (std::size_t k = 0; k < p.size(); ++k) top = std::max(top, p.position_m[k].y + p.radius_m[k]);
  return top;
}

/// Measures one stage: steps, list builds and wall-clock time between construction and end().
class StageClock {
 public:
  StageClock(const DemSystem& system, const std::size_t layer, const BedStageKind kind)
      : system_(system),
        layer_(layer),
        kind_(kind),
        builds_(system.n_list_builds()),
        start_(std::chrono::steady_clock::now()) {}
  BedStageRecord end(const std::size_t n_steps) const {
    BedStageRecord record;
    record.layer = layer_;
    record.kind = kind_;
    record.n_particles = system_.particles().size();
    record.n_steps = n_steps;
    record.n_list_builds = system_.n_list_builds() - builds_;
    record.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    record.settling_ratio = system_.settling_ratio();
    return record;
  }

 private:
  const DemSystem& system_;
  std::size_t layer_;
  BedStageKind kind_;
  std::size_t builds_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

const char* stage_name(const BedStageKind kind) noexcept {
  switch (kind) {
    case BedStageKind::compaction:
      return "compaction";
    case BedStageKind::hold:
      return "hold";
    case BedStageKind::release:
      return "release";
    case BedStageKind::final_settling:
      return "final settling";
  }
  return "?";
}

double disk_area_between(const double y0_m, const double y1_m, const double centre_y_m,
                         const double radius_m) noexcept {
  return disk_area_below(y1_m, centre_y_m, radius_m) - disk_area_below(y0_m, centre_y_m, radius_m);
}

std::vector<double> particle_diameters(const BedGenerationParams& params, const std::size_t n,
                                       const std::uint64_t seed) {
  if (params.real_diameters_m.empty() ||
      params.real_diameters_m.size() != params.number_ratio.size()) {
    throw InputError("bed generation: one number ratio per diameter");
  }
  const double total = std::accumulate(params.number_ratio.begin(), params.number_ratio.end(), 0.0);
  std::vector<double> diameters;
  double cumulative = 0.0;
  for (std::size_t c = 0; c < params.real_diameters_m.size(); ++c) {
    cumulative += params.number_ratio[c];
    // Counts by rounding the cumulative share: they add up to n exactly.
    const auto upto =
        static_cast<std::size_t>(std::llround(cumulative / total * static_cast<double>(n)));
    while (diameters.size() < upto) {
      diameters.push_back(params.size_amplification * params.real_diameters_m[c]);
    }
  }
  Random random(seed);
  for (std::size_t k = diameters.size(); k > 1; --k) {
    const auto other =
        std::min(static_cast<std::size_t>(random.uniform() * static_cast<double>(k)), k - 1);
    std::swap(diameters[k - 1], diameters[other]);
  }
  return diameters;
}

BedReport measure_bed(const DemSystem& system, const double x_min_m, const double x_max_m,
                      const double floor_y_m, const std::size_t n_bands) {
  BedReport report;
  const ParticleStore& p = system.particles();
  report.n_particles = p.size();
  report.bed_top_m = bed_top(system, floor_y_m);
  double max_diameter = 0.0;
  for (const double r : p.radius_m) max_diameter = std::max(max_diameter, 2.0 * r);
  // The rough top surface is left out: bands reach up to one diameter below the top.
  const double top = std::max(report.bed_top_m - max_diameter, floor_y_m);
  const double width = x_max_m - x_min_m;
  const double band_height =
      (top - floor_y_m) / static_cast<double>(std::max<std::size_t>(n_bands, 1));
  std::vector<double> solid(n_bands, 0.0);
  for (std::size_t k = 0; k < p.size(); ++k) {
    for (std::size_t b = 0; b < n_bands; ++b) {
      const double y0 = floor_y_m + band_height * static_cast<double>(b);
      solid[b] += disk_area_between(y0, y0 + band_height, p.position_m[k].y, p.radius_m[k]);
    }
  }
  const double band_area = width * band_height;
  double total_solid = 0.0;
  for (std::size_t b = 0; b < n_bands; ++b) {
    report.band_porosity.push_back(1.0 - solid[b] / band_area);
    total_solid += solid[b];
  }
  report.porosity = 1.0 - total_solid / (band_area * static_cast<double>(n_bands));
  double variance = 0.0;
  for (const double value : report.band_porosity) {
    variance += (value - report.porosity) * (value - report.porosity);
  }
  report.porosity_spread =
      std::sqrt(variance / static_cast<double>(std::max<std::size_t>(n_bands, 1)));
  return report;
}

void validate(const BedGenerationParams& params) {
  using Field = BedGenerationField;
  const auto require = [](const bool ok, const Field field, const std::string& what) {
    if (!ok) throw ParameterError<Field>(field, what);
  };
  require(!params.real_diameters_m.empty(), Field::diameters, "no particle diameter given");
  for (const double d : params.real_diameters_m)
    require(d > 0.0 && std::isfinite(d), Field::diameters,
            fmt::format("a particle diameter must be > 0 m, got {}", d));
  require(params.number_ratio.size() == params.real_diameters_m.size(), Field::number_ratio,
          fmt::format("{} number ratios for {} diameters: one each", params.number_ratio.size(),
                      params.real_diameters_m.size()));
  for (const double ratio : params.number_ratio)
    require(ratio > 0.0 && std::isfinite(ratio), Field::number_ratio,
            fmt::format("a number ratio must be > 0, got {}", ratio));
  require(params.size_amplification > 0.0 && std::isfinite(params.size_amplification),
          Field::size_amplification,
          fmt::format("the size amplification must be > 0, got {}", params.size_amplification));
  require(params.n_layers > 0, Field::n_layers, "at least one layer is needed");
  require(params.target_porosity > 0.0 && params.target_porosity < 1.0, Field::target_porosity,
          fmt::format("the target porosity must be in (0, 1), got {}", params.target_porosity));
  require(params.bottom_under_compaction >= 0.0 &&
              params.target_porosity * (1.0 + params.bottom_under_compaction) < 1.0,
          Field::bottom_under_compaction,
          fmt::format("the lowest layer's porosity {} x (1 + {}) must stay below 1",
                      params.target_porosity, params.bottom_under_compaction));
  require(params.time_step_safety > 0.0 && params.time_step_safety <= 1.0, Field::time_step_safety,
          fmt::format("the time-step safety must be in (0, 1], got {}", params.time_step_safety));
  require(params.local_damping >= 0.0 && params.local_damping < 1.0, Field::local_damping,
          fmt::format("the local damping must be in [0, 1), got {}", params.local_damping));
}

BedReport generate_bed(DemSystem& system, const MaterialIndex material,
                       const BedGenerationParams& params, const ProgressCallback& progress,
                       const InterruptCheck& interrupted) {
  if (params.n_layers == 0 || params.n_particles == 0 || !(params.x_max_m > params.x_min_m)) {
    throw InputError("bed generation: needs particles, layers and a container width");
  }
  const double width = params.x_max_m - params.x_min_m;
  const std::vector<double> diameters = particle_diameters(params, params.n_particles, params.seed);
  const double max_diameter = *std::max_element(diameters.begin(), diameters.end());
  Random random(params.seed ^ 0x5DEECE66DULL);
  const Material& body = system.materials().at(material);
  WallMaterial platen_material;
  platen_material.normal_stiffness_N_per_m2 = body.normal_stiffness_N_per_m2;
  platen_material.shear_stiffness_N_per_m2 = body.shear_stiffness_N_per_m2;
  platen_material.friction = 0.0;  // the temporary platen only pushes down
  // The generation's damping (local only) and time step; the caller's come back at the end.
  const DampingParams caller_damping = system.settings().damping;
  const double caller_time_step_s = system.time_step_s();
  DampingParams generation_damping;
  generation_damping.local_damping = params.local_damping;
  generation_damping.normal_damping_ratio = 0.0;
  generation_damping.shear_damping_ratio = 0.0;
  generation_damping.dashpot_tension_cutoff = caller_damping.dashpot_tension_cutoff;
  system.set_damping(generation_damping);
  std::size_t steps = 0;
  std::vector<BedStageRecord> stages;
  double target_top = params.floor_y_m;
  std::size_t placed = 0;
  const std::size_t n_layers = params.n_layers;
  const GenerationProgress shown(progress, n_layers);
  for (std::size_t layer = 0; layer < n_layers; ++layer) {
    shown.layer(layer, BedStageKind::compaction, 0.0);
    const std::size_t end = params.n_particles * (layer + 1) / n_layers;
    double solid_area = 0.0;
    for (std::size_t k = placed; k < end; ++k)
      solid_area += 0.25 * pi * diameters[k] * diameters[k];
    // Jiang et al. (2003): U_k falls linearly from U_1 at the bottom to 0 at the top.
    const double under_compaction = n_layers > 1 ? params.bottom_under_compaction *
                                                       static_cast<double>(n_layers - 1 - layer) /
                                                       static_cast<double>(n_layers - 1)
                                                 : 0.0;
    const double layer_porosity = params.target_porosity * (1.0 + under_compaction);
    target_top += solid_area / ((1.0 - layer_porosity) * width);
    // Random sequential placement at a loose solid fraction above the bed.
    const double zone_bottom =
        system.particles().size() > 0 ? bed_top(system, params.floor_y_m) : params.floor_y_m;
    // The placement takes well under a second per layer (the cell grid): one poll suffices.
    stop_if_interrupted(interrupted, "during the bed generation");
    const double zone_height =
        solid_area / (params.placement_solid_fraction * width) + max_diameter;
    const std::vector<Vec2> layer_centres =
        place_layer(system, random, std::span(diameters).subspan(placed, end - placed),
                    params.x_min_m, params.x_max_m, zone_bottom, zone_height, max_diameter);
    for (std::size_t q = 0; q < layer_centres.size(); ++q) {
      system.add_particle(layer_centres[q], 0.5 * diameters[placed + q], material);
    }
    placed = end;
    // The platen comes down from above the layer to the layer's target top, then holds.
    // The platen starts just above the highest particle of the new layer.
    const double start_y = bed_top(system, params.floor_y_m) + 0.05 * max_diameter;
    Wall platen = make_segment_wall({params.x_min_m - max_diameter, start_y},
                                    {params.x_max_m + max_diameter, start_y}, platen_material);
    platen.drive = WallDrive::velocity;
    platen.velocity_m_per_s = {0.0, -params.platen_speed_m_per_s};
    const WallId platen_id = system.add_wall(platen);
    system.set_time_step(system.recommended_time_step_s(params.time_step_safety));
    const double dt = system.time_step_s();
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
    StageClock compaction_clock(system, layer, BedStageKind::compaction);
    while (system.wall(platen_id).vertices_m[0].y > target_top &&
           layer_steps < params.max_steps_per_stage) {
      stop_if_interrupted(interrupted, "during the bed generation");
      const double remaining = system.wall(platen_id).vertices_m[0].y - target_top;
      const double speed = platen_speed(remaining);
      system.wall(platen_id).velocity_m_per_s = {0.0, -speed};
      // Chunks of up to 100 steps, never past the target.
      const auto chunk =
          static_cast<std::size_t>(std::clamp(std::floor(remaining / (speed * dt)), 1.0, 100.0));
      system.step(chunk);
      layer_steps += chunk;
      const double done =
          travel > 0.0 ? 1.0 - (system.wall(platen_id).vertices_m[0].y - target_top) / travel : 1.0;
      shown.layer(layer, BedStageKind::compaction, done);
    }
    stages.push_back(compaction_clock.end(layer_steps));
    system.wall(platen_id).drive = WallDrive::fixed;
    system.wall(platen_id).velocity_m_per_s = {};
    // The hold: until the layer is quasi-static under the platen (hold_settled_ratio), at
    // most max_hold_periods.  See BedGenerationParams for why the hold is bounded.
    const StageClock hold_clock(system, layer, BedStageKind::hold);
    const std::size_t max_hold_steps = periods_to_steps(
        params.max_hold_periods, bed_period_steps(system, target_top - params.floor_y_m));
    const std::size_t hold_steps =
        settle(system, params.hold_settled_ratio, max_hold_steps, interrupted,
               [&](const std::size_t steps_done) {
                 shown.layer(layer, BedStageKind::hold,
                             static_cast<double>(steps_done) / static_cast<double>(max_hold_steps));
               });
    stages.push_back(hold_clock.end(hold_steps));
    layer_steps += hold_steps;
    // Unload slowly: a platen pulled away at once would let the compacted layer spring up
    // and throw its top particles (gravity takes milliseconds, i.e. 1e4-1e5 steps, to
    // bring them back).  Raise it until nothing touches it, then stop the bed.
    system.wall(platen_id).drive = WallDrive::velocity;
    system.wall(platen_id).velocity_m_per_s = {0.0, params.platen_release_speed_m_per_s};
    const StageClock release_clock(system, layer, BedStageKind::release);
    std::size_t release_steps = 0;
    shown.layer(layer, BedStageKind::release, 0.0);
    for (std::size_t k = 0; k < params.max_steps_per_stage; k += 10) {
      if (k % 100 == 0) stop_if_interrupted(interrupted, "during the bed generation");
      system.step(10);
      release_steps += 10;
      if (system.wall(platen_id).n_contacts == 0) break;
    }
    stages.push_back(release_clock.end(release_steps));
    layer_steps += release_steps;
    system.remove_wall(platen_id);
    stop_particles(system);
    steps += layer_steps;
    shown.layer(layer, BedStageKind::release, 1.0);
  }
  // Under gravity alone the contact forces are small and the ratio falls slowly; the bed
  // is already at rest (stopped after the last layer), so a bounded settle suffices.
  const StageClock final_clock(system, n_layers, BedStageKind::final_settling);
  const std::size_t max_final_steps = periods_to_steps(
      params.max_final_settle_periods,
      bed_period_steps(system, bed_top(system, params.floor_y_m) - params.floor_y_m));
  const std::size_t final_steps =
      settle(system, params.settled_ratio, max_final_steps, interrupted,
             [&](const std::size_t steps_done) {
               shown.final_settling(static_cast<double>(steps_done) /
                                    static_cast<double>(max_final_steps));
             });
  stages.push_back(final_clock.end(final_steps));
  steps += final_steps;
  shown.final_settling(1.0);
  BedReport report = measure_bed(system, params.x_min_m, params.x_max_m, params.floor_y_m,
                                 params.n_porosity_bands);
  report.n_steps = steps;
  report.final_settling_ratio = system.settling_ratio();
  double weight_N_per_m = 0.0;
  for (const double m : system.particles().mass_kg_per_m) weight_N_per_m -= m;
  weight_N_per_m *= system.settings().gravity_m_per_s2.y;
  double carried_N_per_m = 0.0;
  for (const Wall& wall : system.walls()) {
    if (wall.active) carried_N_per_m -= wall.force_N_per_m.y;
  }
  report.weight_carried_fraction = weight_N_per_m > 0.0 ? carried_N_per_m / weight_N_per_m : 0.0;
  report.stages = std::move(stages);
  system.set_damping(caller_damping);
  system.set_time_step(caller_time_step_s);
  return report;
}

}  // namespace hgmf::dem
