#pragma once
// The explicit solver of the axisymmetric sheet: 2-node shell elements
// (fe/shell_kinematics.hpp), the sheet material per through-thickness point (the yield
// function's pure update, material/yield_locus.hpp), central-difference time integration with
// lumped mass and rotary inertia, rigid tools with penalty Coulomb contact on both faces, follower
// pressure and nodal forces set from outside.  See docs/fe.md.
//
// Units: SI.  Forces and moments are those on the whole ring (2 pi r around), in N and
// N m; a per-length DEM force f [N/m] at radius r becomes f 2 pi r (the coupling does it).
//
// Hot data is kept as arrays (SheetState and the force arrays below); nothing is allocated
// inside step().
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/vec2.hpp"
#include "fe/energy_account.hpp"
#include "fe/rigid_profile.hpp"
#include "fe/sheet_mesh.hpp"
#include "fe/sheet_state.hpp"
#include "fe/through_thickness.hpp"
#include "material/flow_law.hpp"
#include "material/sheet_material.hpp"
#include "material/yield_locus.hpp"

namespace hgmf::fe {

/// The solver's settings.  What the case sets has no default (io builds it: sheet.thickness,
/// process.temperature, sheet.thickness_points); the numerical knobs below keep theirs.
struct SheetSolverSettings {
  double initial_thickness_m{};  ///< t0
  double temperature_C{};        ///< isothermal forming temperature [degC]
  int n_thickness_points{};      ///< Simpson points through the thickness (odd, >= 3)
  /// The through-thickness stress s33 from the pressures on the two faces (true), or plane
  /// stress s33 = 0 (false).  With it a sheet pinched between two tools (the flange that has
  /// thickened to the holder gap) is ironed: the squeeze stops its thickening while it keeps
  /// drawing in, instead of piling thickness into the tools' penalty (docs/fe.md).
  bool through_thickness_stress{};
  /// Physical time per simulated time (docs/coupling.md): the flow law sees the strain rate
  /// (equivalent strain increment / dt) / time_scale.
  double time_scale = 1.0;
  double stable_step_safety = 0.8;  ///< fraction of the critical step used by stable_time_step_s
  /// Mass scaling: elements whose stable step is below this get their density raised so
  /// that it reaches it [s]; 0 switches mass scaling off.
  double mass_scaling_target_step_s = 0.0;
  double damping_per_s = 0.0;           ///< mass-proportional damping coefficient c: f = -c m v
  double shear_correction = 5.0 / 6.0;  ///< transverse shear correction factor k
  /// Contact penalty k = factor * m_node / dt0^2 (normal and tangential), dt0 the stable
  /// step of the initial mesh: stiff enough that penetrations stay small against the step's
  /// displacements, soft enough (factor << 1) not to lower the stable step (Belytschko et
  /// al., chapter 10).
  double contact_penalty_factor = 0.1;
  /// Threads for the element loop (OpenMP); results are identical for any count.
  int n_threads = 1;
};

/// The fields of SheetSolverSettings that come from the case, as validate() names them
/// (ParameterError, core/errors.hpp).
enum class SheetSolverField {
  initial_thickness,
  temperature,
  n_thickness_points,
  time_scale,
  count
};

/// Throws ParameterError<SheetSolverField> when a setting from the case cannot be used: a
/// thickness <= 0, a non-finite temperature, an even or too small number of thickness
/// points, a time scale <= 0.  The SheetSolver's constructor checks the numerical knobs.
void validate(const SheetSolverSettings& settings);

/// Which of a node's freedoms are held (velocity kept zero).
struct NodeFixity {
  bool radial = false;
  bool axial = false;
  bool rotation = false;
};

/// A rigid, fixed tool and its friction with the sheet.
struct RigidTool {
  RigidProfile profile;
  double friction_coefficient{};  ///< sheet-tool Coulomb friction
};

/// Per-element results (the quantities of sheet.csv, docs/outputs.md).
struct ElementResult {
  double initial_radius_m = 0.0;  ///< mid-point radius at the start
  double initial_z_m = 0.0;
  double r_m = 0.0;  ///< current mid-point
  double z_m = 0.0;
  double arc_length_m = 0.0;  ///< current arc length from the first node to the mid-point
  double thickness_m = 0.0;
  double meridional_strain = 0.0;      ///< ln(L / L0) (true strain)
  double hoop_strain = 0.0;            ///< ln(r / r0)
  double thickness_strain = 0.0;       ///< ln(t / t0)
  double major_strain = 0.0;           ///< larger of the in-plane true strains
  double minor_strain = 0.0;           ///< smaller of them
  double eq_plastic_strain = 0.0;      ///< through-thickness average
  double max_eq_plastic_strain = 0.0;  ///< largest over the thickness points
  double meridional_stress_Pa = 0.0;   ///< through-thickness mean of sigma_11, N_s / t
  double hoop_stress_Pa = 0.0;         ///< through-thickness mean of sigma_22, N_theta / t
  /// Through-thickness mean of sigma_33 = -(p_top + p_bottom) / 2 in the last step (0 with
  /// plane stress) [Pa].
  double through_thickness_stress_Pa = 0.0;
};

/// The sheet's face as a polyline with velocities (the granule-side wall of the coupling).
struct FacePolyline {
  std::vector<Vec2> position_m;
  std::vector<Vec2> velocity_m_per_s;
};

struct RelaxationSettings {
  double residual_tolerance = 1e-4;  ///< out-of-balance force norm over load norm
  long max_steps = 200000;
  /// Damping from Underwood's estimate of the lowest active frequency (a Rayleigh quotient
  /// of the last step's stiffness): c = 2 omega (critical).  Off: the solver's own damping.
  bool adaptive_damping = true;
  /// The physical strain rate the flow law sees during the relaxation [1/s]: relaxation
  /// steps run in pseudo-time, so their own rates mean nothing; the staggered coupling
  /// passes the rate of its load increment (equivalent strain of the increment over its
  /// physical duration).  0: rates from the steps and the time scale, as in step().
  double strain_rate_per_s = 0.0;
};

struct RelaxationResult {
  bool converged = false;
  long steps = 0;
  double residual = 0.0;  ///< final out-of-balance norm over load norm
};

class SheetSolver {
 public:
  /// Builds the model from the initial meridian.  A node at r = 0 gets the symmetry
  /// conditions (no radial motion, no rotation).  Throws hgmf::InputError on a bad mesh or
  /// settings (fewer than one element, nodes not distinct, even point count, ...).
  SheetSolver(const SheetMesh& mesh, const material::SheetMaterial& material,
              const SheetSolverSettings& settings);

