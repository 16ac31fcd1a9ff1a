#pragma once
// The `hgmf bulge` scenario (interface.md): the sheet under a rising uniform pressure on its
// upper face, either clamped at a circle (the hydraulic bulge test) or lying in the full
// conical-part tooling of spec section 4 (the fluid-medium baseline that the granular
// medium is compared with).  A library driver: plain parameters in, history out; the
// command line and the CSV writing live in app/io.
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "fe/conical_tooling.hpp"
#include "fe/energy_account.hpp"
#include "fe/sheet_solver.hpp"
#include "material/sheet_material.hpp"

namespace hgmf::fe {

enum class BulgeSetup {
  clamped_circle,   ///< sheet clamped (no motion, no rotation) at clamp_radius_m
  conical_tooling,  ///< blank on the die face under the blank holder, free to draw in
};

/// Parameters, SI, with the defaults of spec sections 3-5 (source values unless noted).
struct BulgeParameters {
  BulgeSetup setup = BulgeSetup::clamped_circle;
  double clamp_radius_m = 0.040;       ///< clamped setup: a = d0/2, the die opening radius
  ConicalToolingParameters tooling{};  ///< tooling setup (its blank, gap, friction)
  double sheet_thickness_m = 1.0e-3;   ///< t0 (source)
  double temperature_C = 250.0;        ///< (source)
  material::SheetMaterial material{};  ///< AA7075 (source)
  double element_size_m = 0.5e-3;      ///< target element length along the radius (assumed)
  int n_thickness_points = 7;          ///< Simpson points (source: 7)
  double max_pressure_Pa = 20e6;       ///< the ramp ends here (assumed)
  /// Physical pressure rate [Pa/s] (assumed: 0.1 MPa/s, a hydraulic bulge test of a few
  /// minutes); with the simulated ramp it fixes the time scale of spec section 5.
  double pressure_rate_Pa_per_s = 0.1e6;
  /// Simulated ramp duration [s]; 0: `ramp_periods` periods of the sheet's lowest
  /// membrane mode, long enough for a quasi-static response.
  double simulated_ramp_time_s = 0.0;
  double ramp_periods = 40.0;
  /// Mass-proportional damping [1/s]; negative: automatic, c = omega_1 (half critical
  /// for the lowest membrane mode).
  double damping_per_s = -1.0;
  double mass_scaling_target_step_s = 0.0;  ///< 0: no mass scaling
  double max_pole_height_m = 0.050;         ///< stop when the pole has moved this far
  double min_pole_thickness_ratio = 0.5;    ///< stop when the pole has thinned to this (burst)
  int n_output_points = 200;                ///< history rows over the ramp
};

struct BulgeHistoryPoint {
  double time_s = 0.0;  ///< physical time (simulated time times the time scale)
  double pressure_Pa = 0.0;
  double pole_height_m = 0.0;        ///< how far the pole (the node on the axis) has moved down
  double pole_thickness_m = 0.0;     ///< thickness of the element at the pole
  double kinetic_to_internal = 0.0;  ///< the quasi-static check
};

struct BulgeResult {
  std::vector<BulgeHistoryPoint> history;
  std::vector<ElementResult> sheet;  ///< per element at the end
  std::vector<Vec2> nodes_m;         ///< final node positions (mid-surface)
  EnergyAccount energy;
  double time_scale = 1.0;         ///< physical per simulated time
  double die_reaction_N = 0.0;     ///< axial force on the die at the end (tooling setup)
  double holder_reaction_N = 0.0;  ///< axial force on the holder at the end (tooling setup)
  double pressure_force_N = 0.0;   ///< axial resultant of the pressure at the end
  long steps = 0;
  std::string stop_reason;
};

/// Progress: fraction of the ramp done and a line for the log (with the quasi-static check).
using ProgressCallback = std::function<void(double fraction_done, std::string_view what)>;

/// Runs the scenario.  Throws hgmf::InputError for invalid parameters (tooling checks of
/// fe/conical_tooling.hpp, non-positive sizes or rates) and hgmf::RunError if the solution
/// goes non-finite.
[[nodiscard]] BulgeResult run_bulge(const BulgeParameters& parameters,
                                    const ProgressCallback& progress = {});

}  // namespace hgmf::fe
