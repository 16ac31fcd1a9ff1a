#include "coupling/flange_analysis.hpp"

#include <cmath>
#include <variant>

#include "core/constants.hpp"
#include "fe/wrinkle_restraint.hpp"
#include "material/yield_locus.hpp"

namespace hgmf::coupling {
namespace {

// The wave numbers searched: far beyond the critical ones of the default flange (tens), and
// cheap (a few microseconds each for a flange of some fifty elements).
constexpr int max_waves = 1000;

// Through-thickness mean of the equivalent plastic strain of an element.
double mean_plastic_strain(const fe::SheetSolver& sheet, const std::size_t element) {
  const auto n = static_cast<std::size_t>(sheet.n_thickness_points());
  double sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) sum += sheet.state().eq_plastic_strain[element * n + k];
  return sum / static_cast<double>(n);
}

}  // namespace

FlangeAnalysis analyse_flange(const FlangeAnalysisInput& input) {
  const fe::SheetSolver& sheet = *input.sheet;
  const fe::SheetState& state = sheet.state();
  const material::SheetMaterial& material = sheet.material();
  const auto n_elements = static_cast<std::size_t>(sheet.n_elements());
  FlangeAnalysis analysis;
  analysis.height_m.assign(n_elements, 0.0);
  analysis.restraint_cap_N.assign(n_elements + 1, 0.0);

  const double hinge_m = fe::die_geometry(input.tooling).flat_face_start_radius_m;
  const double lowest_z_m = -input.tooling.sheet_thickness_m;
  std::size_t first = n_elements;
  for (std::size_t e = 0; e < n_elements; ++e) {
    if (state.r_m[e] >= hinge_m && state.z_m[e] >= lowest_z_m && state.z_m[e + 1] >= lowest_z_m) {
      first = e;
      break;
    }
  }
  analysis.first_flange_element = static_cast<int>(first);
  if (first == n_elements) return analysis;

  const double youngs_Pa = material.youngs_modulus_Pa(input.temperature_C);
  const double nu = material.poisson_ratio;
  // Bending of the wave is plane strain along the radius: the radial stress of the sheet's
  // yield locus in plane strain (d e_hoop = 0) over its equivalent stress, (1 + r) /
  // sqrt(1 + 2 r) for Hill-48.
  const material::YieldLocus locus = material::yield_locus_at(material, input.temperature_C);
  const double plane_strain_factor = std::visit(
      [](const auto& yield) {
        return yield.stress_direction(material::StrainIncrement{1.0, 0.0, 0.0}).s11_Pa;
      },
      locus);
  std::vector<fe::FlangeElement> flange;
  std::vector<double> yield_Pa;
  for (std::size_t e = first; e < n_elements; ++e) {
    const double eps_p = mean_plastic_strain(sheet, e);
    const double hardening_Pa =
        material.hardening_modulus_Pa(eps_p, input.strain_rate_per_s, input.temperature_C);
    fe::FlangeElement element;
    element.inner_radius_m = state.r_m[e];
    element.outer_radius_m = state.r_m[e + 1];
    element.thickness_m = state.thickness_m[e];
    element.radial_force_N_per_m = sheet.membrane_meridional_N_per_m(static_cast<int>(e));
    element.hoop_force_N_per_m = sheet.membrane_hoop_N_per_m(static_cast<int>(e));
    element.bending_stiffness_N_m =
        fe::plate_bending_stiffness(youngs_Pa, hardening_Pa, eps_p > 0.0, element.thickness_m, nu);
    flange.push_back(element);
    yield_Pa.push_back(plane_strain_factor * material.flow_stress_Pa(eps_p, input.strain_rate_per_s,
                                                                     input.temperature_C));
  }
  analysis.wrinkling =
      fe::analyse_flange_wrinkling(flange, hinge_m, input.tooling.holder_gap_m, nu, max_waves);
  for (std::size_t k = 0; k < flange.size(); ++k)
    analysis.height_m[first + k] = analysis.wrinkling.height_m[k];

  const fe::FlangeFlow flow{yield_Pa, youngs_Pa / (1.0 - nu * nu),
                            input.tooling.friction_coefficient};
  const std::vector<fe::ElementRestraint> restraint =
      fe::wrinkle_restraint(flange, analysis.wrinkling, flow);
  for (std::size_t k = 0; k < flange.size(); ++k) {
    // A rise in radial force per unit length across the element, times the ring 2 pi r,
    // shared by its two nodes.
    const double ring_m = 2.0 * pi * 0.5 * (flange[k].inner_radius_m + flange[k].outer_radius_m);
    const double bending_N = restraint[k].bending_N_per_m * ring_m;
    const double friction_N = restraint[k].friction_N_per_m * ring_m;
    analysis.restraint_bending_N += bending_N;
    analysis.restraint_friction_N += friction_N;
    analysis.restraint_cap_N[first + k] += 0.5 * (bending_N + friction_N);
    analysis.restraint_cap_N[first + k + 1] += 0.5 * (bending_N + friction_N);
  }
  return analysis;
}

}  // namespace hgmf::coupling