  // --- set-up -----------------------------------------------------------------------
  void set_fixity(int node, NodeFixity fixity);
  /// Adds a tool; returns its index for tool_reaction_N.
  int add_tool(RigidTool tool);
  void set_damping_per_s(double damping_per_s) noexcept { damping_per_s_ = damping_per_s; }
  void set_time_scale(double physical_per_simulated) noexcept {
    time_scale_ = physical_per_simulated;
  }
  /// Makes every point use this physical strain rate [1/s] instead of its own (0: off).
  void set_fixed_strain_rate(double strain_rate_per_s) noexcept {
    fixed_strain_rate_per_s_ = strain_rate_per_s;
  }

  // --- loads, set before each step ------------------------------------------------------
  /// Uniform pressure on the +n face (pushes along -n, i.e. downwards for a flat sheet
  /// meshed outwards), following the deformed surface [Pa].
  void set_uniform_pressure(double pressure_Pa);
  /// A pressure per element along the generatrix [Pa] (size n_elements).
  void set_element_pressures(std::span<const double> pressure_Pa);
  [[nodiscard]] std::span<const double> element_pressures_Pa() const noexcept {
    return element_pressure_Pa_;
  }
  /// Nodal ring force and moment added to the loads until changed [N, N m].
  void set_nodal_force(int node, Vec2 force_N, double moment_N_m = 0.0);
  void clear_nodal_forces() noexcept;
  /// A drawing restraint on each node, until changed: a stick-slip force along the
  /// generatrix that opposes the node's sliding and is capped at cap_N[node] [N, ring]
  /// (the restraint of a wrinkled flange, fe/wrinkle_restraint.hpp).  Size n_nodes; zeros
  /// switch it off.  Its spring force is part of the state, so a restored run continues.
  void set_restraint_caps(std::span<const double> cap_N);
  /// The restraint's force on each node during the last step, along the generatrix [N].
  [[nodiscard]] std::span<const double> restraint_forces_N() const noexcept {
    return state_.restraint_force_N;
  }

