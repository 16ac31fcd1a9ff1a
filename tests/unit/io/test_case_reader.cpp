#include "io/case_reader.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/errors.hpp"
#include "io/case_schema.hpp"
#include "io/case_writer.hpp"

namespace hgmf::io {
namespace {

class CaseFile : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& text) {
    const auto path = std::filesystem::temp_directory_path() /
                      ("hgmf_test_" + std::to_string(::getpid()) + "_" +
                       ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".toml");
    std::ofstream(path, std::ios::binary) << text;
    files_.push_back(path);
    return path;
  }
  void TearDown() override {
    for (const auto& file : files_) std::filesystem::remove(file);
  }

  /// The InputError that loading `text` throws.
  InputError error_for(const std::string& text) {
    const auto path = write(text);
    try {
      (void)load_case(path, {});
    } catch (const InputError& error) {
      return error;
    }
    ADD_FAILURE() << "no InputError for:\n" << text;
    return InputError("none");
  }

 private:
  std::vector<std::filesystem::path> files_;
};

TEST_F(CaseFile, DefaultsMatchTheSpec) {
  const CaseSpec spec = default_case();
  EXPECT_DOUBLE_EQ(spec.sheet.thickness_m, 1.0e-3);
  EXPECT_DOUBLE_EQ(spec.sheet.blank_diameter_m, 125e-3);
  EXPECT_DOUBLE_EQ(spec.tools.die_opening_diameter_m, 80e-3);
  EXPECT_DOUBLE_EQ(spec.tools.holder_gap_ratio, 1.15);
  EXPECT_DOUBLE_EQ(spec.process.temperature_C, 250.0);
  EXPECT_DOUBLE_EQ(spec.bed.normal_stiffness_N_per_m2, 2.5e8);
  EXPECT_EQ(spec.sheet.n_thickness_points, 7);
  EXPECT_EQ(spec.bed.real_diameters_m.size(), 3u);
  EXPECT_EQ(spec.coupling.scheme, "concurrent");
}

TEST_F(CaseFile, ValuesWithUnitsAreReadInSI) {
  const auto path = write(
      "[sheet]\nthickness = \"1.2 mm\"\nblank_diameter = \"13 cm\"\n"
      "[process]\ntemperature = \"573.15 K\"\n"
      "[bed]\nnumber_ratio = [1, 1, 2]\nparticle_diameters = [\"0.1 mm\", \"0.2 mm\", \"0.3 "
      "mm\"]\n");
  const LoadedCase loaded = load_case(path, {});
  EXPECT_DOUBLE_EQ(loaded.spec.sheet.thickness_m, 1.2e-3);
  EXPECT_DOUBLE_EQ(loaded.spec.sheet.blank_diameter_m, 0.13);
  EXPECT_NEAR(loaded.spec.process.temperature_C, 300.0, 1e-12);
  EXPECT_EQ(loaded.spec.bed.number_ratio, (std::vector<double>{1, 1, 2}));
  EXPECT_EQ(loaded.origins.at("sheet.thickness").line, 2);
}

TEST_F(CaseFile, OverridesGoThroughTheSameChecks) {
  LoadedCase loaded = load_case(
      std::nullopt, {"process.temperature=200 degC", "flc.imperfection=0.98", "bed.slice=full",
                     "bed.number_ratio=1,2,2", "coupling.scheme=\"staggered\""});
  EXPECT_DOUBLE_EQ(loaded.spec.process.temperature_C, 200.0);
  EXPECT_DOUBLE_EQ(loaded.spec.flc.imperfection, 0.98);
  EXPECT_EQ(loaded.spec.bed.slice, "full");
  EXPECT_EQ(loaded.spec.coupling.scheme, "staggered");
  EXPECT_THROW(apply_override(loaded, "process.temperature=200"), InputError);
  EXPECT_THROW(apply_override(loaded, "process.temprature=200 degC"), InputError);
  EXPECT_THROW(apply_override(loaded, "flc.imperfection=1.5"), InputError);
  EXPECT_THROW(apply_override(loaded, "sheet.elements=many"), InputError);
  EXPECT_THROW(apply_override(loaded, "no-equals-sign"), InputError);
}

