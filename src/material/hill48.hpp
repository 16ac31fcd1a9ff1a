#pragma once
// Hill-48 plasticity of a sheet in plane stress with normal anisotropy r (planar isotropy),
// axes 1, 2 in the sheet plane, associated flow, isotropic hardening by the flow curve:
//
//     phi(s) = sqrt(s11^2 + s22^2 - 2r/(1+r) s11 s22 + 2(1+2r)/(1+r) s12^2) = sigma_y(eps_p)
//
// With sa = (s11+s22)/2, sb = (s11-s22)/2 it reads phi^2 = 2/(1+r) sa^2 + 2(1+2r)/(1+r)
// (sb^2 + s12^2), and isotropic plane-stress elasticity is diagonal in the same variables
// (sa = E/(1-nu) ea, sb = E/(1+nu) eb, s12 = G g12), so the plastic corrector of the
// return mapping is a closed-form scaling of the trial stress by the plastic multiplier,
// and the consistency condition is one scalar equation solved by safeguarded Newton
// (Simo & Hughes 1998, section 3.4; de Souza Neto, Peric & Owen 2008, section 9.4).
// See docs/material.md.
#include "material/plane_stress.hpp"
#include "material/sheet_material.hpp"

namespace hgmf::material {

/// Hill-48 equivalent stress phi [Pa] (formula above); r > -0.5.
[[nodiscard]] double hill48_equivalent_stress(const PlaneStress& stress, double r_value) noexcept;
/// d(phi)/d(s11, s22, s12): the plastic flow direction per unit equivalent plastic strain
/// (d e11p, d e22p, d g12p) = d eps_p * gradient.  Zero at zero stress.
[[nodiscard]] PlaneStress hill48_gradient(const PlaneStress& stress, double r_value) noexcept;

/// The equivalent plastic strain increment of a plastic strain increment (the dual norm of
/// phi): d eps_p^2 = 2(1+r) ea^2 + 2(1+r)/(1+2r) (eb^2 + g12^2/4), with ea = (e11+e22)/2,
/// eb = (e11-e22)/2.  Plastic work s : d eps_p = phi * d eps_p.
[[nodiscard]] double hill48_equivalent_strain(const StrainIncrement& plastic_increment,
                                              double r_value) noexcept;
/// The stress direction s / phi(s) that the associated flow rule maps onto the direction of
/// a plastic strain increment (inverse of hill48_gradient); zero for a zero increment.
[[nodiscard]] PlaneStress hill48_stress_direction(const StrainIncrement& plastic_increment,
                                                  double r_value) noexcept;

/// Return-mapping stress update: closed-form elastic predictor from the stress before the
/// increment, and, if the trial stress lies outside the yield surface sigma_y(eps_p) at this
/// strain rate [1/s] and temperature [degC], the plastic corrector (backward Euler, plane
/// stress exact).  E, nu and r are taken at `temperature_C`.  No allocation, no exceptions;
/// non-finite input gives non-finite output.
[[nodiscard]] StressUpdate hill48_update(const SheetMaterial& material,
                                         const MaterialPointState& before,
                                         const StrainIncrement& increment, double strain_rate_per_s,
                                         double temperature_C) noexcept;

/// The same update with the flow curve already frozen at the point's strain rate and
/// temperature (material.flow_at(rate, temperature_C)): lets a caller whose points share a
/// rate reuse the slice and skip its pow()/exp() per call.
[[nodiscard]] StressUpdate hill48_update(const SheetMaterial& material, const FlowCurveSlice& flow,
                                         const MaterialPointState& before,
                                         const StrainIncrement& increment,
                                         double temperature_C) noexcept;

/// The same update with the elasticity and r already taken at the point's temperature (the
/// form the yield-function dispatch calls, material/yield_locus.hpp).
[[nodiscard]] StressUpdate hill48_update(const PlaneStressElasticity& elasticity, double r_value,
                                         const FlowCurveSlice& flow,
                                         const MaterialPointState& before,
                                         const StrainIncrement& increment) noexcept;

/// The same with the flow curve's value at the strain before the increment,
/// `yield_before` = flow.evaluate(before.eq_plastic_strain), from a caller that has it
/// already (the FE solver's per-point cache); the result is the same bit for bit.
[[nodiscard]] StressUpdate hill48_update(const PlaneStressElasticity& elasticity, double r_value,
                                         const FlowCurveSlice& flow,
                                         const MaterialPointState& before,
                                         const StrainIncrement& increment,
                                         const FlowValue& yield_before) noexcept;

/// The elastic check alone, against a yield stress `yield_bound_Pa` no larger than that of
/// the point's flow curve at before.eq_plastic_strain: true, with `update` set to what
/// hill48_update() returns (the elastic step, the same bits, whatever the curve), if the
/// trial stress lies inside it; otherwise false and `update` is left as it was.
bool hill48_elastic_update(const PlaneStressElasticity& elasticity, double r_value,
                           const MaterialPointState& before, const StrainIncrement& increment,
                           double yield_bound_Pa, StressUpdate& update) noexcept;

}  // namespace hgmf::material
