#include "flc/forming_limit_curve.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <sstream>
#include <string>

#include "core/errors.hpp"

namespace hgmf::flc {
namespace {

FormingLimitCurve v_shaped(const double temperature, const double scale) {
  // Left branch eps1 + eps2 = 0.2 s (rho = -0.5 at (-0.2, 0.4) s), plane strain 0.2 s,
  // right branch rising to (0.3, 0.3) s.
  return FormingLimitCurve(temperature, {{0.3 * scale, 0.3 * scale},
                                         {-0.2 * scale, 0.4 * scale},
                                         {0.0, 0.2 * scale},
                                         {0.1 * scale, 0.22 * scale}});
}

TEST(FormingLimitCurve, MajorLimitInterpolatesAndClamps) {
  const FormingLimitCurve flc = v_shaped(250.0, 1.0);
  EXPECT_DOUBLE_EQ(flc.points().front().minor_strain, -0.2);  // sorted
  EXPECT_NEAR(flc.major_limit(-0.1), 0.3, 1e-15);
  EXPECT_NEAR(flc.major_limit(0.05), 0.21, 1e-15);
  EXPECT_NEAR(flc.major_limit(-0.5), 0.4, 1e-15);
  EXPECT_NEAR(flc.major_limit(0.5), 0.3, 1e-15);
}

TEST(FormingLimitCurve, PathRatioQueryIsTheRayIntersection) {
  const FormingLimitCurve flc = v_shaped(250.0, 1.0);
  EXPECT_NEAR(flc.major_limit_at_path_ratio(0.0), 0.2, 1e-15);
  EXPECT_NEAR(flc.major_limit_at_path_ratio(-0.5), 0.4, 1e-15);
  EXPECT_NEAR(flc.major_limit_at_path_ratio(1.0), 0.3, 1e-15);
  // rho = -1/3 on the left branch eps1 + eps2 = 0.2: eps1 = 0.2 / (1 - 1/3) = 0.3.
  EXPECT_NEAR(flc.major_limit_at_path_ratio(-1.0 / 3.0), 0.3, 1e-14);
  // Every point on the ray's answer lies on the polyline.
  for (const double rho : {-0.45, -0.2, 0.1, 0.4, 0.8}) {
    const double major = flc.major_limit_at_path_ratio(rho);
    EXPECT_NEAR(flc.major_limit(rho * major), major, 1e-14) << rho;
  }
  // Beyond the ends: the end point's major strain (horizontal extension).
  EXPECT_NEAR(flc.major_limit_at_path_ratio(-0.9), 0.4, 1e-15);
}

TEST(FormingLimitCurve, FlcRatioIsOneOnTheCurve) {
  const FormingLimitCurve flc = v_shaped(250.0, 1.0);
  EXPECT_NEAR(flc.flc_ratio(0.3, -0.1), 1.0, 1e-14);
  EXPECT_NEAR(flc.flc_ratio(0.15, -0.05), 0.5, 1e-14);
  EXPECT_NEAR(flc.flc_ratio(0.1, 0.0), 0.5, 1e-14);
  EXPECT_EQ(flc.flc_ratio(-0.01, -0.02), 0.0);
  EXPECT_EQ(flc.flc_ratio(0.0, 0.0), 0.0);
  // A thickening path (major + minor < 0, path ratio below -1) cannot neck: ratio 0, however
  // large the strain; just on the thinning side the curve's left end holds.
  EXPECT_EQ(flc.flc_ratio(0.5, -0.6), 0.0);
  EXPECT_GT(flc.flc_ratio(0.5, -0.45), 1.0);
}

TEST(FormingLimitCurve, FlcRatioOfANanStrainIsNan) {
  // It used to be 0 ("no stretching"), which hid a broken element behind the safest value.
  const FormingLimitCurve flc = v_shaped(250.0, 1.0);
  EXPECT_TRUE(std::isnan(flc.flc_ratio(std::nan(""), 0.0)));
  EXPECT_TRUE(std::isnan(flc.flc_ratio(0.1, std::nan(""))));
  EXPECT_EQ(flc.flc_ratio(-0.01, -0.02), 0.0);
}

TEST(FormingLimitCurve, RejectsUnusableCurves) {
  EXPECT_THROW(FormingLimitCurve(250.0, {}), InputError);
  EXPECT_THROW(FormingLimitCurve(250.0, {{0.0, -0.1}}), InputError);
  EXPECT_THROW(FormingLimitCurve(250.0, {{0.0, 0.2}, {0.0, 0.3}}), InputError);
  // (-0.2, 0.5) then (-0.1, 0.1): the path ratio falls from -0.4 to -1.
  EXPECT_THROW(FormingLimitCurve(250.0, {{-0.2, 0.5}, {-0.1, 0.1}}), InputError);
}

TEST(FormingLimitCurveSet, InterpolatesInTemperatureAlongPathRatios) {
  const FormingLimitCurveSet set({v_shaped(300.0, 2.0), v_shaped(200.0, 1.0)});
  EXPECT_EQ(set.curves().front().temperature_C(), 200.0);
  const FormingLimitCurve mid = set.at_temperature(250.0);
  EXPECT_EQ(mid.temperature_C(), 250.0);
  for (const double rho : {-0.5, -0.2, 0.0, 0.3, 1.0}) {
    EXPECT_NEAR(mid.major_limit_at_path_ratio(rho),
                1.5 * set.curves().front().major_limit_at_path_ratio(rho), 1e-14);
  }
  EXPECT_NEAR(set.at_temperature(100.0).major_limit(0.0), 0.2, 1e-15);
  EXPECT_NEAR(set.at_temperature(400.0).major_limit(0.0), 0.4, 1e-15);
  EXPECT_THROW(FormingLimitCurveSet({v_shaped(200.0, 1.0), v_shaped(200.0, 2.0)}), InputError);
}

TEST(FlcTableCsv, ParsesCurvesPerTemperature) {
  std::istringstream csv(
      "# measured FLC\n"
      "major_strain, minor_strain ,temperature_C,note\n"
      "0.40,-0.20,250,a\n"
      "0.20,0.00,250,b\n"
      "\n"
      "0.30,0.30,250,c\n"
      "0.5,-0.2,300,d\n"
      "0.3,0.0,300,e\n");
  const FormingLimitCurveSet set = parse_flc_table_csv(csv, "flc.csv");
  ASSERT_EQ(set.curves().size(), 2u);
  EXPECT_EQ(set.curves()[0].points().size(), 3u);
  EXPECT_NEAR(set.curves()[0].major_limit(0.0), 0.2, 1e-15);
  EXPECT_NEAR(set.curves()[1].major_limit(-0.1), 0.4, 1e-15);
}

void expect_error_at(const std::string& text, const int line, const std::string& key = {}) {
  std::istringstream csv(text);
  try {
    (void)parse_flc_table_csv(csv, "flc.csv");
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), "flc.csv");
    EXPECT_EQ(error.line(), line) << error.what();
    EXPECT_EQ(error.key(), key) << error.what();
  }
}

TEST(FlcTableCsv, BadRowsNameTheFileAndLine) {
  expect_error_at("minor,major\n0,0.2\n", 1);
  expect_error_at("temperature_C,minor_strain,major_strain\n250,0,0.2\n250,x,0.3\n", 3,
                  "minor_strain");
  expect_error_at("temperature_C,minor_strain,major_strain\n250,0,0.2\n250,0.1\n", 3);
  expect_error_at("temperature_C,minor_strain,major_strain\n250,0,-0.2\n", 2, "major_strain");
  expect_error_at("temperature_C,minor_strain,major_strain\n250,0.3,0.2\n", 2, "minor_strain");
  expect_error_at("temperature_C,minor_strain,major_strain\n", 0);
  expect_error_at("temperature_C,minor_strain,major_strain\n250,0,0.2\n250,0,0.3\n", 0);
  EXPECT_THROW((void)read_flc_table_csv("/nonexistent/flc.csv"), InputError);
}

}  // namespace
}  // namespace hgmf::flc