  // --- time integration --------------------------------------------------------------
  /// Stable step of the current configuration (with mass scaling) times the safety factor.
  [[nodiscard]] double stable_time_step_s() const noexcept;
  /// One central-difference step of size dt_s (loads as currently set).
  void step(double dt_s);
  /// Steps of at most max_dt_s (0: the stable step) until the simulated time reaches time_s.
  void advance_to(double time_s, double max_dt_s = 0.0);
  /// Dynamic relaxation to static equilibrium under the loads as currently set.
  RelaxationResult relax_to_equilibrium(const RelaxationSettings& relaxation);

  // --- results -----------------------------------------------------------------------
  [[nodiscard]] const SheetState& state() const noexcept { return state_; }
  /// Resumes from a checkpointed state of the same model (same mesh, tools, settings).
  void restore(const SheetState& state);
  [[nodiscard]] const EnergyAccount& energy() const noexcept { return state_.energy; }
  [[nodiscard]] double time_s() const noexcept { return state_.time_s; }
  [[nodiscard]] int n_nodes() const noexcept { return n_nodes_; }
  [[nodiscard]] int n_elements() const noexcept { return n_elements_; }
  [[nodiscard]] int n_thickness_points() const noexcept { return n_points_; }
  [[nodiscard]] Vec2 node_position_m(int node) const noexcept;
  /// Force the sheet exerts on the tool, summed over the ring [N] (z: the axial force).
  [[nodiscard]] Vec2 tool_reaction_N(int tool) const noexcept;
  /// Contact force from all tools on a node during the last step [N].
  [[nodiscard]] Vec2 node_contact_force_N(int node) const noexcept;
  /// Out-of-balance force norm over load norm at the start of the last step.
  [[nodiscard]] double last_residual() const noexcept { return last_residual_; }
  /// Total lumped mass (with mass scaling) and the physical mass [kg].
  [[nodiscard]] double total_mass_kg() const noexcept;
  [[nodiscard]] double physical_mass_kg() const noexcept { return physical_mass_kg_; }
  [[nodiscard]] std::vector<ElementResult> element_results() const;
  /// The +n face (side = +1) or the -n face (side = -1): node positions offset by half the
  /// nodal thickness along the director, and their velocities.  Fills `face` in place.
  void face_polyline(int side, FacePolyline& face) const;
  /// Mean stress resultants of an element [N/m]: N_s, N_theta from the stored stresses.
  [[nodiscard]] double membrane_meridional_N_per_m(int element) const noexcept;
  [[nodiscard]] double membrane_hoop_N_per_m(int element) const noexcept;
  [[nodiscard]] const material::SheetMaterial& material() const noexcept { return *material_; }
  [[nodiscard]] const SheetSolverSettings& settings() const noexcept { return settings_; }

 private:
  void compute_external_forces();
  void compute_contact_forces();
  void update_elements(double dt_s);
  /// The element loop for one yield function (update_elements() visits yield_locus_ once).
  template <class Locus>
  void update_elements_with(double dt_s, const Locus& locus);
  void shrink_contact_clearances(double dt_s) noexcept;
  void add_restraint_forces() noexcept;
  void gather_internal_forces() noexcept;
  /// The pressures on the +n and -n faces of every element in this step [Pa]: the bead
  /// pressure and the tools' normal contact forces over the nodes' ring areas.
  void compute_face_pressures() noexcept;
  [[nodiscard]] double node_thickness_m(int node) const noexcept;
  [[nodiscard]] Vec2 director(int node) const noexcept;

  [[nodiscard]] int rate_bucket(double strain_rate_per_s) const noexcept;
  void build_rate_slices();

