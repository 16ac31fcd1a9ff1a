#pragma once
// A non-quadratic yield function of a sheet with normal anisotropy (planar isotropy), in
// plane stress, with associated flow and its return mapping.  Planar isotropy makes the
// function depend on the principal stresses only; in the variables
//
//     S = (s11 + s22) / 2            (mean in-plane stress)
//     R = sqrt(((s11 - s22) / 2)^2 + s12^2)   (radius of Mohr's circle, >= 0)
//
// (principal stresses S + R and S - R) it reads
//
//     phi(S, R) = ( sum_i w_i |cS_i S + cR_i R|^a / W )^(1/a),   i = 1, 2, 3,
//
// which holds Hosford's 1979 function with normal anisotropy (material/hosford.hpp) and
// Barlat et al.'s Yld2000-2d with its alphas reduced to planar isotropy
// (material/yld2000.hpp); a = 2 gives Hill-48 (material/hill48.hpp).  phi is homogeneous of
// degree 1, even in S and in R, and convex for w_i >= 0 and a >= 1.
//
// Because elasticity is isotropic and the flow is normal to phi, a trial stress and its
// returned stress share their principal axes (the deviator only shrinks), so the return
// mapping is a problem in (S, R, d lambda): Newton on three equations with a line search,
// started by a cutting-plane step, with sub-stepping as the last resort (the closest-point
// projection of de Souza Neto, Peric & Owen 2008, sections 7.2 and 8.1; Simo & Hughes 1998,
// section 3.6).
// The inverse of the flow rule (strain direction -> stress on the locus), needed by the
// Marciniak-Kuczynski code, is a one-dimensional root search along the locus.
// See docs/material.md.
#include <array>

#include "material/flow_law.hpp"
#include "material/plane_stress.hpp"

namespace hgmf::material {

/// phi and its derivatives in (S, R) at one point.
struct LocusDerivatives {
  double value = 0;  ///< phi [Pa]
  double d_s = 0;    ///< d phi / d S
  double d_r = 0;    ///< d phi / d R
  double d_ss = 0;   ///< second derivatives [1/Pa]
  double d_sr = 0;
  double d_rr = 0;
};

/// The sums over the terms of w |u|^a, w |u|^(a-2) u (cS, cR) and w |u|^(a-2) (cS, cR)^2 at
/// one point: F and its derivatives without their factors a and a (a - 1).
struct TermSums {
  double f = 0, f_s = 0, f_r = 0, f_ss = 0, f_sr = 0, f_rr = 0;
};

class NonQuadraticLocus {
 public:
  /// One term w |cS S + cR R|^a of the sum.
  struct Term {
    double weight;  ///< w >= 0
    double coefficient_s;
    double coefficient_r;
  };
  /// The function (sum_i w_i |cS_i S + cR_i R|^a / normaliser)^(1/a); exponent a in
  /// [min_yield_exponent, max_yield_exponent] (material/yield_function.hpp) and weights
  /// >= 0 are the caller's to ensure (hosford_locus() and yld2000_locus() do).
  NonQuadraticLocus(const std::array<Term, 3>& terms, double normaliser, double exponent) noexcept;

  [[nodiscard]] double exponent() const noexcept { return exponent_; }
  [[nodiscard]] const std::array<Term, 3>& terms() const noexcept { return terms_; }

  /// phi(S, R) [Pa], R >= 0.
  [[nodiscard]] double value(double mean_Pa, double radius_Pa) const noexcept;
  /// phi, its gradient and its Hessian in (S, R); all zero at S = R = 0.
  [[nodiscard]] LocusDerivatives derivatives(double mean_Pa, double radius_Pa) const noexcept;

  /// Equivalent stress phi(s) [Pa].
  [[nodiscard]] double equivalent_stress(const PlaneStress& stress) const noexcept;
  /// d phi / d(s11, s22, s12): the plastic strain increment (d e11p, d e22p, d g12p) per unit
  /// equivalent plastic strain.  Zero at zero stress.
  [[nodiscard]] PlaneStress gradient(const PlaneStress& stress) const noexcept;
  /// The equivalent plastic strain of a plastic strain increment (the dual norm of phi:
  /// s : d eps = phi(s) d eps_p for the stress s that the flow rule maps onto d eps).
  [[nodiscard]] double equivalent_strain(const StrainIncrement& plastic_increment) const noexcept;
  /// The stress s / phi(s) whose flow direction is that of the increment (the inverse of
  /// gradient()); zero for a zero increment.
  [[nodiscard]] PlaneStress stress_direction(
      const StrainIncrement& plastic_increment) const noexcept;
  /// Both at once (one search along the locus).
  [[nodiscard]] InverseFlow inverse_flow(const StrainIncrement& plastic_increment) const noexcept;
  /// equivalent_strain() without the search: the plastic work with a stress interpolated
  /// between tabulated points of the locus, low by at most 0.17 % at a = 8 (0.43 % at 16).
  /// For a strain rate that only has to be right to a per cent (the FE's flow-law rate: 5 %
  /// rate buckets; eq. 1's stress moves by m times the error, 4e-5).
  [[nodiscard]] double approximate_equivalent_strain(
      const StrainIncrement& plastic_increment) const noexcept;

