// Robustness of case reading ("bad input never crashes"): the default case TOML mutated at
// random (bytes and lines deleted, duplicated, flipped, truncated; values replaced by other
// types, huge/tiny/NaN/inf numbers, deep tables, arrays of tables, long strings, invalid
// UTF-8) and random --set strings.  Every outcome must be a case or an hgmf::InputError
// whose message names the file; never another exception, a crash (run under ASan/UBSan
// too) or a non-finite value in the case; and a case that loads must give a usable
// material at its process temperature.  Seeded std::mt19937; a minimum number of
// trials, then more within the time budget (HGMF_FUZZ_SECONDS, fuzz_budget.hpp).
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <random>
#include <span>
#include <string>
#include <typeinfo>
#include <variant>
#include <vector>

#include "core/errors.hpp"
#include "flc/marciniak_kuczynski.hpp"
#include "fuzz_budget.hpp"
#include "io/case_reader.hpp"
#include "io/case_schema.hpp"
#include "io/case_writer.hpp"
#include "io/flc_from_case.hpp"
#include "io/sheet_from_case.hpp"

namespace hgmf::io {
namespace {

std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("hgmf_fuzz_" + std::to_string(::getpid()) + "_" + name + ".toml");
}

/// Every numeric value of the case is finite.
void expect_finite_case(const CaseSpec& spec, const std::string& context) {
  for (const auto& declaration : case_schema()) {
    const Value value = declaration.read(spec);
    if (const auto* number = std::get_if<double>(&value)) {
      EXPECT_TRUE(std::isfinite(*number)) << declaration.key << " = " << *number << context;
    } else if (const auto* list = std::get_if<std::vector<double>>(&value)) {
      for (const double element : *list)
        EXPECT_TRUE(std::isfinite(element)) << declaration.key << context;
    }
  }
}

/// A loaded case has built its material and M-K options (resolve_case), and the material
/// is usable at the process temperature (material::validate's job).
void expect_usable(const LoadedCase& loaded, const std::string& context) {
  expect_finite_case(loaded.spec, context);
  const material::SheetMaterial& material = loaded.resolved.sheet_material;
  const double temperature = loaded.spec.process.temperature_C;
  EXPECT_NO_THROW(material::validate(material, std::span<const double>(&temperature, 1)))
      << context;
  const double eps0 = material.flow.initial_yield_strain(
      loaded.spec.flc.strain_rate_per_s, temperature, material.youngs_modulus_Pa(temperature));
  if (material.flow.kind() == material::FlowCurve::Kind::power_law) {
    EXPECT_TRUE(eps0 > 0.0 && std::isfinite(eps0)) << "eps0 = " << eps0 << context;
  }
  EXPECT_NO_THROW(flc::validate(loaded.resolved.mk_options)) << context;
}

enum class Outcome { loaded, input_error, other };

/// Loads `text` as a case file (through a real file when `through_file`, else from memory:
/// the same parser, without the slow temporary file); classifies the outcome and checks
/// its invariants.
Outcome load_text(const std::filesystem::path& path, const std::string& text,
                  const bool through_file) {
  if (through_file) {
    std::ofstream stream(path, std::ios::binary | std::ios::trunc);
    stream << text;
  }
  const std::string context = "\n--- case ---\n" + text.substr(0, 2000);
  try {
    const LoadedCase loaded = through_file ? load_case(path, {}) : load_case_text(text, path, {});
    expect_usable(loaded, context);
    return Outcome::loaded;
  } catch (const InputError& error) {
    EXPECT_FALSE(error.detail().empty()) << context;
    // The message names where the problem is: the file, --set or the default case.
    EXPECT_FALSE(error.file().empty()) << error.what() << context;
    return Outcome::input_error;
  } catch (const std::exception& error) {
    ADD_FAILURE() << typeid(error).name() << ": " << error.what() << context;
    return Outcome::other;
  }
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    const auto end = text.find('\n', start);
    lines.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return lines;
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& line : lines) text += line + "\n";
  return text;
}

