#include "io/case_schema.hpp"

#include <algorithm>
#include <utility>

#include <fmt/format.h>

#include "core/constants.hpp"

namespace hgmf::io {

bool Range::contains(const double value) const noexcept {
  if (min && (min_inclusive ? value < *min : value <= *min)) return false;
  if (max && (max_inclusive ? value > *max : value >= *max)) return false;
  return true;
}

std::string Range::describe(const std::string_view unit) const {
  const std::string suffix = unit.empty() ? "" : fmt::format(" {}", unit);
  if (min && max)
    return fmt::format("in {}{:.6g}, {:.6g}{}{}", min_inclusive ? '[' : '(', *min, *max,
                       max_inclusive ? ']' : ')', suffix);
  if (min) return fmt::format("{} {:.6g}{}", min_inclusive ? ">=" : ">", *min, suffix);
  if (max) return fmt::format("{} {:.6g}{}", max_inclusive ? "<=" : "<", *max, suffix);
  return "any value";
}

namespace {

Range between(const double low, const double high) { return Range{low, high, true, true}; }
Range above_below(const double low, const double high) { return Range{low, high, false, false}; }
Range unbounded() { return Range{}; }

template <class Section, class Field>
KeyDeclaration declare_key(std::string key, const KeyKind kind, std::string unit,
                           std::string default_toml, Range range, std::vector<std::string> choices,
                           std::string help, Section CaseSpec::*section, Field Section::*field) {
  KeyDeclaration declaration;
  declaration.key = std::move(key);
  declaration.kind = kind;
  declaration.unit = std::move(unit);
  declaration.default_toml = std::move(default_toml);
  declaration.range = range;
  declaration.choices = std::move(choices);
  declaration.help = std::move(help);
  declaration.assign = [section, field](CaseSpec& spec, const Value& value) {
    (spec.*section).*field = std::get<Field>(value);
  };
  declaration.read = [section, field](const CaseSpec& spec) -> Value {
    return (spec.*section).*field;
  };
  return declaration;
}

template <class Section>
KeyDeclaration quantity(std::string key, double Section::*field, Section CaseSpec::*section,
                        std::string unit, std::string default_text, Range range, std::string help) {
  return declare_key(std::move(key), KeyKind::quantity, std::move(unit),
                     fmt::format("\"{}\"", default_text), range, {}, std::move(help), section,
                     field);
}

template <class Section>
KeyDeclaration number(std::string key, double Section::*field, Section CaseSpec::*section,
                      std::string default_text, Range range, std::string help) {
  return declare_key(std::move(key), KeyKind::number, "", std::move(default_text), range, {},
                     std::move(help), section, field);
}

template <class Section>
KeyDeclaration integer(std::string key, std::int64_t Section::*field, Section CaseSpec::*section,
                       std::string default_text, Range range, std::string help) {
  return declare_key(std::move(key), KeyKind::integer, "", std::move(default_text), range, {},
                     std::move(help), section, field);
}

template <class Section>
KeyDeclaration boolean(std::string key, bool Section::*field, Section CaseSpec::*section,
                       std::string default_text, std::string help) {
  return declare_key(std::move(key), KeyKind::boolean, "", std::move(default_text), unbounded(), {},
                     std::move(help), section, field);
}

template <class Section>
KeyDeclaration choice(std::string key, std::string Section::*field, Section CaseSpec::*section,
                      std::vector<std::string> choices, std::string help) {
  std::string default_toml = fmt::format("\"{}\"", choices.front());
  return declare_key(std::move(key), KeyKind::choice, "", std::move(default_toml), unbounded(),
                     std::move(choices), std::move(help), section, field);
}

template <class Section>
KeyDeclaration path(std::string key, std::string Section::*field, Section CaseSpec::*section,
                    std::string help) {
  return declare_key(std::move(key), KeyKind::path, "", "\"\"", unbounded(), {}, std::move(help),
                     section, field);
}

template <class Section>
KeyDeclaration quantity_list(std::string key, std::vector<double> Section::*field,
                             Section CaseSpec::*section, std::string unit, std::string default_toml,
                             Range range, std::string help) {
  return declare_key(std::move(key), KeyKind::quantity_list, std::move(unit),
                     std::move(default_toml), range, {}, std::move(help), section, field);
}

template <class Section>
KeyDeclaration number_list(std::string key, std::vector<double> Section::*field,
                           Section CaseSpec::*section, std::string default_toml, Range range,
                           std::string help) {
  return declare_key(std::move(key), KeyKind::number_list, "", std::move(default_toml), range, {},
                     std::move(help), section, field);
}

std::vector<KeyDeclaration> declare_all() {
  using S = SheetSpec;
  using F = FlcSpec;
  using T = ToolsSpec;
  using B = BedSpec;
  using P = ProcessSpec;
  using C = CouplingSpec;
  constexpr auto sheet = &CaseSpec::sheet;
  constexpr auto flc = &CaseSpec::flc;
  constexpr auto tools = &CaseSpec::tools;
  constexpr auto bed = &CaseSpec::bed;
  constexpr auto process = &CaseSpec::process;
  constexpr auto coupling = &CaseSpec::coupling;
  using U = BulgeSpec;
  constexpr auto bulge = &CaseSpec::bulge;
  using Q = CompressionSpec;
  constexpr auto compression = &CaseSpec::compression;
  using R = PressureTestSpec;
  constexpr auto pressure_test = &CaseSpec::pressure_test;
  using O = OutputSpec;
  constexpr auto output = &CaseSpec::output;
  return {
      // --- sheet: AA7075-T6, docs/material.md ---
      quantity("sheet.thickness", &S::thickness_m, sheet, "m", "1.0 mm", between(0.05e-3, 10e-3),
               "initial sheet thickness t0 (source)"),
      quantity("sheet.blank_diameter", &S::blank_diameter_m, sheet, "m", "125 mm",
               between(5e-3, 2.0), "blank diameter D0 (source; also studied: 130 mm)"),
      integer("sheet.elements", &S::n_elements, sheet, "250", between(4, 20000),
              "number of shell elements along the blank's radius"),
      integer("sheet.thickness_points", &S::n_thickness_points, sheet, "7", between(3, 31),
              "Simpson integration points through the thickness (odd)"),
      quantity("sheet.density", &S::density_kg_per_m3, sheet, "kg/m^3", "2810 kg/m^3",
               between(500.0, 25000.0), "sheet density (assumed); metals"),
      quantity("sheet.youngs_modulus_20C", &S::youngs_modulus_20C_Pa, sheet, "Pa", "71 GPa",
               between(1e9, 1e12), "Young's modulus at 20 degC; linear in temperature (assumed)"),
      quantity("sheet.youngs_modulus_300C", &S::youngs_modulus_300C_Pa, sheet, "Pa", "60 GPa",
               between(1e9, 1e12), "Young's modulus at 300 degC (assumed)"),
      number("sheet.poisson_ratio", &S::poisson_ratio, sheet, "0.33", Range{0.0, 0.5, true, false},
             "Poisson's ratio (assumed)"),
      quantity("sheet.r_slope", &S::r_slope_per_C, sheet, "1/degC", "0.0011 1/degC",
               between(-0.1, 0.1),
               "normal anisotropy r(t) = r_slope * t + r_intercept, eq. 2 of the source study "
               "(docs/material.md) (source)"),
      number("sheet.r_intercept", &S::r_intercept, sheet, "0.4457", between(-1.0, 10.0),
             "normal anisotropy at 0 degC, eq. 2 of the source study (docs/material.md) (source); "
             "r(t) > 0 (Hosford, Yld2000-2d) "
             "or > -0.5 (Hill-48) is checked at the process temperature"),
      choice("sheet.flow_model", &S::flow_model, sheet, {"power_law", "table"},
             "flow stress: eq. 1 of the source study (docs/material.md) (power_law) or the "
             "tabulated curves of sheet.flow_table"),
      quantity("sheet.strength_coefficient", &S::strength_coefficient_Pa, sheet, "Pa", "791.59 MPa",
               between(1e6, 1e10), "K of eq. 1 of the source study (docs/material.md) (source)"),
      number("sheet.hardening_exponent", &S::hardening_exponent, sheet, "0.1328",
             above_below(0.0, 1.0), "n of eq. 1 of the source study (docs/material.md) (source)"),
      number("sheet.rate_sensitivity", &S::rate_sensitivity, sheet, "0.0208", between(0.0, 1.0),
             "m of eq. 1 of the source study (docs/material.md) (source)"),
      quantity(
          "sheet.thermal_softening", &S::thermal_softening_per_C, sheet, "1/degC", "0.0017 1/degC",
          between(0.0, 0.1),
          "b of the factor exp(-b t) in eq. 1 of the source study (docs/material.md) (source)"),
      quantity("sheet.strain_rate_floor", &S::strain_rate_floor_per_s, sheet, "1/s", "1e-5 1/s",
               between(1e-12, 1.0), "strain rates below this are raised to it in eq. 1 (assumed)"),
      path("sheet.flow_table", &S::flow_table_file, sheet,
           "CSV of flow curves (temperature_C,strain_rate_per_s,plastic_strain,stress_MPa), "
           "used when sheet.flow_model = \"table\""),
      choice("sheet.yield_function", &S::yield_function, sheet, {"hosford", "yld2000", "hill48"},
             "yield function, normal anisotropy r(t) of eq. 2: Hosford 1979, Yld2000-2d or "
             "Hill-48 (docs/material.md)"),
      number("sheet.yield_exponent", &S::yield_exponent, sheet, "8", between(2.0, 16.0),
             "exponent a of Hosford and Yld2000-2d (8 for FCC metals such as aluminium)"),
      number("sheet.biaxial_yield_ratio", &S::biaxial_yield_ratio, sheet, "1.0", between(0.5, 2.0),
             "equibiaxial over uniaxial yield stress of Yld2000-2d (assumed; not measured)"),
      choice("sheet.through_thickness_stress", &S::through_thickness_stress, sheet,
             {"face_pressures", "plane_stress"},
             "through-thickness stress of the sheet: from the bead and tool pressures on its "
             "two faces, so that a flange pinched in the holder gap is ironed (face_pressures), "
             "or zero (plane_stress; docs/fe.md)"),

      // --- forming-limit curve ---
      choice("flc.method", &F::method, flc, {"marciniak_kuczynski", "table"},
             "Marciniak-Kuczynski with sheet.yield_function and the flow law, or the table of "
             "flc.table"),
      number("flc.imperfection", &F::imperfection, flc, "0.99", above_below(0.0, 1.0),
             "M-K thickness imperfection f0 = groove / nominal thickness"),
      quantity("flc.strain_rate", &F::strain_rate_per_s, flc, "1/s", "0.01 1/s", between(1e-8, 1e4),
               "equivalent strain rate of the homogeneous zone in M-K (assumed)"),
      number("flc.path_ratio_min", &F::path_ratio_min, flc, "-1.0", between(-1.0, 1.0),
             "smallest strain path ratio eps2/eps1 (drawn flange material reaches -1)"),
      number("flc.path_ratio_max", &F::path_ratio_max, flc, "1.0", between(-1.0, 1.0),
             "largest strain path ratio eps2/eps1"),
      integer("flc.path_ratios", &F::n_path_ratios, flc, "21", between(2, 201),
              "number of path ratios from min to max"),
      number("flc.strain_increment", &F::strain_increment, flc, "0.001", between(1e-5, 0.05),
             "M-K increment of the homogeneous zone's equivalent plastic strain"),
      quantity("flc.groove_angle_step", &F::groove_angle_step_rad, flc, "rad", "5 deg",
               between(0.1 * pi / 180.0, 0.5 * pi),
               "coarse step of the initial groove-angle search (left side)"),
      quantity("flc.max_groove_angle", &F::max_groove_angle_rad, flc, "rad", "45 deg",
               Range{0.0, 1.5707963267948966, true, false},
               "largest initial groove angle searched"),
      quantity("flc.groove_angle_tolerance", &F::groove_angle_tolerance_rad, flc, "rad", "0.25 deg",
               between(0.0, 0.5 * pi),
               "the coarse minimum is refined by golden section to this angle (0: none)"),
      number("flc.max_strain", &F::max_eq_strain, flc, "3.0", Range{0.0, 10.0, false, true},
             "M-K gives up (no necking) beyond this equivalent strain of the homogeneous zone"),
      number("flc.localization_ratio", &F::localization_ratio, flc, "10",
             Range{1.0, 1000.0, false, true},
             "necking when the groove's strain increment exceeds this multiple of the zone's"),
      path("flc.table", &F::table_file, flc,
           "CSV of a measured FLC (temperature_C,minor_strain,major_strain), for flc.method = "
           "\"table\""),

      // --- tools: docs/README.md, the default process ---
      quantity("tools.die_opening_diameter", &T::die_opening_diameter_m, tools, "m", "80 mm",
               between(5e-3, 2.0), "d0: where the entrance fillet meets the cone (source)"),
      quantity("tools.die_fillet_radius", &T::die_fillet_radius_m, tools, "m", "5 mm",
               between(0.1e-3, 0.2), "R_D: die entrance fillet (source)"),
      quantity("tools.cone_half_angle", &T::cone_half_angle_rad, tools, "rad", "15 deg",
               Range{0.0, 1.5707963267948966, true, false},
               "conical die wall, generatrix to axis (source)"),
      quantity("tools.cone_depth", &T::cone_depth_m, tools, "m", "70 mm", between(1e-3, 2.0),
               "depth of the cone below the die face (assumed)"),
      number("tools.holder_gap_ratio", &T::holder_gap_ratio, tools, "1.15", Range{1.0, 5.0, false},
             "blank-holder gap over t0 (source: 1.10, 1.15, 1.20)"),
      quantity("tools.holder_edge_radius", &T::holder_edge_radius_m, tools, "m", "1.5 mm",
               between(0.05e-3, 0.05), "round on the blank holder's inner edge (assumed)"),
      quantity("tools.chamber_diameter", &T::chamber_diameter_m, tools, "m", "90 mm",
               between(5e-3, 2.0), "inner diameter of the bed chamber, d0 + 2 R_D (assumed)"),
      number("tools.friction", &T::sheet_tool_friction, tools, "0.08", between(0.0, 2.0),
             "Coulomb friction sheet-die and sheet-holder (source)"),
      choice("tools.flange_wrinkling", &T::flange_wrinkling, tools,
             {"restraint", "indicator", "off"},
             "flange wrinkling in the holder clearance (docs/wrinkling.md): evaluate it and add "
             "the restraint of the waves to the draw (restraint), only evaluate and report it "
             "(indicator), or neither (off)"),

      // --- bed: 5# NMG, docs/dem.md ---
      quantity("bed.height", &B::height_m, bed, "m", "60 mm", between(1e-3, 2.0),
               "bed height before the stroke (assumed)"),
      quantity_list("bed.particle_diameters", &B::real_diameters_m, bed, "m",
                    "[\"0.117 mm\", \"0.125 mm\", \"0.140 mm\"]", between(1e-6, 20e-3),
                    "real bead diameters (source)"),
      number_list("bed.number_ratio", &B::number_ratio, bed, "[1, 2, 1]", between(1e-6, 1e6),
                  "number ratio of the diameters (source)"),
      number("bed.size_amplification", &B::size_amplification, bed, "2.5", between(1.0, 100.0),
             "simulated diameter over real diameter (source); the particle count goes with its "
             "inverse square (bed.max_particles)"),
      quantity("bed.density", &B::density_kg_per_m3, bed, "kg/m^3", "2600 kg/m^3",
               between(100.0, 25000.0), "bead density (source)"),
      quantity("bed.normal_stiffness", &B::normal_stiffness_N_per_m2, bed, "N/m^2", "2.5e8 N/m^2",
               between(1e3, 1e13),
               "particle normal stiffness kn, force per overlap per metre of depth (source)"),
      quantity("bed.shear_stiffness", &B::shear_stiffness_N_per_m2, bed, "N/m^2", "1.0e8 N/m^2",
               between(1e3, 1e13), "particle shear stiffness ks (source)"),
      number("bed.friction", &B::friction, bed, "0.15", between(0.0, 2.0),
             "particle-particle friction (source)"),
      choice("bed.contact_model", &B::contact_model, bed, {"linear", "hertz_mindlin"},
             "PFC linear contact (source) or Hertz-Mindlin with E and nu"),
      quantity("bed.youngs_modulus", &B::youngs_modulus_Pa, bed, "Pa", "50 GPa", between(1e6, 2e12),
               "bead Young's modulus, for Hertz-Mindlin (source)"),
      number("bed.poisson_ratio", &B::poisson_ratio, bed, "0.25", Range{0.0, 0.5, true, false},
             "bead Poisson ratio, for Hertz-Mindlin (source)"),
      number("bed.local_damping", &B::local_damping, bed, "0.7", Range{0.0, 1.0, true, false},
             "PFC local non-viscous damping coefficient"),
      number("bed.viscous_damping_ratio", &B::viscous_damping_ratio, bed, "0.0",
             Range{0.0, 1.0, true, false}, "viscous contact damping, fraction of critical"),
      quantity("bed.wall_normal_stiffness", &B::wall_normal_stiffness_N_per_m2, bed, "N/m^2",
               "2.5e8 N/m^2", between(1e3, 1e13),
               "wall normal stiffness (assumed: the particle's)"),
      quantity("bed.wall_shear_stiffness", &B::wall_shear_stiffness_N_per_m2, bed, "N/m^2",
               "1.0e8 N/m^2", between(1e3, 1e13), "wall shear stiffness (assumed: the particle's)"),
      number("bed.chamber_wall_friction", &B::chamber_wall_friction, bed, "0.15", between(0.0, 2.0),
             "bead-chamber wall friction (assumed)"),
      number("bed.sheet_friction", &B::sheet_friction, bed, "0.15", between(0.0, 2.0),
             "bead-sheet friction (assumed)"),
      choice("bed.generation", &B::generation, bed, {"under_compaction", "lattice"},
             "how hgmf run fills the chamber: the source's multi-layer under-compaction "
             "(Jiang et al. 2003) or a lattice settled under gravity (quicker, looser)"),
      number("bed.target_porosity", &B::target_porosity, bed, "0.18", above_below(0.05, 0.6),
             "2D porosity the under-compaction layers aim at (assumed)"),
      integer("bed.layers", &B::n_layers, bed, "6", between(1, 100),
              "layers of the under-compaction bed generation (Jiang et al. 2003)"),
      number("bed.under_compaction", &B::under_compaction, bed, "0.1", Range{0.0, 0.5, true, false},
             "under-compaction of the lowest layer (Jiang et al. 2003)"),
      integer("bed.seed", &B::seed, bed, "1", between(0, 2147483647),
              "random seed: the same seed gives the same bed"),
      quantity("bed.gravity", &B::gravity_m_per_s2, bed, "m/s^2", "9.81 m/s^2", between(0.0, 1e4),
               "gravitational acceleration"),
      choice("bed.slice", &B::slice, bed, {"half", "full"},
             "planar DEM slice of hgmf run: the half section (axis to chamber wall, a "
             "frictionless symmetry wall on the axis) or the full section (wall to wall, twice "
             "the particles; the sheet takes the mean of the two mirror sides)"),
      number("bed.time_step_safety", &B::time_step_safety, bed, "0.35", Range{0.0, 1.0, false},
             "DEM time step over sqrt(m_min / k_max), in the run and in the bed generation; "
             "the critical step of a pair is 1.41 times that (docs/coupling.md)"),
      number("bed.generation_local_damping", &B::generation_local_damping, bed, "0.7",
             Range{0.0, 1.0, true, false},
             "PFC local damping while the bed is generated (quasi-static; apart from "
             "bed.local_damping, which acts in the run; docs/dem.md)"),
      integer("bed.max_particles", &B::max_particles, bed, "5000000", between(1, 1e9),
              "a bed estimated at more particles than this is refused before it is made "
              "(hgmf check prints the estimate and its memory)"),
      choice("bed.geometry", &B::geometry, bed, {"slice", "sector"},
             "the bed of hgmf run, sweep, compress, calibrate and pressure-test: the planar 2D "
             "slice of disks, or a sector of the round cylinder filled with spheres (docs/dem.md, "
             "\"The round bed\"; hgmf run's mirror planes close the 90 deg quadrant only)"),
      quantity("bed.sector_angle", &B::sector_angle_rad, bed, "rad", "90 deg",
               Range{0.0, pi, false, true},
               "angle Theta of the round bed's sector, in (0, 180] deg; with a core its radius "
               "2 d_max / Theta must leave two bead diameters to the chamber wall; mirror "
               "planes need 90 or 180 deg"),
      choice("bed.sector_axis", &B::sector_axis, bed, {"mirror", "core"},
             "how the sector's axis is closed: frictionless mirror planes at phi = 0 and "
             "Theta (90 or 180 deg), or rotational periodic faces with a frictionless core "
             "r = 2 d_max / Theta"),
      number("bed.sphere_target_porosity", &B::sphere_target_porosity, bed, "0.36",
             above_below(0.2, 0.7),
             "volume porosity the sphere bed's layers aim at (assumed: random close packing "
             "of equal spheres, 0.36, Scott & Kilgour 1969)"),
      quantity("bed.sphere_normal_stiffness", &B::sphere_normal_stiffness_N_per_m, bed, "N/m",
               "0 N/m", between(0.0, 1e12),
               "sphere normal stiffness kn of the sector bed, force per overlap [N/m]; not "
               "the slice's N/m^2 and not converted from it: fit it to a compression curve "
               "(hgmf calibrate with bed.geometry = \"sector\"); 0 = not set, which a sector "
               "bed refuses"),
      quantity("bed.sphere_shear_stiffness", &B::sphere_shear_stiffness_N_per_m, bed, "N/m",
               "0 N/m", between(0.0, 1e12),
               "sphere shear stiffness ks of the sector bed [N/m], fitted with kn; 0 = not set"),
      quantity("bed.sphere_wall_normal_stiffness", &B::sphere_wall_normal_stiffness_N_per_m, bed,
               "N/m", "0 N/m", between(0.0, 1e12),
               "wall normal stiffness for spheres [N/m]; 0 = the sphere's (assumed, as "
               "bed.wall_normal_stiffness for disks)"),
      quantity("bed.sphere_wall_shear_stiffness", &B::sphere_wall_shear_stiffness_N_per_m, bed,
               "N/m", "0 N/m", between(0.0, 1e12),
               "wall shear stiffness for spheres [N/m]; 0 = the sphere's (assumed)"),

      // --- process: docs/README.md and docs/coupling.md ---
      quantity("process.temperature", &P::temperature_C, process, "degC", "250 degC",
               between(20.0, 400.0), "forming temperature, isothermal (source: 200, 250, 300)"),
      quantity("process.punch_speed", &P::press_punch_speed_m_per_s, process, "m/s", "1 mm/s",
               between(1e-6, 1.0),
               "the press's punch speed, sets the physical strain rate (assumed)"),
      quantity("process.simulated_punch_speed", &P::simulated_punch_speed_m_per_s, process, "m/s",
               "1 m/s", between(1e-6, 10.0),
               "punch speed in the simulation (faster than the press, bed kept quasi-static)"),
      quantity("process.target_forming_height", &P::target_forming_height_m, process, "m", "45 mm",
               between(1e-5, 2.0), "stop when the part's lowest point is this deep"),
      quantity("process.max_stroke", &P::max_stroke_m, process, "m", "55 mm", between(1e-5, 2.0),
               "stop at this punch stroke"),
      quantity("process.max_punch_force", &P::max_punch_force_N, process, "N", "2000 kN",
               between(1.0, 1e9), "stop at this punch force (whole axisymmetric part)"),
      boolean("process.stop_at_fracture", &P::stop_at_fracture, process, "true",
              "stop when the first element crosses the FLC"),
      boolean("process.stop_at_draw_out", &P::stop_at_draw_out, process, "true",
              "stop when the blank's rim has been drawn in past the blank holder's inner edge "
              "(the chamber wall): the flange has left the holder and the bed is no longer "
              "sealed (docs/forming_limit.md)"),

      // --- bulge: FE only, the sheet under a rising uniform pressure ---
      choice("bulge.setup", &U::setup, bulge, {"clamped", "tooling"},
             "clamped at a circle (hydraulic bulge test) or in the conical-part tooling"),
      quantity("bulge.clamp_diameter", &U::clamp_diameter_m, bulge, "m", "80 mm",
               between(5e-3, 2.0),
               "diameter of the clamping circle (clamped setup): the die opening"),
      quantity("bulge.max_pressure", &U::max_pressure_Pa, bulge, "Pa", "20 MPa", between(1e3, 1e10),
               "the pressure ramp ends here (assumed)"),
      quantity("bulge.pressure_rate", &U::pressure_rate_Pa_per_s, bulge, "Pa/s", "0.1 MPa/s",
               between(1.0, 1e12),
               "physical pressure rate, sets the strain rate of the flow law (assumed)"),
      quantity("bulge.element_size", &U::element_size_m, bulge, "m", "0.5 mm", between(1e-5, 0.1),
               "target element length along the radius"),
      number("bulge.ramp_periods", &U::ramp_periods, bulge, "40", Range{1.0, 1e4, true, true},
             "simulated ramp length in periods of the sheet's lowest membrane mode"),
      quantity("bulge.max_pole_height", &U::max_pole_height_m, bulge, "m", "50 mm",
               between(1e-5, 2.0), "stop when the pole has moved this far"),
      number("bulge.min_pole_thickness_ratio", &U::min_pole_thickness_ratio, bulge, "0.5",
             above_below(0.0, 1.0), "stop when the pole has thinned to this fraction (burst)"),
      integer("bulge.output_points", &U::n_output_points, bulge, "200", between(2, 100000),
              "rows of history.csv over the ramp"),

      // --- compression / calibration: the bed's calibration test, docs/dem.md ---
      quantity("compression.cylinder_diameter", &Q::cylinder_diameter_m, compression, "m", "10 mm",
               between(1e-3, 2.0), "inner diameter of the rigid cylinder (assumed)"),
      integer("compression.particles", &Q::n_particles, compression, "1500", between(10, 10000000),
              "particles in the cylinder's 2D slice (assumed)"),
      integer("compression.layers", &Q::n_layers, compression, "5", between(1, 100),
              "layers of the bed generation"),
      quantity("compression.indenter_speed", &Q::indenter_speed_m_per_s, compression, "m/s",
               "0.05 m/s", between(1e-6, 10.0),
               "indenter speed (slow enough to stay quasi-static)"),
      number("compression.max_axial_strain", &Q::max_axial_strain, compression, "0.05",
             above_below(0.0, 0.5), "the test ends at this axial strain"),
      quantity("compression.max_axial_stress", &Q::max_axial_stress_Pa, compression, "Pa", "30 MPa",
               between(1e3, 1e10), "... or at this axial stress"),
      integer("compression.points", &Q::n_points, compression, "50", between(2, 100000),
              "points of the strain-stress curve"),
      quantity("compression.calibration_kn_min", &Q::calibration_normal_stiffness_min_N_per_m2,
               compression, "N/m^2", "2.5e7 N/m^2", between(1e3, 1e13),
               "calibrate: lower end of the kn search (the slice's; a sector searches a decade "
               "either side of bed.sphere_normal_stiffness)"),
      quantity("compression.calibration_kn_max", &Q::calibration_normal_stiffness_max_N_per_m2,
               compression, "N/m^2", "2.5e9 N/m^2", between(1e3, 1e13),
               "calibrate: upper end of the kn search"),
      boolean("compression.calibrate_ks", &Q::calibrate_shear_stiffness, compression, "true",
              "calibrate: fit ks too (else ks/kn stays at the case's ratio)"),
      number("compression.calibration_ks_ratio_min", &Q::calibration_shear_ratio_min, compression,
             "0.1", above_below(0.0, 10.0), "calibrate: lower end of the ks/kn search"),
      number("compression.calibration_ks_ratio_max", &Q::calibration_shear_ratio_max, compression,
             "1.0", above_below(0.0, 10.0), "calibrate: upper end of the ks/kn search"),
      integer("compression.calibration_search_steps", &Q::calibration_search_steps, compression,
              "14", between(2, 200), "calibrate: golden-section steps per search"),
      integer("compression.calibration_rounds", &Q::calibration_rounds, compression, "2",
              between(1, 20), "calibrate: rounds of the kn and ks/kn searches"),

      // --- pressure-transfer test, docs/dem.md ---
      quantity("pressure_test.cylinder_diameter", &R::cylinder_diameter_m, pressure_test, "m",
               "40 mm", between(1e-3, 2.0), "inner diameter of the cylinder (assumed)"),
      integer("pressure_test.particles", &R::n_particles, pressure_test, "28800",
              between(10, 10000000),
              "particles in the cylinder's 2D slice (source: about 28,800); with bed.geometry = "
              "\"sector\", the sector's spheres"),
      integer("pressure_test.layers", &R::n_layers, pressure_test, "10", between(1, 100),
              "layers of the bed generation"),
      quantity_list("pressure_test.loads", &R::loads_Pa, pressure_test, "Pa",
                    "[\"5 MPa\", \"10 MPa\", \"15 MPa\", \"20 MPa\"]", between(1e3, 1e10),
                    "indenter pressures the bed is loaded to, in order (assumed)"),
      integer("pressure_test.radial_sensors", &R::n_radial_sensors, pressure_test, "12",
              between(1, 1000), "wall-pressure sensors at heights along the axis (source: 12)"),
      integer("pressure_test.axial_sensors", &R::n_axial_sensors, pressure_test, "12",
              between(1, 1000), "bottom-pressure sensors at radii from the axis (source: 12)"),
      quantity("pressure_test.servo_max_speed", &R::servo_max_speed_m_per_s, pressure_test, "m/s",
               "0.05 m/s", between(1e-6, 10.0), "speed limit of the indenter's servo"),

      // --- coupling: docs/coupling.md ---
      choice("coupling.scheme", &C::scheme, coupling, {"concurrent", "staggered"},
             "concurrent (one time loop) or staggered (the source's scheme)"),
      quantity("coupling.stroke_increment", &C::stroke_increment_m, coupling, "m", "0.5 mm",
               between(1e-6, 0.1), "punch increment dS of the staggered scheme"),
      number("coupling.settle_ratio", &C::settle_ratio, coupling, "1e-3", above_below(0.0, 1.0),
             "the bed is settled when mean unbalanced force / mean contact force is below this"),
      integer("coupling.max_settle_steps", &C::max_settle_steps, coupling, "20000", between(1, 1e9),
              "staggered scheme: DEM steps per increment at most, settled or not"),
      number("coupling.fe_equilibrium_tolerance", &C::fe_equilibrium_tolerance, coupling, "1e-3",
             above_below(0.0, 1.0), "staggered scheme: FE residual over load for equilibrium"),
      integer("coupling.max_fe_steps", &C::max_fe_steps, coupling, "200000", between(1, 1e9),
              "staggered scheme: FE relaxation steps per increment at most"),
      quantity("coupling.record_interval", &C::record_interval_m, coupling, "m", "0.25 mm",
               between(1e-6, 0.1),
               "concurrent scheme: a history row (and the stop checks) every this "
               "much stroke"),
      quantity("coupling.stage_interval", &C::stage_interval_m, coupling, "m", "5 mm",
               between(1e-6, 2.0),
               "a saved stage (sheet.csv, pressure.csv, contacts) every this much stroke"),
      quantity("coupling.checkpoint_interval", &C::checkpoint_interval_s, coupling, "s", "60 s",
               between(1e-3, 1e7),
               "wall-clock time between checkpoints (for --resume); a short one checkpoints at "
               "every record point, at the cost of writing the whole state each time"),
      number("coupling.sheet_damping", &C::sheet_damping_fraction, coupling, "0.1",
             between(0.0, 2.0),
             "concurrent scheme: mass-proportional sheet damping over its lowest membrane "
             "frequency"),

      // --- output: what hgmf run writes besides its tables (the stages themselves come
      // every coupling.stage_interval of stroke) ---
      boolean("output.vtk", &O::vtk, output, "true",
              "hgmf run: write the ParaView series (particles, contacts, sheet, tools)"),
      integer("output.vtk_every_stage", &O::vtk_every_stage, output, "1", between(1, 1e6),
              "hgmf run: ParaView files of stage 0 (the settled bed) and of every this many "
              "saved stages (stages N, 2N, ...)"),
      boolean("output.contacts", &O::contacts, output, "true",
              "hgmf run: write contacts_stage<N>.csv and particles_stage<N>.csv per saved stage "
              "(the force-chain plots) and the contacts' ParaView series"),
      number("output.pressure_window_beads", &O::pressure_window_beads, output, "5",
             between(0.0, 1000.0),
             "window of the averaged bead pressure of pressure.csv along the generatrix, in "
             "mean simulated bead diameters (0: no averaging)"),
      number("output.flc_safety_margin", &O::flc_safety_margin, output, "0.1", between(0.0, 0.9),
             "safety band drawn under the FLC in the forming limit diagrams, as a fraction of "
             "the limit major strain"),
  };
}

}  // namespace

const std::vector<KeyDeclaration>& case_schema() {
  static const std::vector<KeyDeclaration> schema = declare_all();
  return schema;
}

const KeyDeclaration* find_key(const std::string_view key) {
  const auto& schema = case_schema();
  const auto found = std::find_if(schema.begin(), schema.end(),
                                  [key](const KeyDeclaration& d) { return d.key == key; });
  return found == schema.end() ? nullptr : &*found;
}

std::string describe_expected(const KeyDeclaration& declaration) {
  switch (declaration.kind) {
    case KeyKind::quantity:
      return fmt::format("a quantity in {} such as {}, {}", declaration.unit,
                         declaration.default_toml, declaration.range.describe(declaration.unit));
    case KeyKind::number:
      return fmt::format("a plain number {}", declaration.range.describe(""));
    case KeyKind::integer:
      return fmt::format("an integer {}", declaration.range.describe(""));
    case KeyKind::boolean:
      return "true or false";
    case KeyKind::choice:
      return fmt::format("one of \"{}\"", fmt::join(declaration.choices, "\", \""));
    case KeyKind::path:
      return "a file name (a string)";
    case KeyKind::quantity_list:
      return fmt::format("an array of quantities in {}, each {}", declaration.unit,
                         declaration.range.describe(declaration.unit));
    case KeyKind::number_list:
      return fmt::format("an array of plain numbers, each {}", declaration.range.describe(""));
  }
  return {};
}

}  // namespace hgmf::io
