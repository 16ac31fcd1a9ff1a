#include "dem/spheres/sphere_bed_generation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <unordered_map>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "dem/layered_generation.hpp"
#include "dem/random.hpp"
#include "dem/spheres/sphere_bulk_porosity.hpp"

namespace hgmf::dem {

namespace {

/// The bulk porosity's insets reported with a generated bed: 0 to 4 largest diameters (the
/// wall layer's order fades within some 4-5 diameters, Benenati & Brosilow 1962).
constexpr std::size_t bulk_porosity_insets = 5;

/// Volume of a sphere below height y: the cap of height h = clamp(y - (y_c - r), 0, 2 r),
/// pi h^2 (3 r - h) / 3.
double sphere_volume_below(const double y, const double centre_y, const double radius) noexcept {
  const double h = std::clamp(y - (centre_y - radius), 0.0, 2.0 * radius);
  return pi * h * h * (3.0 * radius - h) / 3.0;
}

/// Spheres already placed in a layer, binned in cubic cells a little wider than the largest
/// sphere (with their images across the periodic faces), so that a new sphere is checked
/// against every sphere that can overlap it.  Only a yes/no answer is drawn from it, so the
/// hash map's order does not reach the result.
class PlacementGrid {
 public:
  explicit PlacementGrid(const double cell_m) : cell_m_(cell_m) {}
  void insert(const Vec3 centre, const double radius) {
    cells_[key(centre)].push_back({centre, radius});
  }
  [[nodiscard]] bool is_free(const Vec3 centre, const double radius) const {
    const auto [ix, iy, iz] = coordinates(centre);
    for (std::int64_t dz = -1; dz <= 1; ++dz) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
          const auto found = cells_.find(pack(ix + dx, iy + dy, iz + dz));
          if (found == cells_.end()) continue;
          for (const Entry& other : found->second) {
            const double reach = radius + other.radius;
            if (norm2(other.centre - centre) < reach * reach) return false;
          }
        }
      }
    }
    return true;
  }

 private:
  struct Entry {
    Vec3 centre;
    double radius;
  };
  struct Coordinates {
    std::int64_t x, y, z;
  };
  [[nodiscard]] Coordinates coordinates(const Vec3 p) const {
    return {static_cast<std::int64_t>(std::floor(p.x / cell_m_)),
            static_cast<std::int64_t>(std::floor(p.y / cell_m_)),
            static_cast<std::int64_t>(std::floor(p.z / cell_m_))};
  }
  [[nodiscard]] static std::uint64_t pack(const std::int64_t x, const std::int64_t y,
                                          const std::int64_t z) {
    // 21 bits per coordinate, offset to be non-negative: cells of a bead's size in a
    // chamber of metres stay far inside.
    constexpr std::int64_t offset = std::int64_t{1} << 20;
    const auto u = [](const std::int64_t v) {
      return static_cast<std::uint64_t>(v + offset) & 0x1FFFFFULL;
    };
    return (u(z) << 42U) | (u(y) << 21U) | u(x);
  }
  [[nodiscard]] std::uint64_t key(const Vec3 p) const {
    const Coordinates c = coordinates(p);
    return pack(c.x, c.y, c.z);
  }
  double cell_m_;
  std::unordered_map<std::uint64_t, std::vector<Entry>> cells_;
};

