#pragma once
// Everything that evolves during a run of the sheet solver, as plain arrays (style R2:
// structure of arrays, addressed by index), so that a run can be checkpointed by writing
// these vectors and resumed by SheetSolver::restore.
#include <vector>

#include "fe/energy_account.hpp"

namespace hgmf::fe {

struct SheetState {
  double time_s = 0.0;           ///< simulated time [s]
  double previous_step_s = 0.0;  ///< size of the last step [s] (slip increments use it)

  // Per node.
  std::vector<double> r_m, z_m;      ///< mid-surface position [m]
  std::vector<double> rotation_rad;  ///< director rotation since the start
  std::vector<double> velocity_r_m_per_s, velocity_z_m_per_s;  ///< at the last half step
  std::vector<double> angular_velocity_rad_per_s;              ///< at the last half step
  /// Internal nodal forces of the current configuration [N, N m]: a function of the rest
  /// of the state, kept in it so that a restored run continues bit for bit.
  std::vector<double> internal_force_r_N, internal_force_z_N, internal_moment_N_m;

  // Per element.
  std::vector<double> thickness_m;               ///< current thickness
  std::vector<double> transverse_shear_N_per_m;  ///< shear resultant Q
  std::vector<double> length_m;                  ///< chord length at the last update
  std::vector<double> mid_radius_m;              ///< mid-point radius at the last update
  std::vector<double> angle_rad;                 ///< tangent angle at the last update

  // Per element and through-thickness point, index e * n_points + k (k from the lower face).
  std::vector<double> stress_meridional_Pa;  ///< sigma_11 (element frame)
  std::vector<double> stress_hoop_Pa;        ///< sigma_22
  std::vector<double> stress_shear_Pa;       ///< sigma_12 (stays 0 without torsion)
  std::vector<double> eq_plastic_strain;

  // Per tool and node, index tool * n_nodes + node.
  std::vector<double> friction_force_N;  ///< stick-spring force along the tool tangent

  // Per node: the drawing restraint's stick-spring force along the generatrix
  // (SheetSolver::set_restraint_caps); empty until a restraint is set.
  std::vector<double> restraint_force_N;

  EnergyAccount energy;
};

}  // namespace hgmf::fe
