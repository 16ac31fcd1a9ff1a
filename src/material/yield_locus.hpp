#pragma once
// The sheet's yield function at one temperature, ready for the hot loops: Hill-48 or one of
// the non-quadratic functions, as a std::variant that the FE solver and the
// Marciniak-Kuczynski code visit once, outside their loops (no virtual call or model branch
// per point).  Every alternative answers the same calls:
//
//     equivalent_stress(PlaneStress)          phi [Pa]
//     gradient(PlaneStress)                   d phi / d s (the flow direction)
//     equivalent_strain(StrainIncrement)      the dual norm (work-conjugate to phi)
//     stress_direction(StrainIncrement)       s / phi(s) of the flow rule's inverse
//     inverse_flow(StrainIncrement)           both of the above at once
//     approximate_equivalent_strain(...)      the dual norm to 1e-6, cheaply (strain rates)
//     update(elasticity, flow, before, d)     the plane-stress return mapping
//     update(..., yield_before)               the same with flow.evaluate(eps_p) supplied
//     elastic_update(e, before, d, bound, u)  the elastic step alone, below a yield bound
#include <concepts>
#include <variant>

#include "material/hill48.hpp"
#include "material/non_quadratic_locus.hpp"
#include "material/sheet_material.hpp"
#include "material/yield_function.hpp"

namespace hgmf::material {

/// Hill-48 with normal anisotropy r (material/hill48.hpp) in the common form.
struct Hill48Locus {
  double r_value = 1.0;

  [[nodiscard]] double equivalent_stress(const PlaneStress& s) const noexcept {
    return hill48_equivalent_stress(s, r_value);
  }
  [[nodiscard]] PlaneStress gradient(const PlaneStress& s) const noexcept {
    return hill48_gradient(s, r_value);
  }
  [[nodiscard]] double equivalent_strain(const StrainIncrement& d) const noexcept {
    return hill48_equivalent_strain(d, r_value);
  }
  [[nodiscard]] PlaneStress stress_direction(const StrainIncrement& d) const noexcept {
    return hill48_stress_direction(d, r_value);
  }
  [[nodiscard]] InverseFlow inverse_flow(const StrainIncrement& d) const noexcept {
    return {hill48_equivalent_strain(d, r_value), hill48_stress_direction(d, r_value)};
  }
  [[nodiscard]] double approximate_equivalent_strain(const StrainIncrement& d) const noexcept {
    return hill48_equivalent_strain(d, r_value);  // closed form: exact at no extra cost
  }
  [[nodiscard]] StressUpdate update(const PlaneStressElasticity& elasticity,
                                    const FlowCurveSlice& flow, const MaterialPointState& before,
                                    const StrainIncrement& increment) const noexcept {
    return hill48_update(elasticity, r_value, flow, before, increment);
  }
  /// The same with flow.evaluate(before.eq_plastic_strain) supplied (a caller's cache).
  [[nodiscard]] StressUpdate update(const PlaneStressElasticity& elasticity,
                                    const FlowCurveSlice& flow, const MaterialPointState& before,
                                    const StrainIncrement& increment,
                                    const FlowValue& yield_before) const noexcept {
    return hill48_update(elasticity, r_value, flow, before, increment, yield_before);
  }
  bool elastic_update(const PlaneStressElasticity& elasticity, const MaterialPointState& before,
                      const StrainIncrement& increment, const double yield_bound_Pa,
                      StressUpdate& update) const noexcept {
    return hill48_elastic_update(elasticity, r_value, before, increment, yield_bound_Pa, update);
  }
};

/// What the loops need of a yield function.
template <class Locus>
concept PlaneStressLocus = requires(const Locus& locus, const PlaneStress& s,
                                    const StrainIncrement& d, const PlaneStressElasticity& e,
                                    const FlowCurveSlice& flow, const MaterialPointState& state,
                                    StressUpdate& update) {
  { locus.equivalent_stress(s) } -> std::same_as<double>;
  { locus.gradient(s) } -> std::same_as<PlaneStress>;
  { locus.equivalent_strain(d) } -> std::same_as<double>;
  { locus.stress_direction(d) } -> std::same_as<PlaneStress>;
  { locus.update(e, flow, state, d) } -> std::same_as<StressUpdate>;
  { locus.update(e, flow, state, d, FlowValue{}) } -> std::same_as<StressUpdate>;
  { locus.elastic_update(e, state, d, 0.0, update) } -> std::same_as<bool>;
};
static_assert(PlaneStressLocus<Hill48Locus>);
static_assert(PlaneStressLocus<NonQuadraticLocus>);

using YieldLocus = std::variant<Hill48Locus, NonQuadraticLocus>;

/// The yield function of `choice` for the normal anisotropy r.  Throws
/// ParameterError<SheetMaterialField> (r_intercept, yield_exponent or biaxial_yield_ratio
/// first) when it does not exist:
/// r <= -0.5 (Hill-48 not convex), r <= 0 for the non-quadratic functions (their weights
/// must be positive), an exponent outside [min_yield_exponent, max_yield_exponent], or no
/// Yld2000-2d function with these constants.
[[nodiscard]] YieldLocus make_yield_locus(const YieldFunction& choice, double r_value);

/// The sheet's yield function at a temperature (r from equation 2 there).
[[nodiscard]] YieldLocus yield_locus_at(const SheetMaterial& material, double temperature_C);

/// E(T) and nu of the sheet.
[[nodiscard]] PlaneStressElasticity elasticity_at(const SheetMaterial& material,
                                                  double temperature_C) noexcept;

}  // namespace hgmf::material
