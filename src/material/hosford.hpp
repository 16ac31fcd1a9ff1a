#pragma once
// Hosford's (1979) yield function with normal anisotropy r, in plane stress with principal
// in-plane stresses s1, s2 (Hosford, Proc. 7th North American Metalworking Research
// Conference, SME, 1979, 191-197; the normal-anisotropy form of Logan & Hosford, Int. J.
// Mech. Sci. 22 (1980) 419-430):
//
//     r |s1 - s2|^a + |s1|^a + |s2|^a = (1 + r) sigma^a.
//
// a = 8 fits FCC metals (aluminium), a = 6 BCC (Logan & Hosford 1980); a = 2 is Hill-48 with
// the same r.  Uniaxial tension yields at sigma with the Lankford ratio r (the flow rule
// gives d e2 / d e3 = r at s2 = 0), equibiaxial tension at sigma ((1 + r) / 2)^(1/a).  In
// the variables of material/non_quadratic_locus.hpp (s1, s2 = S +- R) it is the sum
// r |2R|^a + |S + R|^a + |S - R|^a over 1 + r.
#include "material/non_quadratic_locus.hpp"
#include "material/plane_stress.hpp"

namespace hgmf::material {

/// The locus for r >= 0 and an exponent in [min_yield_exponent, max_yield_exponent]
/// (material/yield_function.hpp): the caller checks them (validate() of the SheetMaterial).
[[nodiscard]] NonQuadraticLocus hosford_locus(double r_value, double exponent) noexcept;

/// The formula above evaluated directly from the principal stresses [Pa] (a reference for
/// tests; the update uses hosford_locus()).
[[nodiscard]] double hosford_equivalent_stress(const PlaneStress& stress, double r_value,
                                               double exponent) noexcept;

}  // namespace hgmf::material
