#include "fe/sheet_solver.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <variant>

#include "core/check.hpp"
#include "core/constants.hpp"
#include "core/errors.hpp"
#include "fe/shell_kinematics.hpp"
#include "fe/tool_contact.hpp"
#include "material/normal_stress_update.hpp"
#include "material/yield_locus.hpp"

namespace hgmf::fe {

namespace {

std::size_t index(const int i) noexcept { return static_cast<std::size_t>(i); }

/// Von Mises equivalent of an in-plane strain increment with plastic incompressibility
/// (d_e33 = -d_e11 - d_e22): sqrt(2/3 d_e:d_e) = (2/sqrt 3) sqrt(d_e11^2 + d_e22^2 +
/// d_e11 d_e22).  Used only for the strain rate that the flow law sees.
/// The solver's own checks of its arguments (the case's values were checked by validate()).
void require(const bool condition, const std::string& message) {
  if (!condition) throw InputError("sheet solver: " + message);
}

}  // namespace

void validate(const SheetSolverSettings& settings) {
  using Field = SheetSolverField;
  if (!(settings.initial_thickness_m > 0.0 && std::isfinite(settings.initial_thickness_m)))
    throw ParameterError<Field>(Field::initial_thickness,
                                fmt::format("the sheet thickness must be positive, got {} m",
                                            settings.initial_thickness_m));
  if (!std::isfinite(settings.temperature_C))
    throw ParameterError<Field>(Field::temperature, "the temperature is not finite");
  if (settings.n_thickness_points < 3 || settings.n_thickness_points % 2 == 0)
    throw ParameterError<Field>(
        Field::n_thickness_points,
        fmt::format("{} points through the thickness; Simpson's rule needs an odd number >= 3",
                    settings.n_thickness_points));
  if (!(settings.time_scale > 0.0 && std::isfinite(settings.time_scale)))
    throw ParameterError<Field>(
        Field::time_scale,
        fmt::format("the time scale (physical over simulated time) must be positive, got {}",
                    settings.time_scale));
}

SheetSolver::SheetSolver(const SheetMesh& mesh, const material::SheetMaterial& material,
                         const SheetSolverSettings& settings)
    : material_(std::make_unique<const material::SheetMaterial>(material)),
      settings_(settings),
      rule_(simpson_rule(settings.n_thickness_points)),
      time_scale_(settings.time_scale),
      damping_per_s_(settings.damping_per_s),
      yield_locus_(material::yield_locus_at(material, settings.temperature_C)) {
  require(mesh.r_m.size() == mesh.z_m.size(), "the mesh's r and z differ in length");
  require(mesh.n_nodes() >= 2, "the mesh needs at least two nodes");
  require(settings.initial_thickness_m > 0.0, "the initial thickness must be positive");
  require(settings.time_scale > 0.0, "the time scale must be positive");
  require(settings.stable_step_safety > 0.0 && settings.stable_step_safety <= 1.0,
          "the stable step safety must lie in (0, 1]");
  require(settings.damping_per_s >= 0.0, "the damping must not be negative");
  require(settings.n_threads >= 1, "the thread count must be at least 1");
  require(settings.contact_penalty_factor > 0.0 && settings.contact_penalty_factor < 1.0,
          "the contact penalty factor must lie in (0, 1)");
  rate_floor_per_s_ = material.flow.kind() == material::FlowCurve::Kind::power_law
                          ? material.flow.power_law_parameters().strain_rate_floor_per_s
                          : 1e-8;  // tables clamp rates outside their range themselves
  n_nodes_ = mesh.n_nodes();
  n_elements_ = mesh.n_elements();
  n_points_ = settings.n_thickness_points;
  const auto nodes = index(n_nodes_);
  const auto elements = index(n_elements_);
  const auto points = elements * index(n_points_);

  initial_r_m_ = mesh.r_m;
  initial_z_m_ = mesh.z_m;
  initial_length_m_.resize(elements);
  initial_mid_radius_m_.resize(elements);
  for (std::size_t i = 0; i < nodes; ++i) {
    require(mesh.r_m[i] >= 0.0, "node radii must not be negative");
  }
  std::vector<double> angle(elements);
  for (std::size_t e = 0; e < elements; ++e) {
    const ElementGeometry geometry =
        element_geometry({mesh.r_m[e], mesh.z_m[e]}, {mesh.r_m[e + 1], mesh.z_m[e + 1]});
    require(geometry.length_m > 0.0, "two nodes coincide");
    require(geometry.mid_radius_m > 0.0, "an element lies on the axis");
    initial_length_m_[e] = geometry.length_m;
    initial_mid_radius_m_[e] = geometry.mid_radius_m;
    angle[e] = geometry.angle_rad;
  }
  // The director starts normal to the meridian: at a node, the mean of its elements' tangent
  // directions turned by 90 degrees.
  initial_director_angle_rad_.resize(nodes);
  for (std::size_t i = 0; i < nodes; ++i) {
    Vec2 tangent_sum;
    if (i > 0) tangent_sum += Vec2{std::cos(angle[i - 1]), std::sin(angle[i - 1])};
    if (i < elements) tangent_sum += Vec2{std::cos(angle[i]), std::sin(angle[i])};
    initial_director_angle_rad_[i] = std::atan2(tangent_sum.y, tangent_sum.x);
  }

  // Lumped mass and rotary inertia (row sums of the consistent matrices), with mass scaling
  // of the elements whose stable step falls below the target.
  const double temperature_C = settings.temperature_C;
  const double poisson = material.poisson_ratio;
  const double plate_modulus_Pa =
      material.youngs_modulus_Pa(temperature_C) / (1.0 - poisson * poisson);
  const double density = material.density_kg_per_m3;
  const double thickness_m = settings.initial_thickness_m;
  density_scale_.assign(elements, 1.0);
  mass_kg_.assign(nodes, 0.0);
  rotary_inertia_kg_m2_.assign(nodes, 0.0);
  for (std::size_t e = 0; e < elements; ++e) {
    const double length_m = initial_length_m_[e];
    if (settings.mass_scaling_target_step_s > 0.0) {
      const double step_s =
          settings.stable_step_safety * 2.0 /
          element_max_frequency_rad_per_s(length_m, std::max(mesh.r_m[e], mesh.r_m[e + 1]),
                                          plate_modulus_Pa, density);
      const double ratio = settings.mass_scaling_target_step_s / step_s;
      density_scale_[e] = std::max(1.0, ratio * ratio);
    }
    const double element_density = density * density_scale_[e];
    const NodeAreaShares shares = node_area_shares(mesh.r_m[e], mesh.r_m[e + 1], length_m);
    const double rotary_per_area =
        rotary_inertia_per_area_kg(element_density, thickness_m, length_m);
    mass_kg_[e] += element_density * thickness_m * shares.node_a_m2;
    mass_kg_[e + 1] += element_density * thickness_m * shares.node_b_m2;
    rotary_inertia_kg_m2_[e] += rotary_per_area * shares.node_a_m2;
    rotary_inertia_kg_m2_[e + 1] += rotary_per_area * shares.node_b_m2;
    physical_mass_kg_ += density * thickness_m * 2.0 * pi * initial_mid_radius_m_[e] * length_m;
  }

  fixed_r_.assign(nodes, 0);
  fixed_z_.assign(nodes, 0);
  fixed_rotation_.assign(nodes, 0);
  for (std::size_t i = 0; i < nodes; ++i) {
    if (mesh.r_m[i] == 0.0) {  // symmetry at the axis: no radial motion, zero slope
      fixed_r_[i] = 1;
      fixed_rotation_[i] = 1;
    }
  }

  element_pressure_Pa_.assign(elements, 0.0);
  face_force_top_N_.assign(nodes, 0.0);
  face_force_bottom_N_.assign(nodes, 0.0);
  node_ring_area_m2_.assign(nodes, 0.0);
  face_pressure_top_Pa_.assign(elements, 0.0);
  face_pressure_bottom_Pa_.assign(elements, 0.0);
  for (auto* array : {&element_force_a_r_, &element_force_a_z_, &element_moment_a_,
                      &element_force_b_r_, &element_force_b_z_, &element_moment_b_}) {
    array->assign(elements, 0.0);
  }
  for (auto* array :
       {&nodal_force_r_N_, &nodal_force_z_N_, &nodal_moment_N_m_, &external_r_, &external_z_,
        &external_m_, &state_.internal_force_r_N, &state_.internal_force_z_N,
        &state_.internal_moment_N_m, &contact_r_, &contact_z_, &contact_m_, &friction_r_,
        &friction_z_, &friction_m_, &previous_internal_r_, &previous_internal_z_,
        &previous_internal_m_, &rotation_increment_rad_}) {
    array->assign(nodes, 0.0);
  }

  state_.r_m = mesh.r_m;
  state_.z_m = mesh.z_m;
  state_.rotation_rad.assign(nodes, 0.0);
  state_.velocity_r_m_per_s.assign(nodes, 0.0);
  state_.velocity_z_m_per_s.assign(nodes, 0.0);
  state_.angular_velocity_rad_per_s.assign(nodes, 0.0);
  state_.restraint_force_N.assign(nodes, 0.0);  // no restraint until set_restraint_caps
  state_.thickness_m.assign(elements, thickness_m);
  state_.transverse_shear_N_per_m.assign(elements, 0.0);
  state_.length_m = initial_length_m_;
  state_.mid_radius_m = initial_mid_radius_m_;
  state_.angle_rad = angle;
  state_.stress_meridional_Pa.assign(points, 0.0);
  state_.stress_hoop_Pa.assign(points, 0.0);
  state_.stress_shear_Pa.assign(points, 0.0);
  state_.eq_plastic_strain.assign(points, 0.0);
  build_rate_slices();
  penalty_reference_step_s_ = stable_time_step_s();
}

void SheetSolver::set_fixity(const int node, const NodeFixity fixity) {
  require(node >= 0 && node < n_nodes_, "fixity: node index out of range");
  fixed_r_[index(node)] = fixity.radial ? 1 : 0;
  fixed_z_[index(node)] = fixity.axial ? 1 : 0;
  fixed_rotation_[index(node)] = fixity.rotation ? 1 : 0;
}

int SheetSolver::add_tool(RigidTool tool) {
  require(!tool.profile.pieces.empty(), "a tool needs at least one profile piece");
  require(tool.friction_coefficient >= 0.0, "a tool's friction must not be negative");
  tools_.push_back(std::move(tool));
  tool_reaction_N_.assign(tools_.size(), Vec2{});
  state_.friction_force_N.resize(tools_.size() * index(n_nodes_), 0.0);
  contact_clearance_m_.assign(tools_.size() * index(n_nodes_), -1.0);  // query at once
  contact_query_thickness_m_.assign(tools_.size() * index(n_nodes_), 0.0);
  return static_cast<int>(tools_.size()) - 1;
}

void SheetSolver::set_uniform_pressure(const double pressure_Pa) {
  std::fill(element_pressure_Pa_.begin(), element_pressure_Pa_.end(), pressure_Pa);
}

void SheetSolver::set_element_pressures(const std::span<const double> pressure_Pa) {
  require(pressure_Pa.size() == element_pressure_Pa_.size(), "one pressure per element expected");
  std::copy(pressure_Pa.begin(), pressure_Pa.end(), element_pressure_Pa_.begin());
}

void SheetSolver::set_nodal_force(const int node, const Vec2 force_N, const double moment_N_m) {
  HGMF_ASSERT(node >= 0 && node < n_nodes_);
  nodal_force_r_N_[index(node)] = force_N.x;
  nodal_force_z_N_[index(node)] = force_N.y;
  nodal_moment_N_m_[index(node)] = moment_N_m;
}

void SheetSolver::set_restraint_caps(const std::span<const double> cap_N) {
  require(cap_N.size() == index(n_nodes_), "one restraint cap per node expected");
  restraint_cap_N_.assign(cap_N.begin(), cap_N.end());
  has_restraint_ = std::any_of(cap_N.begin(), cap_N.end(), [](const double c) { return c > 0.0; });
}

void SheetSolver::add_restraint_forces() noexcept {
  // The same stick spring as the tools' friction (tool_contact.hpp): stiffness from the
  // contact penalty, slip from the node's velocity along the generatrix over the last step,
  // the force capped at the restraint.  Added to the friction forces, so its work is booked
  // as friction in the energy account.
  const double penalty_per_mass =
      settings_.contact_penalty_factor / (penalty_reference_step_s_ * penalty_reference_step_s_);
  const std::size_t n_nodes = index(n_nodes_);
  if (tools_.empty()) {  // compute_contact_forces did not clear them
    std::fill(friction_r_.begin(), friction_r_.end(), 0.0);
    std::fill(friction_z_.begin(), friction_z_.end(), 0.0);
    std::fill(friction_m_.begin(), friction_m_.end(), 0.0);
  }
  for (std::size_t i = 0; i < n_nodes; ++i) {
    double& spring_N = state_.restraint_force_N[i];
    const double cap_N = restraint_cap_N_[i];
    if (cap_N <= 0.0) {
      spring_N = 0.0;
      continue;
    }
    // The generatrix at the node: the chord through its neighbours.
    const std::size_t before = i == 0 ? 0 : i - 1;
    const std::size_t after = i + 1 < n_nodes ? i + 1 : i;
    const Vec2 chord{state_.r_m[after] - state_.r_m[before],
                     state_.z_m[after] - state_.z_m[before]};
    const double length = norm(chord);
    if (length <= 0.0) continue;
    const Vec2 tangent = chord / length;
    const double slip_m =
        dot(Vec2{state_.velocity_r_m_per_s[i], state_.velocity_z_m_per_s[i]}, tangent) *
        state_.previous_step_s;
    const double trial_N = spring_N - penalty_per_mass * mass_kg_[i] * slip_m;
    spring_N = std::clamp(trial_N, -cap_N, cap_N);
    friction_r_[i] += tangent.x * spring_N;
    friction_z_[i] += tangent.y * spring_N;
  }
}

void SheetSolver::clear_nodal_forces() noexcept {
  std::fill(nodal_force_r_N_.begin(), nodal_force_r_N_.end(), 0.0);
  std::fill(nodal_force_z_N_.begin(), nodal_force_z_N_.end(), 0.0);
  std::fill(nodal_moment_N_m_.begin(), nodal_moment_N_m_.end(), 0.0);
}

double SheetSolver::stable_time_step_s() const noexcept {
  const double poisson = material_->poisson_ratio;
  const double plate_modulus_Pa =
      material_->youngs_modulus_Pa(settings_.temperature_C) / (1.0 - poisson * poisson);
  double step_s = 1e30;
  for (std::size_t e = 0; e < index(n_elements_); ++e) {
    const double frequency = element_max_frequency_rad_per_s(
        state_.length_m[e], std::max(state_.r_m[e], state_.r_m[e + 1]), plate_modulus_Pa,
        material_->density_kg_per_m3 * density_scale_[e]);
    step_s = std::min(step_s, 2.0 / frequency);
  }
  return settings_.stable_step_safety * step_s;
}

Vec2 SheetSolver::director(const int node) const noexcept {
  const double angle_rad =
      initial_director_angle_rad_[index(node)] + state_.rotation_rad[index(node)];
  return {-std::sin(angle_rad), std::cos(angle_rad)};
}

double SheetSolver::node_thickness_m(const int node) const noexcept {
  if (node == 0) return state_.thickness_m.front();
  if (node == n_nodes_ - 1) return state_.thickness_m.back();
  return 0.5 * (state_.thickness_m[index(node - 1)] + state_.thickness_m[index(node)]);
}

Vec2 SheetSolver::node_position_m(const int node) const noexcept {
  return {state_.r_m[index(node)], state_.z_m[index(node)]};
}

void SheetSolver::compute_external_forces() {
  std::copy(nodal_force_r_N_.begin(), nodal_force_r_N_.end(), external_r_.begin());
  std::copy(nodal_force_z_N_.begin(), nodal_force_z_N_.end(), external_z_.begin());
  std::copy(nodal_moment_N_m_.begin(), nodal_moment_N_m_.end(), external_m_.begin());
  // Follower pressure on the +n face: the ring force -p n times the node's share of the
  // element's ring area, in the current configuration.
  for (std::size_t e = 0; e < index(n_elements_); ++e) {
    const double pressure_Pa = element_pressure_Pa_[e];
    if (pressure_Pa == 0.0) continue;
    const Vec2 node_a{state_.r_m[e], state_.z_m[e]};
    const Vec2 node_b{state_.r_m[e + 1], state_.z_m[e + 1]};
    const Vec2 chord = node_b - node_a;
    const double length_m = norm(chord);
    const Vec2 normal = perp(chord / length_m);
    const NodeAreaShares shares = node_area_shares(node_a.x, node_b.x, length_m);
    external_r_[e] -= pressure_Pa * normal.x * shares.node_a_m2;
    external_z_[e] -= pressure_Pa * normal.y * shares.node_a_m2;
    external_r_[e + 1] -= pressure_Pa * normal.x * shares.node_b_m2;
    external_z_[e + 1] -= pressure_Pa * normal.y * shares.node_b_m2;
  }
}

void SheetSolver::compute_contact_forces() {
  std::fill(contact_r_.begin(), contact_r_.end(), 0.0);
  std::fill(contact_z_.begin(), contact_z_.end(), 0.0);
  std::fill(contact_m_.begin(), contact_m_.end(), 0.0);
  std::fill(friction_r_.begin(), friction_r_.end(), 0.0);
  std::fill(friction_z_.begin(), friction_z_.end(), 0.0);
  std::fill(friction_m_.begin(), friction_m_.end(), 0.0);
  // The penalty is fixed by the stable step of the initial mesh, not by the step taken, so
  // that a caller changing dt does not change the contact stiffness under an existing
  // penetration.  Steps at or below that reference keep omega dt = sqrt(factor) << 2.
  const double penalty_per_mass =
      settings_.contact_penalty_factor / (penalty_reference_step_s_ * penalty_reference_step_s_);
  std::fill(tool_reaction_N_.begin(), tool_reaction_N_.end(), Vec2{});
  std::fill(face_force_top_N_.begin(), face_force_top_N_.end(), 0.0);
  std::fill(face_force_bottom_N_.begin(), face_force_bottom_N_.end(), 0.0);
  const std::size_t n_nodes = index(n_nodes_);
  for (int node = 0; node < n_nodes_; ++node) {
    const std::size_t i = index(node);
    const double thickness_m = node_thickness_m(node);
    // Both faces: the mid-surface plus or minus half the current thickness along the
    // director; the more deeply penetrating one is in contact.
    const Vec2 position{state_.r_m[i], state_.z_m[i]};
    const Vec2 half_thickness = director(node) * (0.5 * thickness_m);
    for (std::size_t tool = 0; tool < tools_.size(); ++tool) {
      const std::size_t slot = tool * n_nodes + i;
      double& friction_state_N = state_.friction_force_N[slot];
      // Skip the query while the faces are certainly clear of the tool: the clearance at
      // the last query, less the motion of the face points since (see step) and half the
      // change of thickness, is still positive.  The skipped query would have found an
      // open gap, so the result is the same.
      if (contact_clearance_m_[slot] -
              0.5 * std::abs(thickness_m - contact_query_thickness_m_[slot]) >
          0.0) {
        continue;
      }
      const RigidProfile& profile = tools_[tool].profile;
      const SurfaceDistance upper = distance_to_profile(profile, position + half_thickness);
      const SurfaceDistance lower = distance_to_profile(profile, position - half_thickness);
      const bool upper_face = upper.gap_m < lower.gap_m;
      const SurfaceDistance& surface = upper_face ? upper : lower;
      contact_clearance_m_[slot] = surface.gap_m;
      contact_query_thickness_m_[slot] = thickness_m;
      if (surface.gap_m >= 0.0) {
        friction_state_N = 0.0;
        continue;
      }
      const Vec2 face_offset = upper_face ? half_thickness : -half_thickness;
      const double angular_velocity = state_.angular_velocity_rad_per_s[i];
      const Vec2 face_velocity = Vec2{state_.velocity_r_m_per_s[i], state_.velocity_z_m_per_s[i]} +
                                 perp(face_offset) * angular_velocity;
      const Vec2 tangent{surface.outward_normal.y, -surface.outward_normal.x};
      const double stiffness = penalty_per_mass * mass_kg_[i];
      ToolContactInput input;
      input.gap_m = surface.gap_m;
      input.slip_increment_m = dot(face_velocity, tangent) * state_.previous_step_s;
      input.previous_tangential_force_N = friction_state_N;
      input.normal_stiffness_N_per_m = stiffness;
      input.tangential_stiffness_N_per_m = stiffness;
      input.friction_coefficient = tools_[tool].friction_coefficient;
      const ToolContactForce force = tool_contact_force(input);
      friction_state_N = force.tangential_force_N;
      (upper_face ? face_force_top_N_ : face_force_bottom_N_)[i] += force.normal_force_N;
      const Vec2 normal_N = surface.outward_normal * force.normal_force_N;
      const Vec2 friction_N = tangent * force.tangential_force_N;
      contact_r_[i] += normal_N.x;
      contact_z_[i] += normal_N.y;
      contact_m_[i] += cross(face_offset, normal_N);
      friction_r_[i] += friction_N.x;
      friction_z_[i] += friction_N.y;
      friction_m_[i] += cross(face_offset, friction_N);
      tool_reaction_N_[tool] -= normal_N + friction_N;
    }
  }
}

void SheetSolver::shrink_contact_clearances(const double dt_s) noexcept {
  // A face point x + (t/2) d moves by at most dt (|v| + |omega| t/2) in a step (the
  // director turns by omega dt); the signed distance to a tool changes by no more.
  const std::size_t n_nodes = index(n_nodes_);
  for (std::size_t i = 0; i < n_nodes; ++i) {
    const double speed = std::hypot(state_.velocity_r_m_per_s[i], state_.velocity_z_m_per_s[i]) +
                         std::abs(state_.angular_velocity_rad_per_s[i]) * 0.5 *
                             node_thickness_m(static_cast<int>(i));
    const double motion_m = speed * dt_s;
    for (std::size_t tool = 0; tool < tools_.size(); ++tool) {
      contact_clearance_m_[tool * n_nodes + i] -= motion_m;
    }
  }
}

void SheetSolver::step(const double dt_s) {
  HGMF_ASSERT(dt_s > 0.0);
  compute_external_forces();
  if (!tools_.empty()) compute_contact_forces();
  if (has_restraint_) add_restraint_forces();

  // Central difference with mass-proportional damping (Belytschko et al., chapter 6):
  //   m (v+ - v-) / dt = f - c m (v+ + v-) / 2,
  // so that the damping force is exactly -c m v^n with v^n the mean velocity, and the
  // work of every force over the step is f . v^n dt.
  const double damping_half = 0.5 * damping_per_s_ * dt_s;
  const double inverse_damped = 1.0 / (1.0 + damping_half);
  double residual_squared = 0.0;
  double load_squared = 0.0;
  EnergyAccount& energy = state_.energy;
  double kinetic_J = 0.0;
  double work_internal = 0.0, work_external = 0.0, work_contact = 0.0, work_friction = 0.0,
         work_damping = 0.0;
  const auto update = [&](double& velocity, const double mass, const double f_external,
                          const double f_internal, const double f_contact, const double f_friction,
                          const bool fixed) {
    if (fixed) {
      velocity = 0.0;
      return;
    }
    const double f_applied = f_external + f_contact + f_friction;
    const double f_total = f_applied - f_internal;
    residual_squared += f_total * f_total;
    load_squared += f_applied * f_applied + f_internal * f_internal;
    const double old_velocity = velocity;
    velocity = ((1.0 - damping_half) * old_velocity + dt_s * f_total / mass) * inverse_damped;
    const double mean_velocity = 0.5 * (old_velocity + velocity);
    work_internal += f_internal * mean_velocity;
    work_external += f_external * mean_velocity;
    work_contact += f_contact * mean_velocity;
    work_friction += f_friction * mean_velocity;
    work_damping -= damping_per_s_ * mass * mean_velocity * mean_velocity;
    kinetic_J += 0.5 * mass * velocity * velocity;
  };
  for (std::size_t i = 0; i < index(n_nodes_); ++i) {
    update(state_.velocity_r_m_per_s[i], mass_kg_[i], external_r_[i], state_.internal_force_r_N[i],
           contact_r_[i], friction_r_[i], fixed_r_[i] != 0);
    update(state_.velocity_z_m_per_s[i], mass_kg_[i], external_z_[i], state_.internal_force_z_N[i],
           contact_z_[i], friction_z_[i], fixed_z_[i] != 0);
  }
  // Residual over translations only (moments have other units).
  last_residual_ = std::sqrt(residual_squared / std::max(load_squared, 1e-300));
  for (std::size_t i = 0; i < index(n_nodes_); ++i) {
    update(state_.angular_velocity_rad_per_s[i], rotary_inertia_kg_m2_[i], external_m_[i],
           state_.internal_moment_N_m[i], contact_m_[i], friction_m_[i], fixed_rotation_[i] != 0);
  }
  energy.kinetic_J = kinetic_J;
  energy.internal_J += work_internal * dt_s;
  energy.external_J += work_external * dt_s;
  energy.contact_normal_J += work_contact * dt_s;
  energy.friction_J += work_friction * dt_s;
  energy.damping_J += work_damping * dt_s;

  for (std::size_t i = 0; i < index(n_nodes_); ++i) {
    state_.r_m[i] += dt_s * state_.velocity_r_m_per_s[i];
    state_.z_m[i] += dt_s * state_.velocity_z_m_per_s[i];
    rotation_increment_rad_[i] = dt_s * state_.angular_velocity_rad_per_s[i];
    state_.rotation_rad[i] += rotation_increment_rad_[i];
  }
  if (!tools_.empty()) shrink_contact_clearances(dt_s);
  update_elements(dt_s);
  state_.time_s += dt_s;
  state_.previous_step_s = dt_s;
}

int SheetSolver::rate_bucket(const double strain_rate_per_s) const noexcept {
  if (!(strain_rate_per_s > rate_floor_per_s_)) return 0;
  const double steps = std::log(strain_rate_per_s / rate_floor_per_s_) * inverse_log_rate_ratio_;
  return std::min(static_cast<int>(steps) + 1, static_cast<int>(rate_slices_.size()) - 1);
}

void SheetSolver::build_rate_slices() {
  // Bucket 0 is the floor itself; bucket k >= 1 covers [floor q^(k-1), floor q^k) and is
  // frozen at its geometric centre floor q^(k - 1/2), q = 1.05: a point's rate is then
  // within a factor q^(1/2) of its own, which changes the flow stress of equation 1 by at
  // most q^(m/2) - 1 = 0.05 % (m = 0.0208).  The buckets reach 1e6 1/s, far above any
  // forming rate; faster points use the top bucket.
  constexpr double ratio = 1.05;
  constexpr double top_rate_per_s = 1e6;
  const int n_buckets =
      2 +
      static_cast<int>(std::ceil(std::log(top_rate_per_s / rate_floor_per_s_) / std::log(ratio)));
  inverse_log_rate_ratio_ = 1.0 / std::log(ratio);
  rate_slices_.clear();
  rate_slices_.reserve(static_cast<std::size_t>(n_buckets));
  rate_slices_.push_back(material_->flow_at(rate_floor_per_s_, settings_.temperature_C));
  for (int k = 1; k < n_buckets; ++k) {
    const double rate_per_s = rate_floor_per_s_ * std::pow(ratio, k - 0.5);
    rate_slices_.push_back(material_->flow_at(rate_per_s, settings_.temperature_C));
  }
  // Lower bounds of the buckets as rate_bucket() assigns them (bucket 0 takes everything
  // up to the floor; the top bucket everything above its start).
  bucket_lower_rate_.assign(static_cast<std::size_t>(n_buckets) + 1, 0.0);
  bucket_lower_rate_[0] = -1.0;
  for (int k = 1; k < n_buckets; ++k) {
    // The smallest rate that rate_bucket() puts in bucket k, found from its own formula so
    // that the cache test and rate_bucket() can never disagree at a boundary.
    double rate_per_s = rate_floor_per_s_ * std::pow(ratio, k - 1);
    while (rate_bucket(rate_per_s) >= k) rate_per_s = std::nextafter(rate_per_s, 0.0);
    while (rate_bucket(rate_per_s) < k) rate_per_s = std::nextafter(rate_per_s, 1e300);
    bucket_lower_rate_[static_cast<std::size_t>(k)] = rate_per_s;
  }
  bucket_lower_rate_[static_cast<std::size_t>(n_buckets)] = std::numeric_limits<double>::infinity();
  point_rate_bucket_.assign(state_.eq_plastic_strain.size(), 0);
  // Bucket -1 matches no point: the first step evaluates every point's flow value.
  point_yield_.assign(state_.eq_plastic_strain.size(), CachedYield{0.0, -1, {0.0, 0.0}});
  // Equation 1 with m >= 0 (FlowCurve::power_law rejects m < 0) grows with the rate, eps0
  // with it: bucket 0, at the floor, has the lowest yield stress at every plastic strain.
  // Tables may soften with rate, so they take the full path.
  floor_bounds_yield_ = material_->flow.kind() == material::FlowCurve::Kind::power_law;
  point_floor_yield_.assign(state_.eq_plastic_strain.size(),
                            FloorYield{std::numeric_limits<double>::quiet_NaN(),
                                       std::numeric_limits<double>::quiet_NaN()});
}

void SheetSolver::compute_face_pressures() noexcept {
  // A node's ring area: its shares of the adjacent elements' areas (as for the pressure's
  // nodal forces, compute_external_forces).  An element's face pressure is the mean over its
  // two nodes of the tools' normal force on that face and, on the +n face, of the nodal
  // forces set from outside where they push against the director (the beads' contact forces
  // in the concurrent coupling), over the node's area; plus the element pressure (the
  // staggered coupling's bead pressure), in compression only.
  const std::size_t n_elements = index(n_elements_);
  std::fill(node_ring_area_m2_.begin(), node_ring_area_m2_.end(), 0.0);
  for (std::size_t e = 0; e < n_elements; ++e) {
    const double length_m =
        std::hypot(state_.r_m[e + 1] - state_.r_m[e], state_.z_m[e + 1] - state_.z_m[e]);
    const NodeAreaShares shares = node_area_shares(state_.r_m[e], state_.r_m[e + 1], length_m);
    node_ring_area_m2_[e] += shares.node_a_m2;
    node_ring_area_m2_[e + 1] += shares.node_b_m2;
  }
  const auto top_pressure = [&](const std::size_t node) {
    const double area_m2 = node_ring_area_m2_[node];
    if (!(area_m2 > 0.0)) return 0.0;
    const Vec2 applied_N{nodal_force_r_N_[node], nodal_force_z_N_[node]};
    const double pressing_N = std::max(0.0, -dot(applied_N, director(static_cast<int>(node))));
    return (face_force_top_N_[node] + pressing_N) / area_m2;
  };
  const auto bottom_pressure = [&](const std::size_t node) {
    const double area_m2 = node_ring_area_m2_[node];
    return area_m2 > 0.0 ? face_force_bottom_N_[node] / area_m2 : 0.0;
  };
  for (std::size_t e = 0; e < n_elements; ++e) {
    face_pressure_top_Pa_[e] =
        std::max(0.0, element_pressure_Pa_[e]) + 0.5 * (top_pressure(e) + top_pressure(e + 1));
    face_pressure_bottom_Pa_[e] = 0.5 * (bottom_pressure(e) + bottom_pressure(e + 1));
  }
}

void SheetSolver::update_elements(const double dt_s) {
  if (settings_.through_thickness_stress) compute_face_pressures();
  // The yield function is chosen once per step, outside the element loop.
  std::visit([&](const auto& locus) { update_elements_with(dt_s, locus); }, yield_locus_);
}

template <class Locus>
void SheetSolver::update_elements_with(const double dt_s, const Locus& locus) {
  const double temperature_C = settings_.temperature_C;
  const double youngs_Pa = material_->youngs_modulus_Pa(temperature_C);
  const double shear_modulus_Pa = youngs_Pa / (2.0 * (1.0 + material_->poisson_ratio));
  const double shear_stiffness_per_thickness = settings_.shear_correction * shear_modulus_Pa;
  const double rate_factor = 1.0 / (dt_s * time_scale_);
  const material::PlaneStressElasticity elasticity{youngs_Pa, material_->poisson_ratio};
  // The rate of eq. 1 is the equivalent strain rate in the yield function's own measure (the
  // norm work-conjugate to its equivalent stress, yield_locus.hpp), of the point's total
  // in-plane increment: for Hill-48 at r = 1 the von Mises one, at r = 0.72 up to 8 % apart
  // (the non-quadratic functions' is taken without their search, to 0.2 %: a rate bucket is
  // 5 % wide).
  const bool fixed_rate = fixed_strain_rate_per_s_ > 0.0;
  const bool normal_stress = settings_.through_thickness_stress;
  const std::size_t n_points = index(n_points_);
  const double* const positions = rule_.position.data();
  const double* const weights = rule_.weight.data();
  const long n_elements = n_elements_;
  const std::size_t n_buckets = rate_slices_.size();
  // Elements are independent; each writes its own slots of the element force arrays, which
  // are gathered to the nodes in a fixed order below, so the result does not depend on the
  // number of threads.
  const auto update_element = [&](const std::size_t e) {
    ElementGeometry before;
    before.length_m = state_.length_m[e];
    before.mid_radius_m = state_.mid_radius_m[e];
    before.angle_rad = state_.angle_rad[e];
    const ElementGeometry after =
        element_geometry({state_.r_m[e], state_.z_m[e]}, {state_.r_m[e + 1], state_.z_m[e + 1]});
    const ShellStrainIncrement increment = shell_strain_increment(
        before, after, rotation_increment_rad_[e], rotation_increment_rad_[e + 1]);
    const double thickness_m = state_.thickness_m[e];
    const double half_thickness_m = 0.5 * thickness_m;
    double thickness_strain = 0.0;
    double sum_meridional = 0.0, sum_hoop = 0.0, moment_meridional = 0.0, moment_hoop = 0.0;
    const std::size_t first = e * n_points;
    // sigma_33 runs linearly from -p_bottom on the -n face to -p_top on the +n face, the
    // distribution that balances the face pressures with no shear gradient (membrane limit).
    const double pressure_top_Pa = normal_stress ? face_pressure_top_Pa_[e] : 0.0;
    const double pressure_bottom_Pa = normal_stress ? face_pressure_bottom_Pa_[e] : 0.0;
    for (std::size_t k = 0; k < n_points; ++k) {
      const double zeta_m = positions[k] * half_thickness_m;
      const double normal_stress_Pa = -0.5 * ((1.0 + positions[k]) * pressure_top_Pa +
                                              (1.0 - positions[k]) * pressure_bottom_Pa);
      material::StrainIncrement strain;
      strain.e11 = increment.membrane_meridional + zeta_m * increment.curvature_meridional_per_m;
      strain.e22 = increment.membrane_hoop + zeta_m * increment.curvature_hoop_per_m;
      material::MaterialPointState before_point;
      before_point.stress.s11_Pa = state_.stress_meridional_Pa[first + k];
      before_point.stress.s22_Pa = state_.stress_hoop_Pa[first + k];
      before_point.stress.s12_Pa = state_.stress_shear_Pa[first + k];
      before_point.eq_plastic_strain = state_.eq_plastic_strain[first + k];
      material::StressUpdate updated;
      // A point inside the lowest yield stress of any rate stays elastic whatever its rate
      // (the elastic step does not read the flow curve): settled before its rate is found.
      // A point whose strain moved in the last step is likely yielding still: it goes the
      // full path at once, and its bound (NaN: not taken yet) is taken once its strain has
      // stayed for a step.
      bool settled = false;
      if (floor_bounds_yield_) {
        FloorYield& floor = point_floor_yield_[first + k];
        if (floor.eq_plastic_strain == before_point.eq_plastic_strain) {
          if (std::isnan(floor.bound_Pa)) {
            floor.bound_Pa =
                rate_slices_.front().evaluate(before_point.eq_plastic_strain).stress_Pa *
                (1.0 - floor_yield_margin);
          }
          settled = material::elastic_update_with_normal_stress(
              locus, elasticity, before_point, strain, normal_stress_Pa, floor.bound_Pa, updated);
        } else {
          floor = {before_point.eq_plastic_strain, std::numeric_limits<double>::quiet_NaN()};
        }
      }
      if (!settled) {
        // The physical strain rate (docs/coupling.md): simulated rate over the time scale.
        const double strain_rate_per_s =
            fixed_rate ? fixed_strain_rate_per_s_
                       : locus.approximate_equivalent_strain(strain) * rate_factor;
        // The point's bucket of the last step is the likely one, then its neighbours (a
        // rate moves little from step to step): their bounds are checked before the
        // logarithm is taken.  The bounds are rate_bucket()'s exact transitions, so the
        // bucket found is the same either way.
        int& bucket = point_rate_bucket_[first + k];
        const auto cached = static_cast<std::size_t>(bucket);
        const auto holds = [&](const std::size_t b) {
          return strain_rate_per_s >= bucket_lower_rate_[b] &&
                 strain_rate_per_s < bucket_lower_rate_[b + 1];
        };
        if (!holds(cached)) {
          if (cached + 1 < n_buckets && holds(cached + 1)) {
            bucket = static_cast<int>(cached + 1);
          } else if (cached > 0 && holds(cached - 1)) {
            bucket = static_cast<int>(cached - 1);
          } else {
            bucket = rate_bucket(strain_rate_per_s);
          }
        }
        const material::FlowCurveSlice& slice = rate_slices_[static_cast<std::size_t>(bucket)];
        // The flow value at the point's strain: kept from an earlier step while the point
        // has neither yielded nor changed bucket (the same arguments give the same bits).
        CachedYield& yield = point_yield_[first + k];
        if (!(yield.bucket == bucket &&
              yield.eq_plastic_strain == before_point.eq_plastic_strain)) {
          yield = {before_point.eq_plastic_strain, bucket,
                   slice.evaluate(before_point.eq_plastic_strain)};
        }
        updated = material::update_with_normal_stress(locus, elasticity, slice, before_point,
                                                      strain, normal_stress_Pa, yield.value);
      }
      state_.stress_meridional_Pa[first + k] = updated.state.stress.s11_Pa;
      state_.stress_hoop_Pa[first + k] = updated.state.stress.s22_Pa;
      state_.stress_shear_Pa[first + k] = updated.state.stress.s12_Pa;
      state_.eq_plastic_strain[first + k] = updated.state.eq_plastic_strain;
      const double weight = weights[k];
      thickness_strain += weight * updated.thickness_strain_increment;
      sum_meridional += weight * updated.state.stress.s11_Pa;
      sum_hoop += weight * updated.state.stress.s22_Pa;
      moment_meridional += weight * positions[k] * updated.state.stress.s11_Pa;
      moment_hoop += weight * positions[k] * updated.state.stress.s22_Pa;
    }
    // The thickness follows the plane-stress thickness strain, averaged through the
    // section (the element keeps one thickness).
    const double new_thickness_m = thickness_m * std::exp(thickness_strain);
    state_.thickness_m[e] = new_thickness_m;
    double& shear_N_per_m = state_.transverse_shear_N_per_m[e];
    shear_N_per_m += shear_stiffness_per_thickness * new_thickness_m * increment.transverse_shear;
    StressResultants resultants;
    resultants.membrane_meridional_N_per_m = new_thickness_m * sum_meridional;
    resultants.membrane_hoop_N_per_m = new_thickness_m * sum_hoop;
    const double moment_arm = 0.5 * new_thickness_m * new_thickness_m;
    resultants.moment_meridional_N = moment_arm * moment_meridional;
    resultants.moment_hoop_N = moment_arm * moment_hoop;
    resultants.transverse_shear_N_per_m = shear_N_per_m;
    const ElementNodalForces forces = element_internal_forces(after, resultants);
    element_force_a_r_[e] = forces.force_a_N.x;
    element_force_a_z_[e] = forces.force_a_N.y;
    element_moment_a_[e] = forces.moment_a_N_m;
    element_force_b_r_[e] = forces.force_b_N.x;
    element_force_b_z_[e] = forces.force_b_N.y;
    element_moment_b_[e] = forces.moment_b_N_m;
    state_.length_m[e] = after.length_m;
    state_.mid_radius_m[e] = after.mid_radius_m;
    state_.angle_rad[e] = after.angle_rad;
  };
  if (settings_.n_threads > 1) {
#pragma omp parallel for schedule(static) num_threads(settings_.n_threads)
    for (long element = 0; element < n_elements; ++element) {
      update_element(static_cast<std::size_t>(element));
    }
  } else {
    // One thread: no OpenMP region at all (an idle pool thread spinning after a region would
    // compete with this one for the core).
    for (long element = 0; element < n_elements; ++element) {
      update_element(static_cast<std::size_t>(element));
    }
  }
  gather_internal_forces();
}

void SheetSolver::advance_to(const double time_s, const double max_dt_s) {
  while (state_.time_s < time_s) {
    double dt_s = stable_time_step_s();
    if (max_dt_s > 0.0) dt_s = std::min(dt_s, max_dt_s);
    const double remaining_s = time_s - state_.time_s;
    // Round-off can leave a remainder of a few ulp: no step for that (a tiny step would
    // also make the contact penalty m / dt^2 enormous).
    if (remaining_s <= 1e-9 * dt_s) break;
    // Avoid a sliver of a step at the end: take the remainder when it is close.
    if (remaining_s < 1.5 * dt_s) dt_s = remaining_s < dt_s ? remaining_s : 0.5 * remaining_s;
    if (!(dt_s > 0.0)) break;
    step(dt_s);
  }
}

RelaxationResult SheetSolver::relax_to_equilibrium(const RelaxationSettings& relaxation) {
  RelaxationResult result;
  const double own_damping_per_s = damping_per_s_;
  const double own_fixed_rate_per_s = fixed_strain_rate_per_s_;
  if (relaxation.strain_rate_per_s > 0.0) fixed_strain_rate_per_s_ = relaxation.strain_rate_per_s;
  const double dt_s = stable_time_step_s();
  for (result.steps = 0; result.steps < relaxation.max_steps; ++result.steps) {
    if (relaxation.adaptive_damping) {
      previous_internal_r_ = state_.internal_force_r_N;
      previous_internal_z_ = state_.internal_force_z_N;
      previous_internal_m_ = state_.internal_moment_N_m;
    }
    step(dt_s);
    result.residual = last_residual_;
    if (result.steps > 10 && last_residual_ < relaxation.residual_tolerance) {
      result.converged = true;
      break;
    }
    if (relaxation.adaptive_damping) {
      // Underwood (1983): omega^2 ~ (dx . df_int) / (dx . M dx) over the last step, the
      // Rayleigh quotient of the local tangent stiffness; critical damping c = 2 omega.
      double stiffness_work = 0.0, inertia_work = 0.0;
      for (std::size_t i = 0; i < index(n_nodes_); ++i) {
        const double dr = state_.velocity_r_m_per_s[i];
        const double dz = state_.velocity_z_m_per_s[i];
        const double dtheta = state_.angular_velocity_rad_per_s[i];
        stiffness_work += dr * (state_.internal_force_r_N[i] - previous_internal_r_[i]) +
                          dz * (state_.internal_force_z_N[i] - previous_internal_z_[i]) +
                          dtheta * (state_.internal_moment_N_m[i] - previous_internal_m_[i]);
        inertia_work += mass_kg_[i] * (dr * dr + dz * dz) * dt_s +
                        rotary_inertia_kg_m2_[i] * dtheta * dtheta * dt_s;
      }
      // A non-positive quotient (yielding, contact opening) carries no frequency: keep the
      // last damping rather than switching it off.
      const double omega_squared = inertia_work > 0.0 ? stiffness_work / inertia_work : 0.0;
      if (omega_squared > 0.0)
        damping_per_s_ = std::min(2.0 * std::sqrt(omega_squared), 1.8 / dt_s);
    }
  }
  damping_per_s_ = own_damping_per_s;
  fixed_strain_rate_per_s_ = own_fixed_rate_per_s;
  return result;
}

void SheetSolver::restore(const SheetState& state) {
  require(state.r_m.size() == index(n_nodes_) && state.thickness_m.size() == index(n_elements_) &&
              state.stress_meridional_Pa.size() == state_.stress_meridional_Pa.size() &&
              state.friction_force_N.size() == state_.friction_force_N.size() &&
              state.restraint_force_N.size() == state_.restraint_force_N.size(),
          "the restored state does not belong to this model");
  state_ = state;
  std::fill(contact_clearance_m_.begin(), contact_clearance_m_.end(), -1.0);  // query again
}

void SheetSolver::gather_internal_forces() noexcept {
  for (std::size_t i = 0; i < index(n_nodes_); ++i) {
    state_.internal_force_r_N[i] = 0.0;
    state_.internal_force_z_N[i] = 0.0;
    state_.internal_moment_N_m[i] = 0.0;
    if (i > 0) {
      state_.internal_force_r_N[i] += element_force_b_r_[i - 1];
      state_.internal_force_z_N[i] += element_force_b_z_[i - 1];
      state_.internal_moment_N_m[i] += element_moment_b_[i - 1];
    }
    if (i < index(n_elements_)) {
      state_.internal_force_r_N[i] += element_force_a_r_[i];
      state_.internal_force_z_N[i] += element_force_a_z_[i];
      state_.internal_moment_N_m[i] += element_moment_a_[i];
    }
  }
}

Vec2 SheetSolver::tool_reaction_N(const int tool) const noexcept {
  return tool_reaction_N_[index(tool)];
}

Vec2 SheetSolver::node_contact_force_N(const int node) const noexcept {
  const std::size_t i = index(node);
  return {contact_r_[i] + friction_r_[i], contact_z_[i] + friction_z_[i]};
}

double SheetSolver::total_mass_kg() const noexcept {
  double total = 0.0;
  for (const double mass : mass_kg_) total += mass;
  return total;
}

double SheetSolver::membrane_meridional_N_per_m(const int element) const noexcept {
  double sum = 0.0;
  const std::size_t first = index(element) * index(n_points_);
  for (std::size_t k = 0; k < index(n_points_); ++k) {
    sum += rule_.weight[k] * state_.stress_meridional_Pa[first + k];
  }
  return sum * state_.thickness_m[index(element)];
}

double SheetSolver::membrane_hoop_N_per_m(const int element) const noexcept {
  double sum = 0.0;
  const std::size_t first = index(element) * index(n_points_);
  for (std::size_t k = 0; k < index(n_points_); ++k) {
    sum += rule_.weight[k] * state_.stress_hoop_Pa[first + k];
  }
  return sum * state_.thickness_m[index(element)];
}

std::vector<ElementResult> SheetSolver::element_results() const {
  std::vector<ElementResult> results(index(n_elements_));
  double arc_m = 0.0;
  for (std::size_t e = 0; e < results.size(); ++e) {
    ElementResult& result = results[e];
    result.initial_radius_m = initial_mid_radius_m_[e];
    result.initial_z_m = 0.5 * (initial_z_m_[e] + initial_z_m_[e + 1]);
    result.r_m = 0.5 * (state_.r_m[e] + state_.r_m[e + 1]);
    result.z_m = 0.5 * (state_.z_m[e] + state_.z_m[e + 1]);
    const double length_m =
        std::hypot(state_.r_m[e + 1] - state_.r_m[e], state_.z_m[e + 1] - state_.z_m[e]);
    result.arc_length_m = arc_m + 0.5 * length_m;
    arc_m += length_m;
    result.thickness_m = state_.thickness_m[e];
    result.meridional_strain = std::log(length_m / initial_length_m_[e]);
    result.hoop_strain = std::log(result.r_m / initial_mid_radius_m_[e]);
    result.thickness_strain = std::log(result.thickness_m / settings_.initial_thickness_m);
    result.major_strain = std::max(result.meridional_strain, result.hoop_strain);
    result.minor_strain = std::min(result.meridional_strain, result.hoop_strain);
    const std::size_t first = e * index(n_points_);
    for (std::size_t k = 0; k < index(n_points_); ++k) {
      const double strain = state_.eq_plastic_strain[first + k];
      result.eq_plastic_strain += rule_.weight[k] * strain;
      result.max_eq_plastic_strain = std::max(result.max_eq_plastic_strain, strain);
      result.meridional_stress_Pa += rule_.weight[k] * state_.stress_meridional_Pa[first + k];
      result.hoop_stress_Pa += rule_.weight[k] * state_.stress_hoop_Pa[first + k];
    }
    if (settings_.through_thickness_stress) {
      result.through_thickness_stress_Pa =
          -0.5 * (face_pressure_top_Pa_[e] + face_pressure_bottom_Pa_[e]);
    }
  }
  return results;
}

void SheetSolver::face_polyline(const int side, FacePolyline& face) const {
  face.position_m.resize(index(n_nodes_));
  face.velocity_m_per_s.resize(index(n_nodes_));
  const double sign = side >= 0 ? 1.0 : -1.0;
  for (int node = 0; node < n_nodes_; ++node) {
    const std::size_t i = index(node);
    const Vec2 offset = director(node) * (sign * 0.5 * node_thickness_m(node));
    face.position_m[i] = Vec2{state_.r_m[i], state_.z_m[i]} + offset;
    face.velocity_m_per_s[i] = Vec2{state_.velocity_r_m_per_s[i], state_.velocity_z_m_per_s[i]} +
                               perp(offset) * state_.angular_velocity_rad_per_s[i];
  }
}

}  // namespace hgmf::fe
