#include "dem/measurements.hpp"

#include <algorithm>
#include <cmath>

#include "core/constants.hpp"

namespace hgmf::dem {

double wall_arc_length_at(const Wall& wall, const std::size_t segment, const double parameter) {
  if (wall.shape == WallShape::arc) return parameter * wall.length_m();
  double length = 0.0;
  for (std::size_t k = 0; k < segment; ++k)
    length += norm(wall.vertices_m[k + 1] - wall.vertices_m[k]);
  return length + parameter * norm(wall.vertices_m[segment + 1] - wall.vertices_m[segment]);
}

SensorReading read_sensor(const DemSystem& system, const WallSensor& sensor) {
  SensorReading reading;
  const WallContactList& contacts = system.wall_contacts();
  const Wall& wall = system.wall(sensor.wall);
  for (std::size_t e = 0; e < contacts.n_entries(); ++e) {
    if (contacts.wall[e] != sensor.wall || contacts.normal_force_N_per_m[e] <= 0.0) continue;
    const double s = wall_arc_length_at(wall, contacts.segment[e], contacts.parameter[e]);
    if (s < sensor.start_m || s >= sensor.end_m) continue;
    reading.normal_force_N_per_m += contacts.normal_force_N_per_m[e];
    reading.force_N_per_m -= contacts.force_N_per_m[e];
  }
  reading.pressure_Pa = reading.normal_force_N_per_m / (sensor.end_m - sensor.start_m);
  return reading;
}

double disk_intersection_area(const double radius_a_m, const double radius_b_m,
                              const double distance_m) noexcept {
  const double ra = radius_a_m;
  const double rb = radius_b_m;
  const double d = distance_m;
  if (d >= ra + rb) return 0.0;
  if (d <= std::abs(ra - rb)) {
    const double r = std::min(ra, rb);
    return pi * r * r;
  }
  const double alpha =
      std::acos(std::clamp((d * d + ra * ra - rb * rb) / (2.0 * d * ra), -1.0, 1.0));
  const double beta =
      std::acos(std::clamp((d * d + rb * rb - ra * ra) / (2.0 * d * rb), -1.0, 1.0));
  const double kite =
      std::sqrt(std::max((-d + ra + rb) * (d + ra - rb) * (d - ra + rb) * (d + ra + rb), 0.0));
  return ra * ra * alpha + rb * rb * beta - 0.5 * kite;
}

CircleMeasurement measure_circle(const DemSystem& system, const MeasurementCircle& circle) {
  CircleMeasurement result;
  const ParticleStore& p = system.particles();
  std::vector<char> inside(p.size(), 0);
  double area_inside = 0.0;
  double area_of_members = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double distance = norm(p.position_m[k] - circle.centre_m);
    area_inside += disk_intersection_area(circle.radius_m, p.radius_m[k], distance);
    if (distance < circle.radius_m) {
      inside[k] = 1;
      ++result.n_particles;
      area_of_members += pi * p.radius_m[k] * p.radius_m[k];
    }
  }
  const double circle_area = pi * circle.radius_m * circle.radius_m;
  result.porosity = 1.0 - area_inside / circle_area;
  double sxx = 0.0, sxy = 0.0, syx = 0.0, syy = 0.0;
  std::size_t n_contacts = 0;
  const auto add = [&](const Vec2 branch, const Vec2 force_on_particle) {
    sxx -= branch.x * force_on_particle.x;
    sxy -= branch.x * force_on_particle.y;
    syx -= branch.y * force_on_particle.x;
    syy -= branch.y * force_on_particle.y;
    ++n_contacts;
  };
  const PairList& pairs = system.pair_contacts();
  for (std::size_t i = 0; i + 1 < pairs.offset.size(); ++i) {
    for (std::uint32_t e = pairs.offset[i]; e < pairs.offset[i + 1]; ++e) {
      if (pairs.normal_force_N_per_m[e] <= 0.0) continue;
      const std::uint32_t j = pairs.partner[e];
      if (!inside[i] && !inside[j]) continue;
      const Vec2 offset = p.position_m[j] - p.position_m[i];
      const double distance = norm(offset);
      const Vec2 normal = offset / distance;
      const double overlap = p.radius_m[i] + p.radius_m[j] - distance;
      const Vec2 force = pairs.force_N_per_m[e];
      if (inside[i]) add((p.radius_m[i] - 0.5 * overlap) * normal, force);
      if (inside[j]) add(-(p.radius_m[j] - 0.5 * overlap) * normal, -force);
    }
  }
  const WallContactList& walls = system.wall_contacts();
  for (std::size_t e = 0; e < walls.n_entries(); ++e) {
    const std::uint32_t k = walls.particle[e];
    if (!inside[k] || walls.normal_force_N_per_m[e] <= 0.0) continue;
    add(walls.contact_point_m[e] - p.position_m[k], walls.force_N_per_m[e]);
  }
  if (result.n_particles > 0 && area_of_members > 0.0) {
    // PFC: the sum over member particles is scaled by (1 - n) / sum(A_p).
    const double scale = (1.0 - result.porosity) / area_of_members;
    result.stress_xx_Pa = scale * sxx;
    result.stress_xy_Pa = scale * sxy;
    result.stress_yx_Pa = scale * syx;
    result.stress_yy_Pa = scale * syy;
    result.coordination_number =
        static_cast<double>(n_contacts) / static_cast<double>(result.n_particles);
  }
  return result;
}

std::vector<ContactRecord> contact_list(const DemSystem& system) {
  std::vector<ContactRecord> records;
  const ParticleStore& p = system.particles();
  const PairList& pairs = system.pair_contacts();
  for (std::size_t i = 0; i + 1 < pairs.offset.size(); ++i) {
    for (std::uint32_t e = pairs.offset[i]; e < pairs.offset[i + 1]; ++e) {
      if (pairs.normal_force_N_per_m[e] <= 0.0) continue;
      const std::uint32_t j = pairs.partner[e];
      records.push_back({p.id[i], false, p.id[j], p.position_m[i], p.position_m[j],
                         pairs.force_N_per_m[e], pairs.normal_force_N_per_m[e]});
    }
  }
  const WallContactList& walls = system.wall_contacts();
  for (std::size_t e = 0; e < walls.n_entries(); ++e) {
    if (walls.normal_force_N_per_m[e] <= 0.0) continue;
    const std::uint32_t k = walls.particle[e];
    records.push_back({p.id[k], true, walls.wall[e], p.position_m[k], walls.contact_point_m[e],
                       walls.force_N_per_m[e], walls.normal_force_N_per_m[e]});
  }
  return records;
}

}  // namespace hgmf::dem
