#pragma once
// A case and an input error as JSON, for `hgmf check --json`: what a script or a notebook
// reads instead of the TOML meant for people.
#include <string>

#include "core/errors.hpp"
#include "io/case_reader.hpp"

namespace hgmf::io {

/// {"valid": true, "case": label, "keys": {"sheet.thickness": {"value": 0.001, "unit": "m",
/// "from": "default" | "--set" | "FILE:LINE"}, ...}} in the schema's order, values in SI
/// (temperatures in degC), lists as arrays; then "refusals": [{"commands": "compress /
/// calibrate", "error": {as input_error_json's}}, ...], the commands that refuse the case's
/// sector bed (io::command_refusals; empty where every command takes it).
[[nodiscard]] std::string case_json(const LoadedCase& loaded);

/// {"valid": false, "error": {"file": ..., "line": ..., "key": ..., "message": ...,
/// "text": the one-line message hgmf prints}} (file, line, key null where unknown).
[[nodiscard]] std::string input_error_json(const InputError& error);

}  // namespace hgmf::io
