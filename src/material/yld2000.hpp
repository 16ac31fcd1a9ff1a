#pragma once
// Barlat et al.'s Yld2000-2d plane-stress yield function (F. Barlat, J.C. Brem, J.W. Yoon,
// K. Chung, R.E. Dick, D.J. Lege, F. Pourboghrat, S.-H. Choi, E. Chu, Plane stress yield
// function for aluminum alloy sheets - part 1: theory, Int. J. Plasticity 19 (2003)
// 1297-1319, eqs. 2-4 and 14):
//
//     |X'1 - X'2|^a + |2 X''2 + X''1|^a + |2 X''1 + X''2|^a = 2 sigma^a,
//
// X' = L' s, X'' = L'' s, X'1,2 and X''1,2 their principal values, L' and L'' linear in the
// eight coefficients alpha1..alpha8; all alphas 1 give the isotropic Hershey-Hosford
// function.  With only the mean r known (planar isotropy) the function must not change
// under an in-plane rotation, which holds when L' and L'' act on the mean and the deviator
// of s separately with equal normal and shear parts:
//
//     alpha1 = alpha2 = alpha7 = A,  alpha3 = alpha6 = B,  alpha4 = alpha5 = C,
//     alpha8 = 2C - B,
//
// and the function reads (S, R as in material/non_quadratic_locus.hpp)
//
//     |2 A R|^a + |P S - Q R|^a + |P S + Q R|^a = 2 sigma^a,  P = (2C + B)/3,  Q = 2C - B.
//
// Three constants: uniaxial yield at sigma, the Lankford ratio r from the flow rule, and
// the equibiaxial yield stress sigma_b = sigma / P (r_b = 1 by symmetry).  This is the
// reduction used here; with sigma_b / sigma = ((1 + r)/2)^(1/a) it is Hosford's 1979
// function (Q = P), and for a = 2 only Hill-48's sigma_b = sigma sqrt((1 + r)/2) exists.
#include <array>

#include "material/non_quadratic_locus.hpp"
#include "material/plane_stress.hpp"

namespace hgmf::material {

struct Yld2000Alphas {
  std::array<double, 8> alpha{1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0};  ///< alpha1..alpha8
};

/// The general Yld2000-2d equivalent stress [Pa] of eqs. 2-4 and 14 of Barlat et al. 2003.
[[nodiscard]] double yld2000_equivalent_stress(const PlaneStress& stress,
                                               const Yld2000Alphas& alphas,
                                               double exponent) noexcept;

/// The normal-anisotropy alphas (above) for the Lankford ratio r > 0, the exponent a and
/// sigma_b / sigma: A and Q solve the uniaxial yield and r conditions for P = sigma /
/// sigma_b.  Throws ParameterError<SheetMaterialField> (biaxial_yield_ratio first) when no
/// such function exists, e.g. a = 2 with sigma_b other than Hill-48's.
[[nodiscard]] Yld2000Alphas yld2000_normal_anisotropy_alphas(double r_value, double exponent,
                                                             double biaxial_yield_ratio);

/// The locus of those alphas in the form of material/non_quadratic_locus.hpp.
[[nodiscard]] NonQuadraticLocus yld2000_locus(double r_value, double exponent,
                                              double biaxial_yield_ratio);

}  // namespace hgmf::material
