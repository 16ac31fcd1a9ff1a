#include "coupling/slice_bed.hpp"

#include <algorithm>

#include "core/check.hpp"

namespace hgmf::coupling {

void across_section(const SliceSection section, const std::span<const Vec2> half,
                    std::vector<Vec2>& whole) {
  whole.clear();
  if (section == SliceSection::full) {
    for (std::size_t k = half.size(); k-- > 1;) whole.push_back(mirror_through_axis(half[k]));
  }
  whole.insert(whole.end(), half.begin(), half.end());
}

std::size_t SliceBed::sheet_wall_segment(const int element, const int side) const {
  HGMF_ASSERT(side == +1 || (side == -1 && section == SliceSection::full));
  const auto e = static_cast<std::size_t>(element);
  return side > 0 ? sheet_axis_vertex + e : sheet_axis_vertex - 1 - e;
}

Vec2 SliceBed::ring_load_on_node(const std::size_t node) const {
  const dem::Wall& wall = dem.wall(sheet_wall);
  const std::size_t plus = sheet_axis_vertex + node;
  // The full section: the mean of the two mirror points (ring_loads.hpp).  At the pole
  // (node 0) both are the axis vertex, which carries both sides' shares; its ring load
  // is zero (r = 0) either way.
  const Vec2 force = section == SliceSection::full
                         ? mirror_mean(wall.vertex_force_N_per_m[plus],
                                       wall.vertex_force_N_per_m[sheet_axis_vertex - node])
                         : wall.vertex_force_N_per_m[plus];
  return ring_force_N(force, wall.vertices_m[plus].x);
}

double SliceBed::punch_y_m() const { return dem.wall(punch_wall).vertices_m.front().y; }

void SliceBed::set_punch_speed(const double down_m_per_s) {
  dem::Wall& punch = dem.wall(punch_wall);
  punch.drive = dem::WallDrive::velocity;
  punch.velocity_m_per_s = {0.0, -down_m_per_s};
}

double SliceBed::punch_mean_stress_Pa() const {
  return dem.wall(punch_wall).force_N_per_m.y / slice_width_m();
}

void SliceBed::set_sheet_face(const std::span<const Vec2> positions_m,
                              const std::span<const Vec2> velocities_m_per_s) {
  across_section(section, positions_m, face_across_axis_m_);
  across_section(section, velocities_m_per_s, face_velocity_across_axis_m_per_s_);
  dem.set_wall_vertices(sheet_wall, face_across_axis_m_, face_velocity_across_axis_m_per_s_);
}

void SliceBed::sheet_ring_loads(std::vector<Vec2>& loads) const {
  const std::size_t n_nodes = dem.wall(sheet_wall).vertices_m.size() - sheet_axis_vertex;
  loads.resize(n_nodes);
  for (std::size_t node = 0; node < n_nodes; ++node) loads[node] = ring_load_on_node(node);
}

std::vector<PressurePoint> SliceBed::sheet_pressure(const int n_elements) const {
  // Normal force per metre over segment length, at x = +r and (full section) at x = -r.
  const dem::Wall& wall = dem.wall(sheet_wall);
  const auto segment_pressure = [&](const std::size_t s) {
    const Vec2 along = wall.vertices_m[s + 1] - wall.vertices_m[s];
    const double length = norm(along);
    if (length <= 0.0) return 0.0;
    // The wall's vertices run in +x over the whole section: perp(along) points up.
    const Vec2 normal = perp(along) / length;
    return 0.0 - dot(wall.segment_force_N_per_m[s], normal) / length;  // no -0 in the CSV
  };
  std::vector<PressurePoint> points;
  for (int element = 0; element < n_elements; ++element) {
    const std::size_t plus = sheet_wall_segment(element, +1);
    const double r = 0.5 * (wall.vertices_m[plus].x + wall.vertices_m[plus + 1].x);
    if (r > chamber_radius_m) break;
    PressurePoint point;
    point.r_m = r;
    point.pressure_plus_r_Pa = segment_pressure(plus);
    point.pressure_minus_r_Pa = section == SliceSection::full
                                    ? segment_pressure(sheet_wall_segment(element, -1))
                                    : point.pressure_plus_r_Pa;
    point.pressure_Pa = 0.5 * (point.pressure_plus_r_Pa + point.pressure_minus_r_Pa);
    points.push_back(point);
  }
  return points;
}

void SliceBed::measure_bed_forces(ForceBalance& balance) const {
  const auto ring_y = [&](const dem::WallId id) {
    const dem::Wall& wall = dem.wall(id);
    return total_ring_force_N(wall.vertex_force_N_per_m, wall.vertices_m, section).y;
  };
  balance.punch_N = ring_y(punch_wall);
  balance.bed_on_sheet_N = -ring_y(sheet_wall);
  balance.slice_punch_N_per_m = dem.wall(punch_wall).force_N_per_m.y;
  balance.slice_sheet_N_per_m = -dem.wall(sheet_wall).force_N_per_m.y;
  for (const dem::WallId chamber : chamber_walls) {
    balance.chamber_N -= ring_y(chamber);
    balance.slice_chamber_N_per_m -= dem.wall(chamber).force_N_per_m.y;
  }
  // Every step: the DEM's own sum of the net forces, not a pass over the particles (which
  // would pull every particle's force from the core that integrated it, docs/dem.md).
  const double net_y = dem.net_particle_force_N_per_m().y;
  balance.slice_bed_carried_N_per_m = -net_y - slice_weight_N_per_m();
}

double SliceBed::slice_weight_N_per_m() const {
  // Masses and ids only: valid after any step (measure_bed_forces runs after every step).
  const dem::ParticleStore& particles = dem.particle_properties();
  const double gravity_y = dem.settings().gravity_m_per_s2.y;
  if (particles.size() != weighed_particles_ || gravity_y != weighed_gravity_) {
    // In the order of the particles' ids, which the list builds' reordering leaves alone:
    // the same bits whenever it is computed (a resumed run computes it later than the run
    // it continues).
    double weight = 0.0;
    for (std::size_t id = 0; id < particles.index_of_id.size(); ++id)
      weight -= particles.mass_kg_per_m[particles.index_of_id[id]] * gravity_y;
    slice_weight_N_per_m_ = weight;
    weighed_particles_ = particles.size();
    weighed_gravity_ = gravity_y;
  }
  return slice_weight_N_per_m_;
}

double SliceBed::weight_N(const double gravity_m_per_s2) const {
  double weight = 0.0;
  const dem::ParticleStore& particles = dem.particles();
  for (std::size_t k = 0; k < particles.size(); ++k) {
    weight += slice_ring_force_N({0.0, particles.mass_kg_per_m[k] * gravity_m_per_s2},
                                 particles.position_m[k].x, section)
                  .y;
  }
  return weight;
}

std::size_t SliceBed::beads_below(const double y_m) const {
  const auto& positions = dem.particles().position_m;
  return static_cast<std::size_t>(
      std::count_if(positions.begin(), positions.end(), [y_m](const Vec2 x) { return x.y < y_m; }));
}

}  // namespace hgmf::coupling
