#pragma once
// The value types of a plane-stress material-point update in the sheet plane (axes 1, 2 in
// the plane, 3 the thickness): stress, strain increment, the point's state and the result of
// an update, and the isotropic elasticity that every yield function here shares.
namespace hgmf::material {

struct PlaneStress {
  double s11_Pa = 0;
  double s22_Pa = 0;
  double s12_Pa = 0;
};
/// Strain increment in the sheet plane; g12 is the engineering shear (2 * eps12).
struct StrainIncrement {
  double e11 = 0;
  double e22 = 0;
  double g12 = 0;
};
struct MaterialPointState {
  PlaneStress stress;
  double eq_plastic_strain = 0;
};
struct StressUpdate {
  MaterialPointState state;                ///< after the increment
  double thickness_strain_increment = 0;   ///< d eps33 (elastic + plastic, plane stress)
  double eq_plastic_strain_increment = 0;  ///< d eps_p (work-conjugate to phi)
  bool plastic = false;                    ///< whether the point yielded in this increment
};

/// The flow rule inverted for a plastic strain increment d: its equivalent plastic strain
/// (the dual norm) and the stress s / phi(s) whose flow direction it is.
struct InverseFlow {
  double equivalent_strain = 0;
  PlaneStress stress_direction;
};

/// Isotropic linear elasticity in plane stress at one temperature.
struct PlaneStressElasticity {
  double youngs_modulus_Pa = 0;  ///< E > 0
  double poisson_ratio = 0;      ///< nu in (-1, 0.5)
};

}  // namespace hgmf::material