/// The sector of spheres' binding of the layered schedule (layered_generation.hpp).
class SphereBed {
 public:
  SphereBed(SphereSystem& system, const MaterialIndex material, const BedGenerationParams& params,
            const SectorContainer& container)
      : system_(system), material_(material), params_(params), container_(container) {
    const SphereMaterial& body = system.materials().at(material);
    platen_material_ = {body.normal_stiffness_N_per_m, body.shear_stiffness_N_per_m,
                        0.0,  // the temporary platen only pushes down
                        body.youngs_modulus_Pa, body.poisson_ratio};
    caller_damping_ = system.settings().damping;
    caller_time_step_s_ = system.time_step_s();
  }
  [[nodiscard]] std::size_t n_particles() const { return system_.spheres().size(); }
  [[nodiscard]] static double solid_of(const double diameter) {
    return pi / 6.0 * diameter * diameter * diameter;
  }
  [[nodiscard]] double cross_section() const { return sector_area_m2(container_); }
  /// Random sequential addition of equal spheres jams near a solid fraction of 0.38 (Feder
  /// 1980, J. Theor. Biol. 87, 237; Torquato & Stillinger 2010, Rev. Mod. Phys. 82, 2633),
  /// against 0.55 for disks: the disks' 0.35 (BedGenerationParams) is about 2/3 of their
  /// limit, and 0.25 is as far below the spheres'.
  [[nodiscard]] static double placement_solid_fraction() { return 0.25; }
  [[nodiscard]] double bed_top() const {
    double top = container_.floor_y_m;
    const SphereStore& s = system_.spheres();
    for (std::size_t k = 0; k < s.size(); ++k) {
      top = std::max(top, s.position_m[k].y + s.radius_m[k]);
    }
    return top;
  }
  void place_layer(Random& random, const std::span<const double> diameters,
                   const double zone_bottom, double zone_height, const double max_diameter) {
    const double theta = container_.sector_angle_rad;
    const bool periodic = container_.axis == SectorAxis::core;
    const AxialTurn forward = AxialTurn::by(theta);
    std::vector<Vec3> centres;
    // A sphere and, across the periodic faces, its two images turned by +/-Theta.
    const auto insert = [&](PlacementGrid& grid, const Vec3 c, const double diameter) {
      grid.insert(c, 0.5 * diameter);
      if (periodic) {
        grid.insert(forward(c), 0.5 * diameter);
        grid.insert(forward.inverse()(c), 0.5 * diameter);
      }
    };
    const auto make_grid = [&]() {
      PlacementGrid grid(max_diameter * (1.0 + 1e-6));
      for (std::size_t q = 0; q < centres.size(); ++q) insert(grid, centres[q], diameters[q]);
      return grid;
    };
    PlacementGrid grid = make_grid();
    for (std::size_t k = 0; k < diameters.size(); ++k) {
      const double radius = 0.5 * diameters[k];
      // rho^2 uniform between (r_core + r)^2 and (R - r)^2: uniform in area.
      const double rho_low = container_.core_radius_m + radius;
      const double rho_high = container_.radius_m - radius;
      bool done = false;
      while (!done) {
        for (int attempt = 0; attempt < 2000 && !done; ++attempt) {
          const double rho = std::sqrt(random.uniform(rho_low * rho_low, rho_high * rho_high));
          const double phi = random.uniform(0.0, theta);
          const double y = random.uniform(zone_bottom + radius, zone_bottom + zone_height - radius);
          if (!periodic && (rho * std::sin(phi) < radius || rho * std::sin(theta - phi) < radius)) {
            continue;  // into a mirror plane
          }
          const Vec3 centre{rho * std::cos(phi), y, rho * std::sin(phi)};
          if (grid.is_free(centre, radius)) {
            centres.push_back(centre);
            insert(grid, centre, diameters[k]);
            done = true;
          }
        }
        if (!done) {
          zone_height *= 1.2;  // crowded: give the layer more room
          grid = make_grid();
        }
      }
    }
    for (std::size_t q = 0; q < centres.size(); ++q) {
      system_.add_sphere(centres[q], 0.5 * diameters[q], material_);
    }
  }
  void add_platen(const double y, double /*max_diameter*/) {
    if (!platen_) {
      platen_ =
          system_.add_wall(make_plane_wall({0.0, y, 0.0}, {0.0, -1.0, 0.0}, platen_material_));
    }
    PlaneWall& platen = system_.edit_wall(*platen_);
    platen.point_m = {0.0, y, 0.0};
    platen.velocity_m_per_s = {};
  }
  [[nodiscard]] double platen_y() const { return system_.walls()[*platen_].point_m.y; }
  void move_platen(const double velocity_y) {
    system_.edit_wall(*platen_).velocity_m_per_s = {0.0, velocity_y, 0.0};
  }
  void fix_platen() { system_.edit_wall(*platen_).velocity_m_per_s = {}; }
  [[nodiscard]] std::size_t platen_contacts() const { return system_.walls()[*platen_].n_contacts; }
  /// A plane wall stays in the system: the platen is parked far above the chamber, facing
  /// down, where no sphere reaches it, and comes back for the next layer.
  void remove_platen() {
    PlaneWall& platen = system_.edit_wall(*platen_);
    platen.point_m = {0.0, container_.floor_y_m + 1e3 * std::max(container_.height_m, 1.0), 0.0};
    platen.velocity_m_per_s = {};
  }
  void use_generation_damping(const double local_damping) {
    system_.set_damping({local_damping, 0.0, 0.0, caller_damping_.dashpot_tension_cutoff});
  }
  void use_generation_time_step(const double safety) {
    system_.set_time_step(system_.recommended_time_step_s(safety));
  }
  void restore_caller_settings() {
    system_.set_damping(caller_damping_);
    system_.set_time_step(caller_time_step_s_);
  }
  void step(const std::size_t n) { system_.step(n); }
  [[nodiscard]] double settling_ratio() const { return sphere_settling_ratio(system_); }
  [[nodiscard]] std::size_t n_list_builds() const { return system_.n_list_builds(); }
  [[nodiscard]] double time_step_s() const { return system_.time_step_s(); }
  [[nodiscard]] double min_radius_m() const {
    const SphereStore& s = system_.spheres();
    return *std::min_element(s.radius_m.begin(), s.radius_m.end());
  }
  /// c = d_min sqrt(k_max / m_min) = d_min / recommended_time_step_s(1), as for disks.
  [[nodiscard]] double contact_wave_speed_m_per_s() const {
    return 2.0 * min_radius_m() / system_.recommended_time_step_s(1.0);
  }
  void stop_particles() {
    SphereStore& s = system_.edit_spheres();
    std::fill(s.velocity_m_per_s.begin(), s.velocity_m_per_s.end(), Vec3{});
    std::fill(s.angular_velocity_rad_per_s.begin(), s.angular_velocity_rad_per_s.end(), Vec3{});
  }
  [[nodiscard]] BedReport measure() const {
    return measure_sphere_bed(system_, container_, params_.n_porosity_bands);
  }
  [[nodiscard]] double weight_carried_fraction() const {
    double weight_N = 0.0;
    for (const double m : system_.spheres().mass_kg) weight_N -= m;
    weight_N *= system_.settings().gravity_m_per_s2.y;
    double carried_N = 0.0;
    for (const PlaneWall& wall : system_.walls()) carried_N -= wall.force_N.y;
    for (const RevolvedWall& wall : system_.revolved_walls()) carried_N -= wall.force.axial_N;
    return weight_N > 0.0 ? carried_N / weight_N : 0.0;
  }