TEST_F(CaseFile, UnknownKeyIsNamedWithItsLineAndASuggestion) {
  const InputError error = error_for("[sheet]\nthickness = \"1 mm\"\nthicknes = \"1 mm\"\n");
  EXPECT_EQ(error.key(), "sheet.thicknes");
  EXPECT_EQ(error.line(), 3);
  EXPECT_NE(error.detail().find("did you mean 'sheet.thickness'"), std::string::npos);
  EXPECT_EQ(error_for("[sheets]\nthickness = \"1 mm\"\n").key(), "sheets");
}

TEST_F(CaseFile, MisspeltSectionGetsTheNearestSection) {
  const InputError section = error_for("[shet]\nthickness = \"1 mm\"\n");
  EXPECT_EQ(section.key(), "shet");
  EXPECT_EQ(section.line(), 1);
  EXPECT_NE(section.detail().find("did you mean '[sheet]'"), std::string::npos);
  EXPECT_NE(error_for("[process]\ntemperature = \"250 degC\"\n[xyzzy]\na = 1\n")
                .detail()
                .find("unknown section [xyzzy] ("),
            std::string::npos);
}

TEST_F(CaseFile, UnitsWithoutASpaceAreRead) {
  const auto path = write("[sheet]\nthickness = \"1.2mm\"\n[process]\ntemperature = \"250degC\"\n");
  LoadedCase loaded = load_case(path, {"sheet.blank_diameter=0.13m"});
  EXPECT_DOUBLE_EQ(loaded.spec.sheet.thickness_m, 1.2e-3);
  EXPECT_DOUBLE_EQ(loaded.spec.process.temperature_C, 250.0);
  EXPECT_DOUBLE_EQ(loaded.spec.sheet.blank_diameter_m, 0.13);
  apply_override(loaded, "sheet.thickness=0.5e-3m");
  EXPECT_DOUBLE_EQ(loaded.spec.sheet.thickness_m, 0.5e-3);
}

