// The one parameter path (docs/architecture.md): the case schema is the one place defaults
// live, io's builders pass every value, each module's validate() names a field that io
// maps to a key of the schema, and no message names a key that does not exist.
#include <gtest/gtest.h>

#include <optional>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "io/case_reader.hpp"
#include "io/case_schema.hpp"
#include "io/parameter_keys.hpp"

namespace hgmf::io {
namespace {

/// Every enumerator of a field enum (0 .. count - 1) maps to keys, each in the schema.
template <class Field, class KeysOf>
void expect_every_field_maps(const char* name, const KeysOf& keys_of) {
  for (int i = 0; i < static_cast<int>(Field::count); ++i) {
    const std::vector<std::string> keys = keys_of(static_cast<Field>(i));
    EXPECT_FALSE(keys.empty()) << name << " field " << i << " has no key";
    for (const std::string& key : keys)
      EXPECT_NE(find_key(key), nullptr) << name << " field " << i << ": '" << key << "'";
  }
}

TEST(ParameterPath, EveryModuleFieldMapsToKeysOfTheSchema) {
  const auto plain = [](const auto field) { return case_keys(field); };
  expect_every_field_maps<material::SheetMaterialField>("SheetMaterialField", plain);
  expect_every_field_maps<flc::MkField>("MkField", plain);
  expect_every_field_maps<fe::ToolingField>("ToolingField", plain);
  expect_every_field_maps<fe::SheetSolverField>("SheetSolverField", plain);
  expect_every_field_maps<fe::BulgeField>("BulgeField", plain);
  expect_every_field_maps<dem::DemSettingsField>("DemSettingsField", plain);
  expect_every_field_maps<dem::CalibrationField>("CalibrationField", plain);
  expect_every_field_maps<coupling::CoupledField>("CoupledField", plain);
  for (const BedBody body : {BedBody::particle, BedBody::chamber_wall})
    expect_every_field_maps<dem::MaterialField>(
        "MaterialField", [body](const dem::MaterialField field) { return case_keys(field, body); });
  for (const BedScenario scenario :
       {BedScenario::coupled, BedScenario::compression, BedScenario::pressure_test})
    expect_every_field_maps<dem::BedGenerationField>(
        "BedGenerationField",
        [scenario](const dem::BedGenerationField field) { return case_keys(field, scenario); });
}

// The modules' structs carry no physical defaults of their own (they used to, and they
// disagreed: bed.time_step_safety was 0.35 in the schema, 0.2 in BedParameters and
// DemSettings): value-initialised, each physical value is zero or empty.
TEST(ParameterPath, ModuleStructsCarryNoDefaults) {
  const dem::DemSettings dem_settings{};
  EXPECT_EQ(dem_settings.time_step_safety, 0.0);
  EXPECT_EQ(dem_settings.gravity_m_per_s2.y, 0.0);
  EXPECT_EQ(dem_settings.damping.local_damping, 0.0);
  const dem::Material bead{};
  EXPECT_EQ(bead.normal_stiffness_N_per_m2, 0.0);
  EXPECT_EQ(bead.friction, 0.0);
  EXPECT_EQ(bead.density_kg_per_m3, 0.0);
  EXPECT_EQ(dem::WallMaterial{}.normal_stiffness_N_per_m2, 0.0);
  const dem::BedGenerationParams generation{};
  EXPECT_TRUE(generation.real_diameters_m.empty());
  EXPECT_EQ(generation.size_amplification, 0.0);
  EXPECT_EQ(generation.time_step_safety, 0.0);
  EXPECT_EQ(generation.local_damping, 0.0);
  EXPECT_EQ(generation.target_porosity, 0.0);
  const coupling::BedParameters bed{};
  EXPECT_EQ(bed.height_m, 0.0);
  EXPECT_EQ(bed.dem.time_step_safety, 0.0);
  EXPECT_EQ(bed.max_particles, 0U);
  EXPECT_EQ(coupling::CouplingParameters{}.stroke_increment_m, 0.0);
  EXPECT_EQ(coupling::ProcessParameters{}.temperature_C, 0.0);
  EXPECT_EQ(coupling::StopLimits{}.target_forming_height_m, 0.0);
  const material::SheetMaterial sheet{};
  EXPECT_EQ(sheet.youngs_modulus_20C_Pa, 0.0);
  EXPECT_EQ(sheet.r_intercept, 0.0);
  EXPECT_EQ(material::PowerFlowLaw{}.strength_coefficient_Pa, 0.0);
  const fe::ConicalToolingParameters tooling{};
  EXPECT_EQ(tooling.die_opening_diameter_m, 0.0);
  EXPECT_EQ(tooling.friction_coefficient, 0.0);
  EXPECT_EQ(fe::SheetSolverSettings{}.initial_thickness_m, 0.0);
  EXPECT_EQ(fe::SheetSolverSettings{}.temperature_C, 0.0);
  EXPECT_EQ(fe::BulgeParameters{}.max_pressure_Pa, 0.0);
  EXPECT_EQ(flc::MkOptions{}.imperfection_f0, 0.0);
  EXPECT_TRUE(flc::MkOptions{}.path_ratios.empty());
  EXPECT_EQ(dem::ConfinedCompressionParams{}.indenter_speed_m_per_s, 0.0);
  EXPECT_TRUE(dem::PressureTransferParams{}.loads_Pa.empty());
}

double schema_default(const std::string& key) {
  return std::get<double>(find_key(key)->read(default_case()));
}

// One value, one source: the time-step safety and the damping of the default case reach
// the run, the bed generation and the DEM scenarios alike.
TEST(ParameterPath, DefaultsReachEveryStructFromTheSchema) {
  const ResolvedCase resolved = load_case(std::nullopt, {}).resolved;
  const double safety = schema_default("bed.time_step_safety");
  EXPECT_EQ(safety, 0.35);
  EXPECT_EQ(resolved.coupled.bed.dem.time_step_safety, safety);
  EXPECT_EQ(resolved.coupled.bed.bed_generation.time_step_safety, safety);
  EXPECT_EQ(resolved.compression.box.dem.time_step_safety, safety);
  EXPECT_EQ(resolved.compression.box.bed.time_step_safety, safety);
  EXPECT_EQ(resolved.pressure_test.box.bed.time_step_safety, safety);
  EXPECT_EQ(resolved.coupled.bed.dem.damping.local_damping, schema_default("bed.local_damping"));
  EXPECT_EQ(resolved.coupled.bed.bed_generation.local_damping,
            schema_default("bed.generation_local_damping"));
  EXPECT_EQ(resolved.coupled.bed.dem.gravity_m_per_s2.y, -schema_default("bed.gravity"));
  EXPECT_EQ(resolved.coupled.tooling.cone_half_angle_rad, schema_default("tools.cone_half_angle"));
}

// The bed generation used to ignore the case's time-step safety and damping (its own 0.35
// and 0.7 whatever the case said); now it takes bed.time_step_safety and
// bed.generation_local_damping in every scenario, and bed.local_damping stays the run's.
TEST(ParameterPath, BedGenerationTakesTheCasesValues) {
  const ResolvedCase resolved =
      load_case(std::nullopt, {"bed.time_step_safety=0.25", "bed.generation_local_damping=0.5",
                               "bed.local_damping=0.1"})
          .resolved;
  for (const dem::BedGenerationParams* generation :
       {&resolved.coupled.bed.bed_generation, &resolved.compression.box.bed,
        &resolved.pressure_test.box.bed, &resolved.calibration.compression.box.bed}) {
    EXPECT_EQ(generation->time_step_safety, 0.25);
    EXPECT_EQ(generation->local_damping, 0.5);
  }
  EXPECT_EQ(resolved.coupled.bed.dem.time_step_safety, 0.25);
  EXPECT_EQ(resolved.coupled.bed.dem.damping.local_damping, 0.1);
  EXPECT_EQ(resolved.calibration.compression.box.dem.time_step_safety, 0.25);
}

// Every message of a failed check names keys of the schema only (the FE module used to
// name tooling.holder_gap and solver.*), and the key it blames is the one the user set.
TEST(ParameterPath, MessagesNameOnlyKeysThatExist) {
  std::set<std::string> sections;
  for (const auto& declaration : case_schema())
    sections.insert(declaration.key.substr(0, declaration.key.find('.')));
  const std::regex dotted(R"(\b([a-z_]+)\.([a-z_0-9]+)\b)");
  const std::vector<std::vector<std::string>> bad_cases{
      {"tools.holder_gap_ratio=1.5"},
      {"bed.size_amplification=1.2"},
      {"sheet.blank_diameter=70 mm"},
      {"tools.chamber_diameter=130 mm"},
      {"tools.chamber_diameter=70 mm"},
      {"tools.cone_depth=2 mm"},
      {"tools.cone_half_angle=89 deg"},
      {"process.target_forming_height=80 mm"},
      {"process.simulated_punch_speed=0.5 mm/s"},
      {"bed.height=1 mm"},
      {"bed.max_particles=100"},
      {"compression.particles=6000000"},
      {"pressure_test.particles=6000000"},
      {"compression.calibration_kn_min=3e9 N/m^2"},
      {"compression.calibration_ks_ratio_min=2"},
      {"sheet.thickness_points=6"},
      {"sheet.youngs_modulus_300C=10 GPa", "process.temperature=400 degC"},
      {"sheet.r_intercept=-0.9"},
      {"sheet.hardening_exponent=0.9999999999999999"},
      {"flc.path_ratio_min=1"},
  };
  for (const auto& overrides : bad_cases) {
    const std::string label = overrides.front();
    try {
      (void)load_case(std::nullopt, overrides);
      ADD_FAILURE() << label << ": accepted";
    } catch (const InputError& error) {
      EXPECT_NE(find_key(error.key()), nullptr) << label << ": " << error.what();
      // The key blamed is one the user set.
      bool set_by_user = false;
      for (const auto& assignment : overrides)
        set_by_user |= assignment.substr(0, assignment.find('=')) == error.key();
      EXPECT_TRUE(set_by_user) << label << ": " << error.what();
      const std::string text = error.what();
      for (auto match = std::sregex_iterator(text.begin(), text.end(), dotted);
           match != std::sregex_iterator(); ++match) {
        if (sections.count((*match)[1].str()) == 0) continue;  // "0.05", "run.log", ...
        EXPECT_NE(find_key(match->str()), nullptr) << label << ": " << error.what();
      }
    }
  }
}

// A module's check over several keys is reported at the file and line of the value the user
// wrote (it used to carry no location, and named tools.holder_gap_ratio for a case that
// set only the particle size).
TEST(ParameterPath, ModuleChecksPointAtTheUsersLine) {
  try {
    (void)load_case_text("[sheet]\nelements = 50\n\n[bed]\nsize_amplification = 1.2\n",
                         "small_beads.toml", {});
    ADD_FAILURE() << "accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), "small_beads.toml");
    EXPECT_EQ(error.line(), 5);
    EXPECT_EQ(error.key(), "bed.size_amplification");
    EXPECT_NE(error.detail().find("under the holder"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace hgmf::io