 private:
  SphereSystem& system_;
  MaterialIndex material_;
  const BedGenerationParams& params_;
  SectorContainer container_;
  SphereWallMaterial platen_material_;
  DampingParams caller_damping_;
  double caller_time_step_s_ = 0.0;
  std::optional<std::size_t> platen_;
};

}  // namespace

SectorContainer make_sector_container(const double radius_m, const double floor_y_m,
                                      const double height_m, const double sector_angle_rad,
                                      const SectorAxis axis, const double max_diameter_m) {
  const double degrees = sector_angle_rad * 180.0 / pi;
  if (!(sector_angle_rad > 0.0 && sector_angle_rad <= pi)) {
    throw InputError(
        fmt::format("the sector's angle must be in (0, 180] deg, got {:.4g} deg", degrees));
  }
  if (!(radius_m > 0.0) || !(height_m > 0.0) || !(max_diameter_m > 0.0)) {
    throw InputError("the sector's chamber needs a radius, a height and a bead diameter > 0");
  }
  SectorContainer container{radius_m, floor_y_m, height_m, sector_angle_rad, axis, 0.0};
  if (axis == SectorAxis::mirror) {
    constexpr double tolerance = 1e-9;
    if (std::abs(sector_angle_rad - 0.5 * pi) > tolerance &&
        std::abs(sector_angle_rad - pi) > tolerance) {
      throw InputError(fmt::format(
          "mirror planes close a sector of 90 or 180 deg only (a wedge of another angle is not "
          "a mirror image of the round bed), got {:.4g} deg",
          degrees));
    }
    return container;
  }
  container.core_radius_m = 2.0 * max_diameter_m / sector_angle_rad;
  if (radius_m - container.core_radius_m < 2.0 * max_diameter_m) {
    // R - 2 d / Theta >= 2 d  <=>  Theta >= 2 d / (R - 2 d).
    const double smallest = radius_m > 2.0 * max_diameter_m
                                ? 2.0 * max_diameter_m / (radius_m - 2.0 * max_diameter_m)
                                : std::numeric_limits<double>::infinity();
    throw InputError(fmt::format(
        "a sector of {:.4g} deg is too narrow for this chamber: its core (r = 2 d / Theta = {:.4g} "
        "mm) "
        "leaves less than two bead diameters to the wall at R = {:.4g} mm; the sector needs at "
        "least {:.4g} deg",
        degrees, container.core_radius_m * 1e3, radius_m * 1e3, smallest * 180.0 / pi));
  }
  return container;
}

