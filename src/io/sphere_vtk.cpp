#include "io/sphere_vtk.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string_view>

#include "core/constants.hpp"

namespace hgmf::io::vtk {

namespace {

/// A map of the plane (x, z) that leaves y alone: a turn or a reflection.
struct AxisMap {
  std::array<double, 4> m{1.0, 0.0, 0.0, 1.0};  ///< row-major 2 x 2 on (x, z)
  double determinant = 1.0;

  [[nodiscard]] std::array<double, 3> apply(const double x, const double y,
                                            const double z) const noexcept {
    return {m[0] * x + m[1] * z, y, m[2] * x + m[3] * z};
  }
  [[nodiscard]] AxisMap then(const AxisMap& next) const noexcept {
    const auto& a = next.m;
    return {{a[0] * m[0] + a[1] * m[2], a[0] * m[1] + a[1] * m[3], a[2] * m[0] + a[3] * m[2],
             a[2] * m[1] + a[3] * m[3]},
            determinant * next.determinant};
  }
};

AxisMap turn_by(const double angle_rad) {
  if (angle_rad == 0.0) return {};
  const double c = std::cos(angle_rad);
  const double s = std::sin(angle_rad);
  return {{c, -s, s, c}, 1.0};
}

AxisMap reflection_across(const std::array<double, 2>& n) {
  // I - 2 n n^T.
  return {
      {1.0 - 2.0 * n[0] * n[0], -2.0 * n[0] * n[1], -2.0 * n[1] * n[0], 1.0 - 2.0 * n[1] * n[1]},
      -1.0};
}

std::vector<AxisMap> maps_of(const SectorCopies& copies) {
  const bool turns = copies.n_turns != 1;
  if (copies.n_turns < 1) throw std::invalid_argument("vtk sphere copies: n_turns must be >= 1");
  if (turns && !copies.mirror_normals_xz.empty()) {
    throw std::invalid_argument("vtk sphere copies: turns or mirror planes, not both");
  }
  std::vector<AxisMap> maps{AxisMap{}};
  for (int k = 1; k < copies.n_turns; ++k) maps.push_back(turn_by(k * copies.turn_rad));
  for (const auto& normal : copies.mirror_normals_xz) {
    // Each plane doubles the set: the copies so far, and each reflected.
    const AxisMap reflection = reflection_across(normal);
    const std::size_t n = maps.size();
    for (std::size_t k = 0; k < n; ++k) maps.push_back(maps[k].then(reflection));
  }
  return maps;
}

void check_length(const std::size_t actual, const std::size_t expected,
                  const std::string_view what) {
  if (actual != expected) {
    throw std::invalid_argument(
        fmt::format("vtk spheres: {} has {} values, expected {}", what, actual, expected));
  }
}

DataArray real_array(std::string name, const std::vector<double>& values, const int n_components,
                     const ScalarType precision) {
  return precision == ScalarType::float32 ? float32_array(std::move(name), values, n_components)
                                          : float64_array(std::move(name), values, n_components);
}

}  // namespace

SectorCopies periodic_sector_copies(const double sector_rad) {
  if (!(sector_rad > 0.0 && sector_rad <= pi)) {
    throw std::invalid_argument(fmt::format(
        "vtk sphere copies: a periodic sector's angle must be in (0, pi], got {}", sector_rad));
  }
  return {static_cast<int>(std::lround(2.0 * pi / sector_rad)), sector_rad, {}};
}

SectorCopies mirror_plane_copies(const std::span<const std::array<double, 2>> normals_xz) {
  if (normals_xz.size() > 2) {
    throw std::invalid_argument("vtk sphere copies: at most two mirror planes (a quadrant)");
  }
  SectorCopies copies;
  for (const auto& n : normals_xz) {
    const double length = std::hypot(n[0], n[1]);
    if (!(length > 0.0) || !std::isfinite(length)) {
      throw std::invalid_argument("vtk sphere copies: a mirror plane's normal is zero");
    }
    copies.mirror_normals_xz.push_back({n[0] / length, n[1] / length});
  }
  if (copies.mirror_normals_xz.size() == 2) {
    const auto& a = copies.mirror_normals_xz[0];
    const auto& b = copies.mirror_normals_xz[1];
    if (std::abs(a[0] * b[0] + a[1] * b[1]) > 1e-12) {
      throw std::invalid_argument("vtk sphere copies: two mirror planes must be perpendicular");
    }
  }
  return copies;
}

PolyData sphere_polydata(const SphereArrays& spheres, const SectorCopies& copies,
                         const ScalarType precision) {
  const std::size_t n = spheres.radius_m.size();
  check_length(spheres.position_m.size(), 3 * n, "position_m");
  check_length(spheres.velocity_m_per_s.size(), 3 * n, "velocity_m_per_s");
  check_length(spheres.angular_velocity_rad_per_s.size(), 3 * n, "angular_velocity_rad_per_s");
  check_length(spheres.force_N.size(), 3 * n, "force_N");
  check_length(spheres.id.size(), n, "id");
  const std::vector<AxisMap> maps = maps_of(copies);
  const std::size_t n_points = maps.size() * n;
  PolyData data;
  data.points.reserve(3 * n_points);
  std::vector<double> radius, velocity, spin, force;
  std::vector<std::int64_t> id;
  std::vector<std::int32_t> copy;
  const auto append = [](std::vector<double>& out, const std::array<double, 3>& v) {
    out.insert(out.end(), v.begin(), v.end());
  };
  for (std::size_t c = 0; c < maps.size(); ++c) {
    const AxisMap& map = maps[c];
    for (std::size_t k = 0; k < n; ++k) {
      const auto at = [&](const std::span<const double> v) {
        return map.apply(v[3 * k], v[3 * k + 1], v[3 * k + 2]);
      };
      append(data.points, at(spheres.position_m));
      append(velocity, at(spheres.velocity_m_per_s));
      append(force, at(spheres.force_N));
      std::array<double, 3> w = at(spheres.angular_velocity_rad_per_s);
      if (map.determinant < 0.0) {
        for (double& component : w) component = -component;  // an axial vector
      }
      append(spin, w);
      radius.push_back(spheres.radius_m[k]);
      id.push_back(spheres.id[k]);
      copy.push_back(static_cast<std::int32_t>(c));
    }
  }
  data.verts.connectivity.resize(n_points);
  data.verts.offsets.resize(n_points);
  std::iota(data.verts.connectivity.begin(), data.verts.connectivity.end(), std::int64_t{0});
  std::iota(data.verts.offsets.begin(), data.verts.offsets.end(), std::int64_t{1});
  data.point_data.push_back(real_array("radius_m", radius, 1, precision));
  data.point_data.push_back(real_array("velocity_m_per_s", velocity, 3, precision));
  data.point_data.push_back(real_array("angular_velocity_rad_per_s", spin, 3, precision));
  data.point_data.push_back(real_array("force_N", force, 3, precision));
  data.point_data.push_back(int64_array("id", id));
  data.point_data.push_back(int32_array("copy", copy));
  return data;
}

SphereArrayStorage sphere_arrays_of(const dem::SphereSystem& system) {
  return sphere_arrays_of(system.spheres());
}

SphereArrayStorage sphere_arrays_of(const dem::SphereStore& s) {
  SphereArrayStorage out;
  const auto flatten = [](std::vector<double>& into, const std::vector<Vec3>& vectors) {
    into.reserve(3 * vectors.size());
    for (const Vec3 v : vectors) into.insert(into.end(), {v.x, v.y, v.z});
  };
  flatten(out.position_m, s.position_m);
  flatten(out.velocity_m_per_s, s.velocity_m_per_s);
  flatten(out.angular_velocity_rad_per_s, s.angular_velocity_rad_per_s);
  flatten(out.force_N, s.force_N);
  out.radius_m = s.radius_m;
  out.id.assign(s.id.begin(), s.id.end());
  return out;
}

SectorCopies sector_copies_of(const dem::SphereSystem& system) {
  if (!system.periodic_sector()) return {};
  return periodic_sector_copies(system.settings().periodic_sector_rad);
}

}  // namespace hgmf::io::vtk