/// Values of every type, including the nasty ones.
const std::vector<std::string>& replacement_values() {
  static const std::vector<std::string> values{
      "1e400",
      "-1e400",
      "nan",
      "+inf",
      "-inf",
      "-0",
      "-0.0",
      "0",
      "1e-400",
      "9223372036854775807",
      "-9223372036854775808",
      "99999999999999999999",
      "0x7fffffff",
      "true",
      "1979-05-27T07:32:00Z",
      "[]",
      "[1, 2, 3]",
      "[\"1 mm\", 2]",
      "[[1], [2]]",
      "{}",
      "{ a = 1 }",
      "\"\"",
      "\"1e400 mm\"",
      "\"1e308 GPa\"",
      "\"nan mm\"",
      "\"inf degC\"",
      "\"-0 mm\"",
      "\"-0\"",
      "\"1e-320 mm\"",
      "\"1e-300 Pa\"",
      "\"1e-30 Pa\"",
      "\"1e30 Pa\"",
      "\"0 Pa\"",
      "\"-1 GPa\"",
      "\"5 m^256\"",
      "\"5 ((((m))))\"",
      "\"250 K\"",
      "\"-273.15 degC\"",
      "\"1 mm\"",
      "\"15 deg\"",
      "\"1e-300 rad\"",
      "\"1e-9 deg\"",
      "\"89.9999 deg\"",
      "\"0.0000001\"",
      "\"\xff\xfe\"",
      "\"\xc3\x28 mm\"",
      "'literal 1 mm'",
      "\"\"\"multi\nline\"\"\"",
      "1e-300",
      "1e300",
      "0.9999999999999999",
      "1.0000000000000002",
      "-1e-300",
      "2",
      "3",
      "1000000",
  };
  return values;
}

std::string long_string(std::mt19937& random) {
  std::uniform_int_distribution<int> length(1000, 100000);
  return "\"" + std::string(static_cast<std::size_t>(length(random)), 'm') + "\"";
}

std::string deep_nesting(std::mt19937& random) {
  std::uniform_int_distribution<int> depth(10, 2000);
  const auto n = static_cast<std::size_t>(depth(random));
  if (random() % 2 == 0) return std::string(n, '[') + "1" + std::string(n, ']');
  std::string text;
  for (std::size_t i = 0; i < n; ++i) text += "{ a = ";
  text += "1";
  for (std::size_t i = 0; i < n; ++i) text += " }";
  return text;
}

/// One random mutation of the case text.
std::string mutate(const std::string& base, std::mt19937& random) {
  std::string text = base;
  std::uniform_int_distribution<int> kind(0, 13);
  const auto position = [&](const std::size_t size) {
    return std::uniform_int_distribution<std::size_t>(0, size == 0 ? 0 : size - 1)(random);
  };
  switch (kind(random)) {
    case 0:  // delete a byte
      if (!text.empty()) text.erase(position(text.size()), 1);
      break;
    case 1:  // duplicate a byte
      if (!text.empty()) {
        const auto at = position(text.size());
        text.insert(at, 1, text[at]);
      }
      break;
    case 2:  // flip a bit
      if (!text.empty()) text[position(text.size())] ^= static_cast<char>(1 << (random() % 8));
      break;
    case 3:  // truncate
      text.resize(position(text.size()));
      break;
    case 4:  // insert a random byte (invalid UTF-8 included)
      text.insert(position(text.size() + 1), 1, static_cast<char>(random() % 256));
      break;
    case 5:
    case 6:
    case 7:
    case 8: {  // replace a value by another type or a nasty number
      std::vector<std::string> lines = split_lines(text);
      if (lines.empty()) break;  // (found by a longer fuzzing run: a truncated text)
      const auto i = position(lines.size());
      const auto equals = lines[i].find(" = ");
      if (equals == std::string::npos) break;
      const auto& values = replacement_values();
      std::string value;
      const auto which = random() % 20;
      if (which == 0)
        value = long_string(random);
      else if (which == 1)
        value = deep_nesting(random);
      else
        value = values[position(values.size())];
      lines[i] = lines[i].substr(0, equals + 3) + value;
      text = join_lines(lines);
      break;
    }
    case 9: {  // delete a line
      std::vector<std::string> lines = split_lines(text);
      if (lines.empty()) break;
      lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(position(lines.size())));
      text = join_lines(lines);
      break;
    }
    case 10: {  // duplicate a line (a key or a table twice)
      std::vector<std::string> lines = split_lines(text);
      if (lines.empty()) break;
      const auto i = position(lines.size());
      lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(position(lines.size())), lines[i]);
      text = join_lines(lines);
      break;
    }
    case 11: {  // a table header turned into an array of tables, or an unknown table
      std::vector<std::string> lines = split_lines(text);
      for (auto& line : lines) {
        if (line.starts_with('[') && random() % 3 == 0) {
          line = random() % 2 == 0 ? "[" + line + "]"
                                   : "[" + line.substr(1, line.size() - 2) + ".extra." + "deep]";
          break;
        }
      }
      text = join_lines(lines);
      break;
    }
    case 12:  // a deep value at the top or inside a section
      text.insert(random() % 2 == 0 ? 0 : text.size(), "x = " + deep_nesting(random) + "\n");
      break;
    case 13: {  // a dotted key into a known section with a wrong type
      const char* keys[] = {"sheet.thickness",  "sheet.elements",           "flc.imperfection",
                            "bed.number_ratio", "process.stop_at_fracture", "sheet.flow_table"};
      const auto& values = replacement_values();
      text = std::string(keys[random() % 6]) + " = " + values[position(values.size())] + "\n";
      break;
    }
  }
  return text;
}