std::size_t add_sector_container(SphereSystem& system, const SectorContainer& container,
                                 const SphereWallMaterial& chamber,
                                 const SphereWallMaterial& floor) {
  const bool periodic = system.periodic_sector().has_value();
  if (container.axis == SectorAxis::core &&
      (!periodic || system.periodic_sector()->angle_rad != container.sector_angle_rad)) {
    throw InputError("a sector with a core needs the sphere system's periodic faces at its angle");
  }
  if (container.axis == SectorAxis::mirror && periodic) {
    throw InputError("a sector closed by mirror planes has no periodic faces");
  }
  const double y0 = container.floor_y_m;
  const double y1 = y0 + container.height_m;
  (void)system.add_wall(make_plane_wall({0.0, y0, 0.0}, {0.0, 1.0, 0.0}, floor));
  // Walked upwards, the chamber's spheres are on its left (rho < R), the core's on its right
  // (rho > r_core): both walls are one-sided.
  const std::size_t chamber_wall = system.add_revolved_wall(
      make_revolved_wall(make_segment_wall({container.radius_m, y0}, {container.radius_m, y1}, {}),
                         chamber, ProfileSide::left));
  SphereWallMaterial frictionless = chamber;
  frictionless.friction = 0.0;
  if (container.axis == SectorAxis::core) {
    (void)system.add_revolved_wall(make_revolved_wall(
        make_segment_wall({container.core_radius_m, y0}, {container.core_radius_m, y1}, {}),
        frictionless, ProfileSide::right));
  } else {
    (void)system.add_wall(make_plane_wall({}, {0.0, 0.0, 1.0}, frictionless));  // phi = 0
    if (container.sector_angle_rad < pi) {
      (void)system.add_wall(make_plane_wall({}, {1.0, 0.0, 0.0}, frictionless));  // phi = 90
    }
  }
  return chamber_wall;
}

double sphere_volume_between(const double y0_m, const double y1_m, const double centre_y_m,
                             const double radius_m) noexcept {
  return sphere_volume_below(y1_m, centre_y_m, radius_m) -
         sphere_volume_below(y0_m, centre_y_m, radius_m);
}

double estimated_bytes_per_sphere() noexcept {
  // SphereStore: six Vec3 arrays (position, velocity, angular velocity, force, torque,
  // position at the build), four doubles, material, id, index_of_id.
  constexpr double store = 6.0 * sizeof(Vec3) + 4.0 * sizeof(double) + sizeof(MaterialIndex) +
                           sizeof(ParticleId) + sizeof(std::uint32_t);
  // A pair entry: owner, partner, partner_entries, partner_slot (uint32), sqrt mass, normal
  // force (double), turns (int8), shear, force, owner torque and the partner's share (a force
  // and a torque) (Vec3).
  constexpr double pair =
      4.0 * sizeof(std::uint32_t) + 2.0 * sizeof(double) + sizeof(std::int8_t) + 5.0 * sizeof(Vec3);
  constexpr double pairs_per_sphere = 7.0;
  // Offsets, the grid's slot and about one wall entry per sphere.
  constexpr double other = 3.0 * sizeof(std::uint32_t) + 3.0 * sizeof(std::uint32_t) +
                           sizeof(double) * 3.0 + 3.0 * sizeof(Vec3);
  return store + pairs_per_sphere * pair + other;
}