  /// Return-mapping stress update: elastic predictor, and if the trial stress lies outside
  /// phi = sigma_y(eps_p) of the frozen flow curve, the backward-Euler plastic corrector
  /// (plane stress exact).  No allocation, no exceptions; non-finite input gives non-finite
  /// output.
  [[nodiscard]] StressUpdate update(const PlaneStressElasticity& elasticity,
                                    const FlowCurveSlice& flow, const MaterialPointState& before,
                                    const StrainIncrement& increment) const noexcept;
  /// The same update with the flow curve's value at the point's strain before the increment,
  /// `yield_before` = flow.evaluate(before.eq_plastic_strain), supplied by a caller that has
  /// it already (the FE solver keeps it per point while the point stays elastic): saves the
  /// elastic check its pow(); the result is the same bit for bit.
  [[nodiscard]] StressUpdate update(const PlaneStressElasticity& elasticity,
                                    const FlowCurveSlice& flow, const MaterialPointState& before,
                                    const StrainIncrement& increment,
                                    const FlowValue& yield_before) const noexcept;
  /// The elastic check alone, against a yield stress `yield_bound_Pa` no larger than that of
  /// the point's flow curve at before.eq_plastic_strain: if the trial stress lies inside it,
  /// `update` gets what update() returns (the elastic step, the same bits, whatever the
  /// curve) and the result is true; otherwise false and `update` is left as it was.  Lets
  /// the FE solver settle its elastic points before it finds their strain rate.
  bool elastic_update(const PlaneStressElasticity& elasticity, const MaterialPointState& before,
                      const StrainIncrement& increment, double yield_bound_Pa,
                      StressUpdate& update) const noexcept;

 private:
  [[nodiscard]] TermSums term_sums(double x, double y) const noexcept;
  /// phi(S, R) > stress, decided without the root of phi.
  [[nodiscard]] bool is_outside(double mean_Pa, double radius_Pa, double stress_Pa) const noexcept;
  /// The point t in [0, 1] of the segment (S, R) = (1 - t, t) where phi's gradient is
  /// parallel to (mean, radius) >= 0 (the strain increment's mean and Mohr radius).
  [[nodiscard]] double normal_point(double mean, double radius) const noexcept;
  /// One backward-Euler return from the trial (S, R), whose yield stress before the step is
  /// initial_yield: the returned (S, R), d lambda and phi_S there; false if Newton did not
  /// converge.
  bool plastic_return(double mean_trial_Pa, double radius_trial_Pa, double eq_plastic_strain,
                      const FlowValue& initial_yield, const PlaneStressElasticity& elasticity,
                      const FlowCurveSlice& flow, double& mean_Pa, double& radius_Pa,
                      double& multiplier, double& mean_gradient) const noexcept;
  [[nodiscard]] StressUpdate update_once(const PlaneStressElasticity& elasticity,
                                         const FlowCurveSlice& flow,
                                         const MaterialPointState& before,
                                         const StrainIncrement& increment,
                                         const FlowValue& yield_before,
                                         bool& converged) const noexcept;

  std::array<Term, 3> terms_;
  double inverse_normaliser_;
  double exponent_;
  int even_power_half_ = -1;   ///< (a - 2) / 2 when a is an even integer, else -1
  int root_halvings_ = -1;     ///< k when a = 2^k (the root is k square roots), else -1
  double equibiaxial_square_;  ///< phi(1, 0)^2 and phi(0, 1)^2: a quadratic locus with
  double shear_square_;        ///< the same axes starts normal_point()'s first searches
  /// normal_point() at radius / (mean + radius) = 0, 1/32, ..., 1: its later searches start
  /// from this table (4 Newton steps on average at a = 8, against 6.6 from the quadratic).
  static constexpr int n_start_points = 33;
  std::array<double, n_start_points> start_points_{};
  /// The unit-locus points (S, R) of those normals (approximate_equivalent_strain()).
  std::array<std::array<double, 2>, n_start_points> unit_points_{};
  bool start_points_ready_ = false;
};

}  // namespace hgmf::material