TEST(CaseFuzz, MutatedDefaultCaseIsACaseOrAnInputError) {
  const std::string base = default_case_toml();
  const auto path = temp_path("mutated");
  std::mt19937 random(12345);
  int n_loaded = 0;
  int n_errors = 0;
  for (test::FuzzBudget budget(700); budget.next();) {
    const long trial = budget.trial();
    std::string text = base;
    const int n_mutations = 1 + static_cast<int>(random() % 3);
    for (int m = 0; m < n_mutations; ++m) text = mutate(text, random);
    const Outcome outcome = load_text(path, text, trial % 8 == 0);
    ASSERT_NE(outcome, Outcome::other) << "trial " << trial;
    (outcome == Outcome::loaded ? n_loaded : n_errors) += 1;
  }
  std::filesystem::remove(path);
  // Both outcomes occur, so the mutations neither all break nor all miss the reader.
  EXPECT_GT(n_loaded, 50);
  EXPECT_GT(n_errors, 200);
}

TEST(CaseFuzz, EveryKeyWithEveryNastyValue) {
  // Systematic rather than random: each key of the schema set to each replacement value,
  // in a file and through --set.
  const auto path = temp_path("every");
  for (const auto& declaration : case_schema()) {
    const auto dot = declaration.key.find('.');
    const std::string section = declaration.key.substr(0, dot);
    const std::string name = declaration.key.substr(dot + 1);
    for (const auto& value : replacement_values()) {
      const std::string text = "[" + section + "]\n" + name + " = " + value + "\n";
      ASSERT_NE(load_text(path, text, false), Outcome::other) << text;
      try {
        const LoadedCase loaded = load_case(std::nullopt, {declaration.key + "=" + value});
        expect_usable(loaded, "\n--set " + declaration.key + "=" + value);
      } catch (const InputError& error) {
        EXPECT_EQ(error.file(), "--set") << error.what();
      } catch (const std::exception& error) {
        ADD_FAILURE() << "--set " << declaration.key << "=" << value << ": " << error.what();
      }
    }
  }
  std::filesystem::remove(path);
}

TEST(CaseFuzz, RandomSetStrings) {
  std::mt19937 random(99);
  const auto& schema = case_schema();
  const auto& values = replacement_values();
  const std::vector<std::string> junk{"=", "==", " ", "\"",   "'",  ",", "[", "]",  "{",
                                      "}", "\n", "#", "\xff", "mm", "1", ".", "\\", "\0"};
  for (test::FuzzBudget budget(1500); budget.next();) {
    std::string assignment;
    switch (random() % 4) {
      case 0:  // a real key, a nasty value
        assignment = schema[random() % schema.size()].key + "=" + values[random() % values.size()];
        break;
      case 1:  // a real key, a value made of junk tokens
        assignment = schema[random() % schema.size()].key + "=";
        for (int i = 0; i < 6; ++i) assignment += junk[random() % junk.size()];
        break;
      case 2:  // a key made of junk
        for (int i = 0; i < 5; ++i) assignment += junk[random() % junk.size()];
        break;
      case 3:  // a list key with a comma list of junk
        assignment = "bed.particle_diameters=";
        for (int i = 0; i < 4; ++i)
          assignment += values[random() % values.size()] + (i < 3 ? "," : "");
        break;
    }
    try {
      const LoadedCase loaded = load_case(std::nullopt, {assignment});
      expect_usable(loaded, "\n--set " + assignment);
    } catch (const InputError& error) {
      EXPECT_EQ(error.file(), "--set") << error.what();
    } catch (const std::exception& error) {
      ADD_FAILURE() << "--set " << assignment << ": " << typeid(error).name() << ": "
                    << error.what();
    }
  }
}