  // Held by pointer so that the frozen flow slices, which refer into it, stay valid when the
  // solver is moved (the solver is move-only).
  std::unique_ptr<const material::SheetMaterial> material_;
  SheetSolverSettings settings_;
  ThroughThicknessRule rule_;
  int n_nodes_ = 0;
  int n_elements_ = 0;
  int n_points_ = 0;
  double time_scale_ = 1.0;
  double damping_per_s_ = 0.0;
  double fixed_strain_rate_per_s_ = 0.0;
  double physical_mass_kg_ = 0.0;
  double penalty_reference_step_s_ = 0.0;  ///< stable step of the initial mesh [s]
  double rate_floor_per_s_ = 0.0;          ///< strain rates below it are the same to the flow law
  double inverse_log_rate_ratio_ = 0.0;
  std::vector<material::FlowCurveSlice> rate_slices_;  ///< flow curve frozen per rate bucket
  material::YieldLocus yield_locus_;       ///< the sheet's yield function at the temperature
  std::vector<double> bucket_lower_rate_;  ///< [1/s] bucket k holds [lower[k], lower[k+1])
  std::vector<int> point_rate_bucket_;     ///< per point: its bucket of the last step (a cache)
  /// Per point: the flow curve's value at a plastic strain in a rate bucket, and which (a
  /// cache: a point that stays elastic in its bucket skips the pow() of its elastic check).
  struct CachedYield {
    double eq_plastic_strain;
    int bucket;
    material::FlowValue value;
  };
  std::vector<CachedYield> point_yield_;
  /// Whether bucket 0's yield stress is the lowest of all buckets at any plastic strain.
  bool floor_bounds_yield_ = false;
  /// Per point: bucket 0's yield stress at a plastic strain, lowered by floor_yield_margin
  /// (a cache, as point_yield_): a trial stress inside it is elastic in every bucket.
  struct FloorYield {
    double eq_plastic_strain;
    double bound_Pa;
  };
  std::vector<FloorYield> point_floor_yield_;
  /// Far above the rounding of pow() (1e-16), which could otherwise put another bucket's
  /// value an ulp below bucket 0's: a point within it of bucket 0's yield stress only
  /// takes the full path.
  static constexpr double floor_yield_margin = 1e-9;

  // Model (fixed after construction).
  std::vector<double> initial_r_m_, initial_z_m_;
  std::vector<double> initial_length_m_, initial_mid_radius_m_;
  std::vector<double> initial_director_angle_rad_;
  std::vector<double> density_scale_;  ///< per element, >= 1 with mass scaling
  std::vector<double> mass_kg_, rotary_inertia_kg_m2_;
  std::vector<std::uint8_t> fixed_r_, fixed_z_, fixed_rotation_;
  std::vector<RigidTool> tools_;

  // Loads.
  std::vector<double> element_pressure_Pa_;
  std::vector<double> nodal_force_r_N_, nodal_force_z_N_, nodal_moment_N_m_;
  std::vector<double> restraint_cap_N_;  ///< per node; empty or all zero: no restraint
  bool has_restraint_ = false;

  // Force arrays (per node), recomputed every step.
  std::vector<double> external_r_, external_z_, external_m_;
  std::vector<double> contact_r_, contact_z_, contact_m_;     ///< normal contact
  std::vector<double> friction_r_, friction_z_, friction_m_;  ///< tangential contact
  std::vector<double> previous_internal_r_, previous_internal_z_, previous_internal_m_;
  std::vector<double> rotation_increment_rad_;
  // Per element: internal forces of the last update, gathered to the nodes.
  std::vector<double> element_force_a_r_, element_force_a_z_, element_moment_a_;
  std::vector<double> element_force_b_r_, element_force_b_z_, element_moment_b_;
  std::vector<Vec2> tool_reaction_N_;
  // Per node: the tools' normal contact force on the +n and on the -n face in this step [N];
  // per element: the pressure on each face [Pa] (through_thickness_stress only).
  std::vector<double> face_force_top_N_, face_force_bottom_N_;
  std::vector<double> node_ring_area_m2_;
  std::vector<double> face_pressure_top_Pa_, face_pressure_bottom_Pa_;
  // Per tool and node: a lower bound of the faces' gap, and the thickness it was measured
  // with (a cache that skips queries far from the tools; not part of the state).
  std::vector<double> contact_clearance_m_, contact_query_thickness_m_;
  double last_residual_ = 0.0;

  SheetState state_;
};

}  // namespace hgmf::fe
