#pragma once
// The confined compression's loading, written once for the disk slice and the sector of
// spheres: the indenter is driven down at a constant speed and the curve sampled at
// n_points axial strains equally spaced up to max_axial_strain (stopping early above
// max_axial_stress).  `Indenter` answers for its bed:
//   double y_m() const;                  // the indenter's face height
//   void step(std::size_t n);  double time_step_s() const;
//   double axial_stress_Pa() const;      // the indenter force over the cylinder's section
//   double porosity(double height_m) const;  // of the bed between the floor and height_m
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "dem/progress.hpp"
#include "dem/scenarios/confined_compression.hpp"

namespace hgmf::dem {

/// The curve from the bed top `top_m` (floor at y = 0, so the initial height is top_m).
template <class Indenter>
std::vector<CurvePoint> compression_curve(Indenter& indenter, const double top_m,
                                          const double speed_m_per_s, const double max_axial_strain,
                                          const double max_axial_stress_Pa,
                                          const std::size_t n_points,
                                          const ProgressCallback& progress) {
  const double initial_height_m = top_m;
  std::vector<CurvePoint> curve;
  curve.push_back({0.0, 0.0, indenter.porosity(initial_height_m)});
  const double dt = indenter.time_step_s();
  for (std::size_t k = 1; k <= n_points; ++k) {
    const double strain = max_axial_strain * static_cast<double>(k) / static_cast<double>(n_points);
    const double target_y = top_m - strain * initial_height_m;
    const double remaining = indenter.y_m() - target_y;
    const auto n_steps =
        static_cast<std::size_t>(std::max(1.0, std::round(remaining / (speed_m_per_s * dt))));
    indenter.step(n_steps);
    const double height = indenter.y_m();
    const double stress = indenter.axial_stress_Pa();
    curve.push_back({(top_m - height) / initial_height_m, stress, indenter.porosity(height)});
    report_progress(progress, static_cast<double>(k) / static_cast<double>(n_points),
                    "confined compression");
    if (stress > max_axial_stress_Pa) break;
  }
  return curve;
}

}  // namespace hgmf::dem
