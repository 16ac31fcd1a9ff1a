#pragma once
// The case keys behind the modules' parameter fields.  A module's validate() names the field
// at fault (ParameterError<Field>, core/errors.hpp); io turns it into the user's keys, and
// with_case_keys() into an InputError at the file and line of the value the user wrote
// (LoadedCase::origins).  Every field maps to keys of the schema (tests/unit/io).
#include <algorithm>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "coupling/process_model.hpp"
#include "dem/bed_generation.hpp"
#include "dem/dem_system.hpp"
#include "dem/material.hpp"
#include "dem/scenarios/calibration.hpp"
#include "fe/conical_tooling.hpp"
#include "fe/scenarios/bulge.hpp"
#include "fe/sheet_solver.hpp"
#include "flc/marciniak_kuczynski.hpp"
#include "io/case_reader.hpp"
#include "material/parameter_fields.hpp"

namespace hgmf::io {

/// Which scenario a bed generation serves: its count, container and layers come from
/// different keys.
enum class BedScenario { coupled, compression, pressure_test };

/// Which body a dem::Material / WallMaterial describes.
enum class BedBody { particle, chamber_wall };

[[nodiscard]] std::vector<std::string> case_keys(material::SheetMaterialField field);
[[nodiscard]] std::vector<std::string> case_keys(flc::MkField field);
[[nodiscard]] std::vector<std::string> case_keys(fe::ToolingField field);
[[nodiscard]] std::vector<std::string> case_keys(fe::SheetSolverField field);
[[nodiscard]] std::vector<std::string> case_keys(fe::BulgeField field);
[[nodiscard]] std::vector<std::string> case_keys(dem::MaterialField field, BedBody body);
[[nodiscard]] std::vector<std::string> case_keys(dem::DemSettingsField field);
[[nodiscard]] std::vector<std::string> case_keys(dem::BedGenerationField field,
                                                 BedScenario scenario);
[[nodiscard]] std::vector<std::string> case_keys(dem::CalibrationField field);
[[nodiscard]] std::vector<std::string> case_keys(coupling::CoupledField field);

/// Runs `check` (a module's validate()); a ParameterError<Field> it throws becomes an
/// InputError naming the first key the user set among the fields' keys (keys_of maps a
/// field to its keys), at that value's file and line, with the other keys in the message
/// (fail_at).
template <class Field, class Check, class KeysOf>
void with_case_keys(const LoadedCase& loaded, const Check& check, const KeysOf& keys_of) {
  try {
    check();
  } catch (const ParameterError<Field>& error) {
    std::vector<std::string> keys;
    for (const Field field : error.fields())
      for (std::string& key : keys_of(field))
        if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(std::move(key));
    fail_at(loaded, keys, error.detail());
  }
}

/// with_case_keys for the fields with one mapping (case_keys(field)).
template <class Field, class Check>
void with_case_keys(const LoadedCase& loaded, const Check& check) {
  with_case_keys<Field>(loaded, check, [](const Field field) { return case_keys(field); });
}

}  // namespace hgmf::io
