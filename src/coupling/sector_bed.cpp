#include "coupling/sector_bed.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/constants.hpp"
#include "dem/spheres/meridian.hpp"

namespace hgmf::coupling {

double SectorBedParameters::angle_rad() const noexcept {
  return axis == Axis::mirror_quadrant ? 0.5 * pi : sector_angle_rad;
}

double SectorBed::ring_scale() const noexcept { return 2.0 * pi / sector_angle_rad; }

void SectorBed::add_punch(const double y_m, const dem::SphereWallMaterial& material) {
  punch_y_m_ = y_m;
  punch_vertices_m_ = {{0.0, y_m}, {chamber_radius_m, y_m}};
  punch_velocities_m_per_s_.assign(2, Vec2{});
  dem::Wall profile = dem::make_polyline_wall(punch_vertices_m_, {});
  profile.drive = dem::WallDrive::external;
  // From the axis outwards, the spheres below: on its right (a one-sided wall).
  punch_wall = spheres.add_revolved_wall(
      dem::make_revolved_wall(profile, material, dem::ProfileSide::right));
  has_punch = true;
}

void SectorBed::restore_punch(const double y_m, const double down_m_per_s) {
  punch_y_m_ = y_m;
  punch_speed_m_per_s_ = down_m_per_s;
  for (Vec2& vertex : punch_vertices_m_) vertex.y = y_m;
}

void SectorBed::step(const std::size_t n_steps) {
  if (!has_punch) {
    spheres.step(n_steps);
    return;
  }
  // The punch as a rigid body: each step it stands at y with velocity -v, and then moves by
  // -v dt, as the planar slice's velocity-driven punch does (dem/wall.hpp).
  const double dt = spheres.time_step_s();
  for (std::size_t k = 0; k < n_steps; ++k) {
    for (std::size_t v = 0; v < punch_vertices_m_.size(); ++v) {
      punch_vertices_m_[v].y = punch_y_m_;
      punch_velocities_m_per_s_[v] = {0.0, -punch_speed_m_per_s_};
    }
    spheres.set_revolved_wall_vertices(punch_wall, punch_vertices_m_, punch_velocities_m_per_s_);
    spheres.step(1);
    punch_y_m_ -= punch_speed_m_per_s_ * dt;
  }
}

double SectorBed::punch_mean_stress_Pa() const {
  if (!has_punch) return 0.0;
  const double punch_N = ring_scale() * spheres.revolved_walls()[punch_wall].force.axial_N;
  return punch_N / (pi * chamber_radius_m * chamber_radius_m);
}

void SectorBed::set_sheet_face(const std::span<const Vec2> positions_m,
                               const std::span<const Vec2> velocities_m_per_s) {
  // The pole's vertex is on the axis; the FE face's rounding may put it a hair beyond.
  face_m_.assign(positions_m.begin(), positions_m.end());
  for (Vec2& vertex : face_m_) vertex.x = std::max(vertex.x, 0.0);
  spheres.set_revolved_wall_vertices(sheet_wall, face_m_, velocities_m_per_s);
}

void SectorBed::sheet_ring_loads(std::vector<Vec2>& loads) const {
  // Called every coupling step: the ring loads (dem::sector_ring_loads' f 2 pi / Theta, the
  // same product) straight into the caller's vector, with no list of its own.
  const std::vector<dem::CylindricalForce>& forces =
      spheres.revolved_walls()[sheet_wall].vertex_force;
  const double scale = dem::rings_per_sector(sector_angle_rad);
  loads.resize(forces.size());
  for (std::size_t k = 0; k < forces.size(); ++k)
    loads[k] = {scale * forces[k].radial_N, scale * forces[k].axial_N};
}

std::vector<PressurePoint> SectorBed::sheet_pressure(const int n_elements) const {
  // A segment's ring load over its revolved area 2 pi r L: with the ring load
  // (2 pi / Theta) f, p = -(f . n) / (Theta r L), n the segment's upward normal.
  const dem::RevolvedWall& wall = spheres.revolved_walls()[sheet_wall];
  const std::vector<Vec2>& vertices = wall.profile.vertices_m;
  std::vector<PressurePoint> points;
  for (int element = 0; element < n_elements; ++element) {
    const auto s = static_cast<std::size_t>(element);
    const Vec2 along = vertices[s + 1] - vertices[s];
    const double length = norm(along);
    const double r = 0.5 * (vertices[s].x + vertices[s + 1].x);
    if (r > chamber_radius_m) break;
    double pressure = 0.0;
    if (length > 0.0 && r > 0.0) {
      const Vec2 normal = perp(along) / length;
      const Vec2 force{wall.segment_force[s].radial_N, wall.segment_force[s].axial_N};
      pressure = 0.0 - dot(force, normal) / (sector_angle_rad * r * length);  // no -0 in the CSV
    }
    points.push_back({r, pressure, pressure, pressure});
  }
  return points;
}

double SectorBed::settling_ratio() const {
  // As the planar slice's (DemSystem::settling_ratio): mean unbalanced force over the mean
  // force of the touching contacts.
  const dem::SphereStore& s = spheres.spheres();
  double unbalanced = 0.0;
  for (const Vec3 force : s.force_N) unbalanced += norm(force);
  double contact = 0.0;
  std::size_t n_contacts = 0;
  const dem::SpherePairList& pairs = spheres.pair_contacts();
  for (std::size_t e = 0; e < pairs.n_entries(); ++e) {
    if (pairs.normal_force_N[e] > 0.0) {
      contact += norm(pairs.force_N[e]);
      ++n_contacts;
    }
  }
  for (const dem::SphereWallList* walls :
       {&spheres.wall_contacts(), &spheres.revolved_wall_contacts()}) {
    for (std::size_t e = 0; e < walls->n_entries(); ++e) {
      if (walls->normal_force_N[e] > 0.0) {
        contact += norm(walls->force_N[e]);
        ++n_contacts;
      }
    }
  }
  if (n_contacts == 0 || contact == 0.0) return std::numeric_limits<double>::infinity();
  return (unbalanced / static_cast<double>(s.size())) / (contact / static_cast<double>(n_contacts));
}

SectorWallLoads SectorBed::wall_loads() const {
  const double scale = ring_scale();
  const auto ring = [&](const std::size_t w) {
    const dem::CylindricalForce& f = spheres.revolved_walls()[w].force;
    return dem::RingLoad{scale * f.radial_N, scale * f.axial_N, scale * f.hoop_N};
  };
  SectorWallLoads loads;
  if (has_punch) loads.punch = ring(punch_wall);
  loads.sheet = ring(sheet_wall);
  for (const std::size_t w : chamber_walls) {
    const dem::RingLoad r = ring(w);
    loads.chamber.radial_N += r.radial_N;
    loads.chamber.axial_N += r.axial_N;
    loads.chamber.hoop_N += r.hoop_N;
  }
  for (const std::size_t w : mirror_planes)
    loads.mirror_planes_N += scale * spheres.walls()[w].force_N;
  return loads;
}

void SectorBed::measure_bed_forces(ForceBalance& balance) const {
  // Signs as the slice's (SliceBed::measure_bed_forces): the punch's load up, the others'
  // down, each the force the beads exert on that wall.  The planar slice's per-metre
  // figures have no meaning here and stay 0.
  const SectorWallLoads loads = wall_loads();
  balance.punch_N = loads.punch.axial_N;
  balance.bed_on_sheet_N = -loads.sheet.axial_N;
  balance.chamber_N = -loads.chamber.axial_N - loads.mirror_planes_N.y;
}

double SectorBed::carried_by_beads_N() const {
  const dem::SphereStore& s = spheres.spheres();
  double net_y = 0.0;
  double weight = 0.0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    net_y += s.force_N[k].y;
    weight -= s.mass_kg[k] * spheres.settings().gravity_m_per_s2.y;
  }
  return ring_scale() * (-net_y - weight);
}

double SectorBed::weight_N(const double gravity_m_per_s2) const {
  double mass_kg = 0.0;
  for (const double m : spheres.spheres().mass_kg) mass_kg += m;
  return ring_scale() * mass_kg * gravity_m_per_s2;
}

std::size_t SectorBed::beads_below(const double y_m) const {
  const auto& positions = spheres.spheres().position_m;
  return static_cast<std::size_t>(
      std::count_if(positions.begin(), positions.end(), [y_m](const Vec3 x) { return x.y < y_m; }));
}

}  // namespace hgmf::coupling