TEST_F(CaseFile, WrongUnitMessageSaysEachThingOnce) {
  const std::string detail = error_for("[sheet]\nthickness = \"1 kg\"\n").detail();
  const auto count = [&](const std::string& part) {
    std::size_t n = 0;
    for (auto at = detail.find(part); at != std::string::npos; at = detail.find(part, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("expected"), 1u) << detail;
  EXPECT_EQ(count("1 kg"), 1u) << detail;
  EXPECT_EQ(count("wrong unit"), 1u) << detail;
}

TEST_F(CaseFile, MissingUnitWrongUnitAndRange) {
  InputError missing = error_for("[sheet]\nthickness = 1.0\n");
  EXPECT_EQ(missing.key(), "sheet.thickness");
  EXPECT_EQ(missing.line(), 2);
  EXPECT_NE(missing.detail().find("no unit"), std::string::npos);

  InputError wrong = error_for("[sheet]\n\nthickness = \"1 s\"\n");
  EXPECT_EQ(wrong.line(), 3);
  EXPECT_NE(wrong.detail().find("wrong unit"), std::string::npos);

  InputError negative = error_for("[sheet]\nthickness = \"-1 mm\"\n");
  EXPECT_NE(negative.detail().find("out of range"), std::string::npos);

  InputError string_for_number = error_for("[flc]\nimperfection = \"high\"\n");
  EXPECT_EQ(string_for_number.key(), "flc.imperfection");

  InputError not_integer = error_for("[sheet]\nelements = 2.5\n");
  EXPECT_EQ(not_integer.key(), "sheet.elements");

  InputError bad_choice = error_for("[coupling]\nscheme = \"magic\"\n");
  EXPECT_NE(bad_choice.detail().find("one of"), std::string::npos);
}

TEST_F(CaseFile, MalformedTruncatedAndBinaryFiles) {
  EXPECT_GT(error_for("[sheet\nthickness = \"1 mm\"\n").line(), 0);
  EXPECT_GT(error_for("[sheet]\nthickness = \"1 mm\n").line(), 0);
  const InputError binary =
      error_for(std::string("\x7f"
                            "ELF\0\0\x01\x02",
                            8));
  EXPECT_NE(binary.detail().find("binary"), std::string::npos);
  const InputError invalid_utf8 = error_for("[sheet]\nthickness = \"1 \xff\xfe mm\"\n");
  EXPECT_GT(invalid_utf8.line(), 0);
}

TEST_F(CaseFile, CombinationsOfKeysAreChecked) {
  EXPECT_EQ(error_for("[sheet]\nthickness_points = 6\n").key(), "sheet.thickness_points");
  EXPECT_EQ(error_for("[sheet]\nblank_diameter = \"70 mm\"\n").key(), "sheet.blank_diameter");
  EXPECT_EQ(error_for("[tools]\nholder_gap_ratio = 0.9\n").key(), "tools.holder_gap_ratio");
  EXPECT_EQ(error_for("[bed]\nnumber_ratio = [1, 2]\n").key(), "bed.number_ratio");
  EXPECT_EQ(error_for("[sheet]\nflow_model = \"table\"\n").key(), "sheet.flow_table");
}

TEST_F(CaseFile, ASectionThatIsNotATableSaysSo) {
  const InputError array = error_for("[[sheet]]\nthickness = \"1 mm\"\n");
  EXPECT_EQ(array.key(), "sheet");
  EXPECT_NE(array.detail().find("expected one table [sheet]"), std::string::npos) << array.what();
  const InputError value = error_for("sheet = 5\n");
  EXPECT_NE(value.detail().find("expected the section [sheet]"), std::string::npos) << value.what();
  const InputError long_key = error_for(std::string(5000, 'x') + " = 1\n");
  EXPECT_NE(long_key.detail().find("unknown key"), std::string::npos);
}

TEST_F(CaseFile, ACheckOfSeveralKeysBlamesTheOneTheUserSet) {
  // The fillet was set, the blank was not: the message points at the --set.  (A 100 mm
  // fillet puts the die face's start at 2 x (40 + 100 cos 15 deg) = 273 mm.)
  try {
    (void)load_case(std::nullopt, {"tools.die_fillet_radius=100 mm"});
    ADD_FAILURE() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), "--set");
    EXPECT_EQ(error.key(), "tools.die_fillet_radius");
    EXPECT_NE(error.detail().find("sheet.blank_diameter"), std::string::npos) << error.what();
  }
  const InputError in_file = error_for("[bed]\nparticle_diameters = [\"0.1 mm\"]\n");
  EXPECT_EQ(in_file.key(), "bed.particle_diameters");
  EXPECT_EQ(in_file.line(), 2);
}

// Values that parse but make no physical sense at the process temperature: refused when
// the case is read, naming a key, instead of a NaN in the FLC or the FE run later.
TEST_F(CaseFile, YoungsModulusExtrapolatedBelowZeroIsAnError) {
  // E(t) is the line through E(20) = 71 GPa and E(300) = 10 GPa: E(400 degC) = -11.8 GPa.
  const InputError error = error_for(
      "[sheet]\nyoungs_modulus_300C = \"10 GPa\"\n[process]\ntemperature = \"400 degC\"\n");
  EXPECT_EQ(error.key(), "sheet.youngs_modulus_300C");
  EXPECT_EQ(error.line(), 2);
  EXPECT_NE(error.detail().find("must be > 0"), std::string::npos) << error.what();
  EXPECT_NO_THROW((void)load_case(std::nullopt, {"sheet.youngs_modulus_300C=10 GPa"}));
}