TEST(CaseFuzz, ResolvedCaseOfRandomValidValuesReadsBack) {
  // hgmf check prints the resolved case; it must read back to the same case for any
  // accepted value, however large or small.
  std::mt19937 random(4242);
  std::uniform_real_distribution<double> mantissa(1.0, 10.0);
  std::uniform_int_distribution<int> exponent(-30, 30);
  const auto path = temp_path("resolved");
  int n_accepted = 0;
  // Every quantity has physical bounds: about one value in ten lands inside them.
  for (test::FuzzBudget budget(800); budget.next();) {
    const auto& declaration = case_schema()[random() % case_schema().size()];
    if (declaration.kind != KeyKind::number && declaration.kind != KeyKind::quantity) continue;
    const double value =
        (random() % 2 == 0 ? 1 : -1) * mantissa(random) * std::pow(10.0, exponent(random));
    const std::string text = fmt::format("{}", value) +
                             (declaration.kind == KeyKind::quantity ? " " + declaration.unit : "");
    LoadedCase loaded;
    try {
      loaded = load_case(std::nullopt, {declaration.key + "=" + text});
    } catch (const InputError&) {
      continue;
    }
    ++n_accepted;
    const std::string resolved = resolved_case_toml(loaded.spec);
    {
      std::ofstream stream(path, std::ios::binary | std::ios::trunc);
      stream << resolved;
    }
    try {
      const LoadedCase again = load_case(path, {});
      EXPECT_EQ(resolved_case_toml(again.spec), resolved) << declaration.key << "=" << text;
    } catch (const InputError& error) {
      ADD_FAILURE() << declaration.key << "=" << text << ": " << error.what();
    }
  }
  std::filesystem::remove(path);
  EXPECT_GT(n_accepted, 40);
}

// Regressions for what the fuzzing found.

TEST(CaseFuzz, NumbersThatPrintAsLongIntegersReadBack) {
  // r_intercept had no range; 1.2345678901234567e21 was printed as a 22-digit integer that
  // TOML cannot hold (int64), so `hgmf check` output did not read back.  Every number has
  // physical bounds now; the largest plain numbers allowed must still read back.
  LoadedCase loaded = load_case(std::nullopt, {"bed.number_ratio=[999999.9999999999, 2, 1]"});
  const auto path = temp_path("long_integer");
  {
    std::ofstream stream(path, std::ios::binary | std::ios::trunc);
    stream << resolved_case_toml(loaded.spec);
  }
  const LoadedCase again = load_case(path, {});
  EXPECT_EQ(again.spec.bed.number_ratio, loaded.spec.bed.number_ratio);
  std::filesystem::remove(path);
}

TEST(CaseFuzz, PathsWithControlCharactersReadBack) {
  LoadedCase loaded = load_case(std::nullopt, {"flc.table=/tmp/a\tb\x01.csv"});
  const auto path = temp_path("control");
  {
    std::ofstream stream(path, std::ios::binary | std::ios::trunc);
    stream << resolved_case_toml(loaded.spec);
  }
  const LoadedCase again = load_case(path, {});
  EXPECT_EQ(again.spec.flc.table_file, loaded.spec.flc.table_file);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace hgmf::io

namespace hgmf::io {
namespace {

TEST(CaseFuzz, FlcRangesOfTheCaseAgreeWithTheMkChecks) {
  // flc.strain_increment = 0.07 and flc.imperfection = 1 used to pass the case and fail
  // only in the M-K code, under keys without their section; a tiny groove-angle step passed
  // both and overflowed the count of groove angles.  Now the case refuses them itself.
  for (const std::string assignment : {"flc.strain_increment=0.07", "flc.strain_increment=1e-300",
                                       "flc.groove_angle_step=1e-300 rad", "flc.max_strain=1e300",
                                       "flc.localization_ratio=1e300", "flc.imperfection=1"}) {
    try {
      (void)load_case(std::nullopt, {assignment});
      ADD_FAILURE() << assignment << " accepted";
    } catch (const InputError& error) {
      EXPECT_EQ(error.key(), assignment.substr(0, assignment.find('='))) << error.what();
    }
  }
  // Each bound the case accepts, the M-K code accepts too.
  for (const std::string assignment :
       {"flc.strain_increment=1e-5", "flc.strain_increment=0.05", "flc.groove_angle_step=0.1 deg",
        "flc.groove_angle_step=90 deg", "flc.max_strain=10", "flc.localization_ratio=1000",
        "flc.groove_angle_tolerance=0 deg", "flc.max_groove_angle=0 deg",
        "flc.imperfection=0.9999999"}) {
    SCOPED_TRACE(assignment);
    EXPECT_NO_THROW(flc::validate(load_case(std::nullopt, {assignment}).resolved.mk_options));
  }
}

}  // namespace
}  // namespace hgmf::io
