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
#include "dem/layered_generation.hpp"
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

double bed_top(const DemSystem& system, const double floor_y) {
  double top = floor_y;
  const ParticleStore& p = system.particles();
  for (std::size_t k = 0; k < p.size(); ++k) top = std::max(top, p.position_m[k].y + p.radius_m[k]);
  return top;
}

/// The disk slice's binding of the layered schedule (layered_generation.hpp): a DemSystem
/// whose walls already form the container [x_min, x_max] above floor_y.
class DiskBed {
 public:
  DiskBed(DemSystem& system, const MaterialIndex material, const BedGenerationParams& params)
      : system_(system), material_(material), params_(params) {
    const Material& body = system.materials().at(material);
    platen_material_.normal_stiffness_N_per_m2 = body.normal_stiffness_N_per_m2;
    platen_material_.shear_stiffness_N_per_m2 = body.shear_stiffness_N_per_m2;
    platen_material_.friction = 0.0;  // the temporary platen only pushes down
    caller_damping_ = system.settings().damping;
    caller_time_step_s_ = system.time_step_s();
  }
  [[nodiscard]] std::size_t n_particles() const { return system_.particles().size(); }
  [[nodiscard]] static double solid_of(const double diameter) {
    return 0.25 * pi * diameter * diameter;
  }
  [[nodiscard]] double cross_section() const { return params_.x_max_m - params_.x_min_m; }
  [[nodiscard]] double placement_solid_fraction() const { return params_.placement_solid_fraction; }
  [[nodiscard]] double bed_top() const { return dem::bed_top(system_, params_.floor_y_m); }
  void place_layer(Random& random, const std::span<const double> diameters,
                   const double zone_bottom, const double zone_height, const double max_diameter) {
    const std::vector<Vec2> centres =
        dem::place_layer(system_, random, diameters, params_.x_min_m, params_.x_max_m, zone_bottom,
                         zone_height, max_diameter);
    for (std::size_t q = 0; q < centres.size(); ++q) {
      system_.add_particle(centres[q], 0.5 * diameters[q], material_);
    }
  }
  void add_platen(const double y, const double max_diameter) {
    platen_ =
        system_.add_wall(make_segment_wall({params_.x_min_m - max_diameter, y},
                                           {params_.x_max_m + max_diameter, y}, platen_material_));
  }
  [[nodiscard]] double platen_y() const { return system_.wall(platen_).vertices_m[0].y; }
  void move_platen(const double velocity_y) {
    system_.wall(platen_).drive = WallDrive::velocity;
    system_.wall(platen_).velocity_m_per_s = {0.0, velocity_y};
  }
  void fix_platen() {
    system_.wall(platen_).drive = WallDrive::fixed;
    system_.wall(platen_).velocity_m_per_s = {};
  }
  [[nodiscard]] std::size_t platen_contacts() const { return system_.wall(platen_).n_contacts; }
  void remove_platen() { system_.remove_wall(platen_); }
  void use_generation_damping(const double local_damping) {
    DampingParams generation_damping;
    generation_damping.local_damping = local_damping;
    generation_damping.normal_damping_ratio = 0.0;
    generation_damping.shear_damping_ratio = 0.0;
    generation_damping.dashpot_tension_cutoff = caller_damping_.dashpot_tension_cutoff;
    system_.set_damping(generation_damping);
  }
  void use_generation_time_step(const double safety) {
    system_.set_time_step(system_.recommended_time_step_s(safety));
  }
  void restore_caller_settings() {
    system_.set_damping(caller_damping_);
    system_.set_time_step(caller_time_step_s_);
  }
  void step(const std::size_t n) { system_.step(n); }
  [[nodiscard]] double settling_ratio() const { return system_.settling_ratio(); }
  [[nodiscard]] std::size_t n_list_builds() const { return system_.n_list_builds(); }
  [[nodiscard]] double time_step_s() const { return system_.time_step_s(); }
  [[nodiscard]] double min_radius_m() const {
    const ParticleStore& p = system_.particles();
    return *std::min_element(p.radius_m.begin(), p.radius_m.end());
  }
  /// c = d_min sqrt(k_max / m_min) = d_min / recommended_time_step_s(1).
  [[nodiscard]] double contact_wave_speed_m_per_s() const {
    return 2.0 * min_radius_m() / system_.recommended_time_step_s(1.0);
  }
  void stop_particles() {
    ParticleStore& p = system_.edit_particles();
    std::fill(p.velocity_m_per_s.begin(), p.velocity_m_per_s.end(), Vec2{});
    std::fill(p.spin_rad_per_s.begin(), p.spin_rad_per_s.end(), 0.0);
  }
  [[nodiscard]] BedReport measure() const {
    return measure_bed(system_, params_.x_min_m, params_.x_max_m, params_.floor_y_m,
                       params_.n_porosity_bands);
  }
  [[nodiscard]] double weight_carried_fraction() const {
    double weight_N_per_m = 0.0;
    for (const double m : system_.particles().mass_kg_per_m) weight_N_per_m -= m;
    weight_N_per_m *= system_.settings().gravity_m_per_s2.y;
    double carried_N_per_m = 0.0;
    for (const Wall& wall : system_.walls()) {
      if (wall.active) carried_N_per_m -= wall.force_N_per_m.y;
    }
    return weight_N_per_m > 0.0 ? carried_N_per_m / weight_N_per_m : 0.0;
  }

 private:
  DemSystem& system_;
  MaterialIndex material_;
  const BedGenerationParams& params_;
  WallMaterial platen_material_;
  DampingParams caller_damping_;
  double caller_time_step_s_ = 0.0;
  WallId platen_{};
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
  DiskBed bed(system, material, params);
  return run_layered_generation(bed, params, progress, interrupted);
}

}  // namespace hgmf::dem