double sector_area_m2(const SectorContainer& container) noexcept {
  return 0.5 * container.sector_angle_rad *
         (container.radius_m * container.radius_m -
          container.core_radius_m * container.core_radius_m);
}

BedReport measure_sphere_bed(const SphereSystem& system, const SectorContainer& container,
                             const std::size_t n_bands) {
  BedReport report;
  const SphereStore& s = system.spheres();
  report.n_particles = s.size();
  double top_m = container.floor_y_m;
  double max_diameter = 0.0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    top_m = std::max(top_m, s.position_m[k].y + s.radius_m[k]);
    max_diameter = std::max(max_diameter, 2.0 * s.radius_m[k]);
  }
  report.bed_top_m = top_m;
  // The rough top surface is left out: slabs reach up to one diameter below the top.
  const double top = std::max(top_m - max_diameter, container.floor_y_m);
  const std::size_t bands = std::max<std::size_t>(n_bands, 1);
  const double band_height = (top - container.floor_y_m) / static_cast<double>(bands);
  std::vector<double> solid(bands, 0.0);
  for (std::size_t k = 0; k < s.size(); ++k) {
    for (std::size_t b = 0; b < bands; ++b) {
      const double y0 = container.floor_y_m + band_height * static_cast<double>(b);
      solid[b] += sphere_volume_between(y0, y0 + band_height, s.position_m[k].y, s.radius_m[k]);
    }
  }
  const double band_volume = sector_area_m2(container) * band_height;
  double total_solid = 0.0;
  for (std::size_t b = 0; b < bands; ++b) {
    report.band_porosity.push_back(1.0 - solid[b] / band_volume);
    total_solid += solid[b];
  }
  report.porosity = 1.0 - total_solid / (band_volume * static_cast<double>(bands));
  double variance = 0.0;
  for (const double value : report.band_porosity) {
    variance += (value - report.porosity) * (value - report.porosity);
  }
  report.porosity_spread = std::sqrt(variance / static_cast<double>(bands));
  return report;
}

double sphere_settling_ratio(const SphereSystem& system) {
  const SphereStore& s = system.spheres();
  double unbalanced = 0.0;
  for (const Vec3 force : s.force_N) unbalanced += norm(force);
  double contact = 0.0;
  std::size_t n_contacts = 0;
  const SpherePairList& pairs = system.pair_contacts();
  for (std::size_t e = 0; e < pairs.n_entries(); ++e) {
    if (pairs.normal_force_N[e] > 0.0) {
      contact += norm(pairs.force_N[e]);
      ++n_contacts;
    }
  }
  for (const SphereWallList* list : {&system.wall_contacts(), &system.revolved_wall_contacts()}) {
    for (std::size_t e = 0; e < list->n_entries(); ++e) {
      if (list->normal_force_N[e] > 0.0) {
        contact += norm(list->force_N[e]);
        ++n_contacts;
      }
    }
  }
  if (n_contacts == 0 || contact == 0.0 || s.size() == 0) {
    return std::numeric_limits<double>::infinity();
  }
  return (unbalanced / static_cast<double>(s.size())) / (contact / static_cast<double>(n_contacts));
}

BedReport generate_sphere_bed(SphereSystem& system, const MaterialIndex material,
                              const BedGenerationParams& params, const SectorContainer& container,
                              const ProgressCallback& progress, const InterruptCheck& interrupted) {
  if (params.n_layers == 0 || params.n_particles == 0 || !(container.radius_m > 0.0)) {
    throw InputError("sphere bed generation: needs spheres, layers and a chamber radius");
  }
  SphereBed bed(system, material, params, container);
  BedReport report = run_layered_generation(bed, params, progress, interrupted);
  report.bulk_porosity_by_inset =
      bulk_porosity_by_inset(system.spheres(), container, bulk_porosity_insets);
  return report;
}

}  // namespace hgmf::dem
