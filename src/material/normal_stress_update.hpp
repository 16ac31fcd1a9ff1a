#pragma once
// A plane-stress return mapping with a known through-thickness normal stress s33 <= 0: the
// pressure of the tools or the beads on the sheet's faces.
//
// Every yield function here is pressure independent, phi(s) = phi(s + c I) for any c, so
// with s13 = s23 = 0 and c = -s33 the 3-D locus is the plane-stress one of the shifted
// in-plane stress (s11 - s33, s22 - s33, s12).  The update therefore shifts the point's
// stress by -s33, runs the plane-stress return mapping of the yield function, and shifts the
// result back.  Plastic incompressibility keeps d eps33 = -(d e11 + d e22) of the plastic
// part, but the flow direction now comes from the shifted stress: a squeezed point thickens
// less, and stops thickening when the squeeze reaches the plane-strain value (for Hill-48 with
// normal anisotropy s33 = (s11 + s22) / 2).  This is the treatment of transverse normal stress
// of Smith, Averill, Lucas, Stoughton and Matin (Int. J. Plasticity 19, 2003, 1567-1583).
//
// s33 is held constant over the increment.  The elastic part neglects the change of s33 from
// the last increment (3-D Hooke adds (d s33 - nu (d s11 + d s22)) / E to d eps33 and
// nu / (1 - nu) d s33 to the in-plane stresses): that is at most |s33| / E, 1e-3 in strain for
// a squeeze of 70 MPa, against plastic strains of tenths.
#include "material/flow_law.hpp"
#include "material/plane_stress.hpp"

namespace hgmf::material {

/// The point's update under the through-thickness stress `normal_stress_Pa` (s33; 0 gives
/// the plane-stress update exactly).  `locus` is any yield function of yield_locus.hpp.
template <class Locus, class FlowSlice>
[[nodiscard]] StressUpdate update_with_normal_stress(const Locus& locus,
                                                     const PlaneStressElasticity& elasticity,
                                                     const FlowSlice& flow,
                                                     const MaterialPointState& before,
                                                     const StrainIncrement& increment,
                                                     const double normal_stress_Pa) noexcept {
  if (normal_stress_Pa == 0.0) return locus.update(elasticity, flow, before, increment);
  MaterialPointState shifted = before;
  shifted.stress.s11_Pa -= normal_stress_Pa;
  shifted.stress.s22_Pa -= normal_stress_Pa;
  StressUpdate update = locus.update(elasticity, flow, shifted, increment);
  update.state.stress.s11_Pa += normal_stress_Pa;
  update.state.stress.s22_Pa += normal_stress_Pa;
  return update;
}

/// The same with the flow curve's value at before.eq_plastic_strain supplied (`yield_before`,
/// see NonQuadraticLocus::update): the shift leaves the plastic strain, so it holds.
template <class Locus, class FlowSlice>
[[nodiscard]] StressUpdate update_with_normal_stress(
    const Locus& locus, const PlaneStressElasticity& elasticity, const FlowSlice& flow,
    const MaterialPointState& before, const StrainIncrement& increment,
    const double normal_stress_Pa, const FlowValue& yield_before) noexcept {
  if (normal_stress_Pa == 0.0)
    return locus.update(elasticity, flow, before, increment, yield_before);
  MaterialPointState shifted = before;
  shifted.stress.s11_Pa -= normal_stress_Pa;
  shifted.stress.s22_Pa -= normal_stress_Pa;
  StressUpdate update = locus.update(elasticity, flow, shifted, increment, yield_before);
  update.state.stress.s11_Pa += normal_stress_Pa;
  update.state.stress.s22_Pa += normal_stress_Pa;
  return update;
}

/// The elastic check alone under s33 (Locus::elastic_update with the same shift): true, with
/// `update` set, when the shifted trial stress lies inside phi = yield_bound_Pa.
template <class Locus>
bool elastic_update_with_normal_stress(const Locus& locus, const PlaneStressElasticity& elasticity,
                                       const MaterialPointState& before,
                                       const StrainIncrement& increment,
                                       const double normal_stress_Pa, const double yield_bound_Pa,
                                       StressUpdate& update) noexcept {
  if (normal_stress_Pa == 0.0) {
    return locus.elastic_update(elasticity, before, increment, yield_bound_Pa, update);
  }
  MaterialPointState shifted = before;
  shifted.stress.s11_Pa -= normal_stress_Pa;
  shifted.stress.s22_Pa -= normal_stress_Pa;
  if (!locus.elastic_update(elasticity, shifted, increment, yield_bound_Pa, update)) return false;
  update.state.stress.s11_Pa += normal_stress_Pa;
  update.state.stress.s22_Pa += normal_stress_Pa;
  return true;
}

}  // namespace hgmf::material
