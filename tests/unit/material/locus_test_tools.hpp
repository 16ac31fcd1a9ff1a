#pragma once
// Checks shared by the yield-function tests: finite-difference gradients of an equivalent
// stress, a sampled convexity test of a locus, random stress states.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "material/plane_stress.hpp"

namespace hgmf::material::testing {

/// Stress states that cover the plane: principal ratios from equibiaxial to pure shear and
/// beyond, with shear, of both signs.
inline std::vector<PlaneStress> sample_stresses(const int n = 40, const unsigned seed = 7) {
  std::mt19937 engine(seed);
  std::uniform_real_distribution<double> uniform(-300e6, 300e6);
  std::vector<PlaneStress> out{{200e6, 0, 0},        {0, 200e6, 0},       {200e6, 200e6, 0},
                               {200e6, -200e6, 0},   {0, 0, 100e6},       {150e6, 75e6, 0},
                               {-120e6, 30e6, 20e6}, {100e6, 99.9e6, 1e3}};
  for (int i = 0; i < n; ++i) out.push_back({uniform(engine), uniform(engine), uniform(engine)});
  return out;
}

/// Central differences of phi along s11, s22, s12 with a step relative to |s|.
template <class Phi>
PlaneStress finite_difference_gradient(const Phi& phi, const PlaneStress& s) {
  const double h =
      1e-6 * std::max({std::abs(s.s11_Pa), std::abs(s.s22_Pa), std::abs(s.s12_Pa), 1.0});
  return {
      (phi({s.s11_Pa + h, s.s22_Pa, s.s12_Pa}) - phi({s.s11_Pa - h, s.s22_Pa, s.s12_Pa})) / (2 * h),
      (phi({s.s11_Pa, s.s22_Pa + h, s.s12_Pa}) - phi({s.s11_Pa, s.s22_Pa - h, s.s12_Pa})) / (2 * h),
      (phi({s.s11_Pa, s.s22_Pa, s.s12_Pa + h}) - phi({s.s11_Pa, s.s22_Pa, s.s12_Pa - h})) /
          (2 * h)};
}

/// The locus phi = 1 sampled in the principal-stress plane (n points around the origin) is
/// convex: every turn between successive chords has the same sign.  Returns the smallest
/// normalised turn (>= 0 for a convex polygon traversed counter-clockwise).
template <class Phi>
double smallest_turn(const Phi& phi, const int n = 1440) {
  std::vector<double> x(static_cast<std::size_t>(n));
  std::vector<double> y(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double angle = 2.0 * 3.14159265358979323846 * k / n;
    const double c = std::cos(angle);
    const double s = std::sin(angle);
    const double value = phi(PlaneStress{c, s, 0.0});
    x[static_cast<std::size_t>(k)] = c / value;
    y[static_cast<std::size_t>(k)] = s / value;
  }
  double smallest = 1e300;
  for (int k = 0; k < n; ++k) {
    const auto i0 = static_cast<std::size_t>((k + n - 1) % n);
    const auto i1 = static_cast<std::size_t>(k);
    const auto i2 = static_cast<std::size_t>((k + 1) % n);
    const double ax = x[i1] - x[i0], ay = y[i1] - y[i0];
    const double bx = x[i2] - x[i1], by = y[i2] - y[i1];
    const double turn = (ax * by - ay * bx) / (std::hypot(ax, ay) * std::hypot(bx, by));
    smallest = std::min(smallest, turn);
  }
  return smallest;
}

/// Rotating the stress in the sheet plane by angle (rad).
inline PlaneStress rotated(const PlaneStress& s, const double angle) {
  const double c = std::cos(angle);
  const double n = std::sin(angle);
  return {c * c * s.s11_Pa + n * n * s.s22_Pa + 2 * c * n * s.s12_Pa,
          n * n * s.s11_Pa + c * c * s.s22_Pa - 2 * c * n * s.s12_Pa,
          c * n * (s.s22_Pa - s.s11_Pa) + (c * c - n * n) * s.s12_Pa};
}

}  // namespace hgmf::material::testing