TEST_F(CaseFile, NonConvexHillIsAnError) {
  // r(250 degC) = -0.001 * 250 - 0.3 = -0.55 <= -0.5.
  const InputError error = error_for(
      "[sheet]\nyield_function = \"hill48\"\nr_slope = \"-0.001 1/degC\"\nr_intercept = -0.3\n");
  EXPECT_EQ(error.key(), "sheet.r_intercept");
  EXPECT_NE(error.detail().find("r > -0.5"), std::string::npos) << error.what();
  // r = 0.075
  EXPECT_NO_THROW(
      (void)load_case(std::nullopt, {"sheet.r_intercept=-0.2", "sheet.yield_function=hill48"}));
}

TEST_F(CaseFile, NonQuadraticYieldNeedsPositiveRAndReachableConstants) {
  // r(250 degC) = 0.0011 * 250 - 0.4 = -0.125: Hill-48 is convex, Hosford's weights are not.
  const InputError hosford = error_for("[sheet]\nr_intercept = -0.4\n");
  EXPECT_EQ(hosford.key(), "sheet.r_intercept");
  EXPECT_NE(hosford.detail().find("r > 0"), std::string::npos) << hosford.what();
  // sigma_b / sigma_0 = 0.5 is below what any uniaxial yield allows at a = 8.
  const InputError yld =
      error_for("[sheet]\nyield_function = \"yld2000\"\nbiaxial_yield_ratio = 0.5\n");
  EXPECT_EQ(yld.key(), "sheet.biaxial_yield_ratio");
  EXPECT_NE(yld.detail().find("Yld2000-2d"), std::string::npos) << yld.what();
  EXPECT_NO_THROW((void)load_case(std::nullopt, {"sheet.yield_function=yld2000"}));
}

TEST_F(CaseFile, FlowLawWithoutInitialYieldIsAnError) {
  // n so close to 1 that eps0 = (A / E)^(1 / (1 - n)) underflows to 0 (the power
  // 1 / (1 - n) is 1e16), with the smallest K the range allows and without: the slope
  // n sigma / eps0 would be NaN.  (K = 1e-300 Pa did the same; the range refuses it now.)
  for (const std::string text :
       {"[sheet]\nhardening_exponent = 0.9999999999999999\nstrength_coefficient = \"1 MPa\"\n",
        "[sheet]\nhardening_exponent = 0.9999999999999999\n"}) {
    const InputError error = error_for(text);
    EXPECT_TRUE(error.key() == "sheet.strength_coefficient" ||
                error.key() == "sheet.hardening_exponent")
        << error.what();
    EXPECT_EQ(error.line(), error.key() == "sheet.hardening_exponent" ? 2 : 3);
    EXPECT_NE(error.detail().find("eps0"), std::string::npos) << error.what();
  }
  EXPECT_NO_THROW((void)load_case(std::nullopt, {"sheet.strength_coefficient=100 MPa"}));
}

TEST_F(CaseFile, SetValuesMustBeValidUtf8) {
  try {
    (void)load_case(std::nullopt, {"flc.table=/tmp/\xff\xfe.csv"});
    ADD_FAILURE() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(error.key(), "flc.table");
    EXPECT_NE(error.detail().find("UTF-8"), std::string::npos);
  }
  EXPECT_NO_THROW((void)load_case(std::nullopt, {"flc.table=/tmp/\xc2\xb5m.csv"}));  // "µm"
}

TEST_F(CaseFile, ResolvedCaseReadsBackToTheSameCase) {
  LoadedCase loaded = load_case(std::nullopt, {"process.temperature=300 degC", "bed.seed=7"});
  const auto path = write(resolved_case_toml(loaded.spec));
  const LoadedCase again = load_case(path, {});
  EXPECT_EQ(resolved_case_toml(again.spec), resolved_case_toml(loaded.spec));
}

TEST_F(CaseFile, EveryDefaultPassesItsOwnChecks) {
  for (const auto& declaration : case_schema()) {
    SCOPED_TRACE(declaration.key);
    EXPECT_FALSE(declaration.help.empty());
    if (declaration.kind == KeyKind::quantity) {
      EXPECT_FALSE(declaration.unit.empty());
    }
  }
  const auto path = write(default_case_toml());
  EXPECT_NO_THROW((void)load_case(path, {}));
}

}  // namespace
}  // namespace hgmf::io
