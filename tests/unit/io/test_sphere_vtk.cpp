// The round bed's sphere files (io/sphere_vtk.hpp), read back with the tests' own reader:
// the point count, the arrays' values, and the copies round the axis (a periodic sector's
// turns by k Theta, a quadrant's reflections, the angular velocity reflecting as an axial
// vector) against positions computed here from each sphere's radius and azimuth.
#include "io/sphere_vtk.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/constants.hpp"
#include "unit/io/vtk_test_reader.hpp"

namespace hgmf::io::vtk {
namespace {

using namespace reading;  // NOLINT(google-build-using-namespace): the test reader

// Three spheres at (rho, phi, y) = (2, 0.2, 1), (3, 0.9, 2), (0, 0, 3) mm.
struct Spheres {
  std::vector<double> rho{2e-3, 3e-3, 0.0}, phi{0.2, 0.9, 0.0}, y{1e-3, 2e-3, 3e-3};
  std::vector<double> position, radius{1e-4, 1.5e-4, 2e-4}, velocity, spin, force;
  std::vector<std::int64_t> id{7, 3, 11};
  Spheres() {
    for (std::size_t k = 0; k < 3; ++k) {
      position.insert(position.end(), {rho[k] * std::cos(phi[k]), y[k], rho[k] * std::sin(phi[k])});
      const double u = static_cast<double>(k + 1);
      velocity.insert(velocity.end(), {0.1 * u, -0.2 * u, 0.3 * u});
      spin.insert(spin.end(), {10.0 * u, 20.0, -30.0 * u});
      force.insert(force.end(), {1e-3 * u, -2e-3, 5e-4 * u});
    }
  }
  [[nodiscard]] SphereArrays arrays() const {
    return {position, radius, velocity, spin, force, id};
  }
};

// The file as written (uncompressed, so that the reader needs no inflate) and parsed.
ParsedFile written_and_read(const PolyData& data) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      ("hgmf_sphere_vtk_" + std::to_string(::getpid()) + "_" +
       ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".vtp");
  write_vtp(path, data, Compression::none);
  std::ifstream stream(path, std::ios::binary);
  std::ostringstream content;
  content << stream.rdbuf();
  stream.close();
  std::filesystem::remove(path);
  return parse(content.str());
}

TEST(SphereVtk, APeriodicSectorsTurnedCopiesReadBack) {
  const Spheres s;
  const double theta = pi / 3.0;
  const SectorCopies copies = periodic_sector_copies(theta);
  ASSERT_EQ(copies.n_turns, 6);
  const ParsedFile file = written_and_read(sphere_polydata(s.arrays(), copies));
  EXPECT_EQ(file.piece.at("NumberOfPoints"), "18");
  EXPECT_EQ(file.piece.at("NumberOfVerts"), "18");
  const std::vector<double> points = doubles(file, "Points/Points");
  const std::vector<double> radius = doubles(file, "PointData/radius_m");
  const std::vector<double> velocity = doubles(file, "PointData/velocity_m_per_s");
  const std::vector<std::int64_t> id = ids(file, "PointData/id");
  const std::vector<std::int32_t> copy = values_of<std::int32_t>(file, "PointData/copy", "Int32");
  ASSERT_EQ(points.size(), 54U);
  ASSERT_EQ(copy.size(), 18U);
  for (int c = 0; c < 6; ++c) {
    for (std::size_t k = 0; k < 3; ++k) {
      const std::size_t p = 3 * static_cast<std::size_t>(c) + k;
      const double phi = s.phi[k] + c * theta;
      EXPECT_NEAR(points[3 * p], s.rho[k] * std::cos(phi), 1e-15) << c << " " << k;
      EXPECT_EQ(points[3 * p + 1], s.y[k]);
      EXPECT_NEAR(points[3 * p + 2], s.rho[k] * std::sin(phi), 1e-15) << c << " " << k;
      EXPECT_EQ(radius[p], s.radius[k]);
      EXPECT_EQ(id[p], s.id[k]);
      EXPECT_EQ(copy[p], c);
      // The velocity turned by c Theta: its cylindrical components are the sphere's own.
      const double a = c * theta;
      EXPECT_NEAR(velocity[3 * p],
                  std::cos(a) * s.velocity[3 * k] - std::sin(a) * s.velocity[3 * k + 2], 1e-15);
      EXPECT_EQ(velocity[3 * p + 1], s.velocity[3 * k + 1]);
    }
  }
  // The simulated spheres themselves (copy 0) bit for bit.
  expect_bits(std::vector<double>(points.begin(), points.begin() + 9),
              std::vector<double>(s.position.begin(), s.position.end()), "copy 0");
}

TEST(SphereVtk, AQuadrantsReflectionsReadBack) {
  const Spheres s;
  const std::vector<std::array<double, 2>> planes{{0.0, 1.0}, {1.0, 0.0}};  // z = 0, x = 0
  const ParsedFile file =
      written_and_read(sphere_polydata(s.arrays(), mirror_plane_copies(planes)));
  EXPECT_EQ(file.piece.at("NumberOfPoints"), "12");
  const std::vector<double> points = doubles(file, "Points/Points");
  const std::vector<double> spin = doubles(file, "PointData/angular_velocity_rad_per_s");
  const std::vector<double> force = doubles(file, "PointData/force_N");
  // Copy c: (sx x, y, sz z) with (sx, sz) = (1, 1), (1, -1), (-1, 1), (-1, -1); a
  // reflection's spin is -R w, a half turn's (two reflections) R w.
  const double sx[4] = {1.0, 1.0, -1.0, -1.0};
  const double sz[4] = {1.0, -1.0, 1.0, -1.0};
  for (std::size_t c = 0; c < 4; ++c) {
    const double det = sx[c] * sz[c];
    for (std::size_t k = 0; k < 3; ++k) {
      const std::size_t p = 3 * c + k;
      EXPECT_EQ(points[3 * p], sx[c] * s.position[3 * k]) << c << " " << k;
      EXPECT_EQ(points[3 * p + 1], s.position[3 * k + 1]);
      EXPECT_EQ(points[3 * p + 2], sz[c] * s.position[3 * k + 2]);
      EXPECT_EQ(force[3 * p], sx[c] * s.force[3 * k]);
      EXPECT_EQ(force[3 * p + 2], sz[c] * s.force[3 * k + 2]);
      EXPECT_EQ(spin[3 * p], det * sx[c] * s.spin[3 * k]);
      EXPECT_EQ(spin[3 * p + 1], det * s.spin[3 * k + 1]);
      EXPECT_EQ(spin[3 * p + 2], det * sz[c] * s.spin[3 * k + 2]);
    }
  }
  // A half: one plane, two copies.
  const std::vector<std::array<double, 2>> half{{0.0, 2.0}};  // normalised
  EXPECT_EQ(sphere_polydata(s.arrays(), mirror_plane_copies(half)).n_points(), 6U);
}

TEST(SphereVtk, ASphereSystemsArraysAndCopies) {
  dem::SphereSettings settings;
  settings.periodic_sector_rad = pi / 2.0;
  dem::SphereSystem system(settings);
  const dem::MaterialIndex m = system.add_material({1e5, 4e4, 0.3, 3900.0, 3e11, 0.25});
  system.add_sphere({2e-3, 1e-3, 1e-3}, 1e-4, m, {0.1, 0.0, 0.0});
  system.add_sphere({1e-3, 1e-3, 2e-3}, 2e-4, m);
  const SphereArrayStorage arrays = sphere_arrays_of(system);
  const PolyData data = sphere_polydata(arrays.view(), sector_copies_of(system));
  EXPECT_EQ(data.n_points(), 8U);  // 4 copies of a quarter
  EXPECT_EQ(arrays.position_m[0], 2e-3);
  EXPECT_EQ(arrays.velocity_m_per_s[0], 0.1);
  EXPECT_EQ(arrays.radius_m[1], 2e-4);
  EXPECT_EQ(arrays.id[1], 1);
  dem::SphereSystem plain(dem::SphereSettings{});
  EXPECT_EQ(sector_copies_of(plain).n_turns, 1);
}

TEST(SphereVtk, RefusesInconsistentInput) {
  const Spheres s;
  SphereArrays short_radius = s.arrays();
  short_radius.force_N = std::span<const double>(s.force).first(6);
  EXPECT_THROW((void)sphere_polydata(short_radius), std::invalid_argument);
  SectorCopies both = periodic_sector_copies(pi / 2.0);
  both.mirror_normals_xz.push_back({0.0, 1.0});
  EXPECT_THROW((void)sphere_polydata(s.arrays(), both), std::invalid_argument);
  const std::vector<std::array<double, 2>> oblique{{0.0, 1.0}, {1.0, 1.0}};
  EXPECT_THROW((void)mirror_plane_copies(oblique), std::invalid_argument);
  EXPECT_THROW((void)periodic_sector_copies(4.0), std::invalid_argument);
}

}  // namespace
}  // namespace hgmf::io::vtk
