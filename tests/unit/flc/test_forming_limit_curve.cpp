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

TEST(FormingLimitCurve, MajorLimitInterpolatesAndExtends) {
  const FormingLimitCurve flc = v_shaped(250.0, 1.0);
  EXPECT_DOUBLE_EQ(flc.points().front().minor_strain, -0.2);  // sorted
  EXPECT_NEAR(flc.major_limit(-0.1), 0.3, 1e-15);
  EXPECT_NEAR(flc.major_limit(0.05), 0.21, 1e-15);
  // Left of the first point (-0.2, 0.4): eps1 + eps2 = 0.2 kept; right: horizontal.
  EXPECT_NEAR(flc.major_limit(-0.5), 0.7, 1e-15);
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
  // Left of the first point (rho = -0.5): constant thinning eps1 (1 + rho) = 0.2, up to
  // no limit at all where the path stops thinning (rho <= -1).
  EXPECT_NEAR(flc.major_limit_at_path_ratio(-0.9), 2.0, 1e-14);
  EXPECT_NEAR(flc.major_limit_at_path_ratio(-0.75), 0.8, 1e-14);
  EXPECT_TRUE(std::isinf(flc.major_limit_at_path_ratio(-1.0)));
  EXPECT_TRUE(std::isinf(flc.major_limit_at_path_ratio(-2.5)));
  // Right of the last point (rho = 1 here; a table may stop short): horizontal.
  const FormingLimitCurve short_right(250.0, {{-0.2, 0.4}, {0.0, 0.2}, {0.05, 0.25}});
  EXPECT_NEAR(short_right.major_limit_at_path_ratio(0.8), 0.25, 1e-15);
}

TEST(FormingLimitCurve, CurveDownToMinusOneNeedsNoExtension) {
  // An M-K curve from rho = -1 (where it found no neck up to its largest strain) to 1.
  const FormingLimitCurve flc(250.0,
                              {{-2.5, 2.5}, {-0.9, 1.0}, {-0.25, 0.5}, {0.0, 0.16}, {0.25, 0.25}});
  EXPECT_NEAR(flc.major_limit_at_path_ratio(-1.0), 2.5, 1e-15);
  // Between rho = -1 and -0.9 the ray meets the chord of the two points.
  const double major = flc.major_limit_at_path_ratio(-0.95);
  EXPECT_GT(major, 1.0);
  EXPECT_LT(major, 2.5);
  EXPECT_NEAR(flc.major_limit(-0.95 * major), major, 1e-12);
  EXPECT_EQ(flc.flc_ratio(1.0, -1.0), 0.4);  // on the ray rho = -1, 1 / 2.5
  EXPECT_EQ(flc.flc_ratio(1.0, -1.2), 0.0);  // thickening
}

TEST(FormingLimitCurve, FlcRatioIsOneOnTheCurve) {
  const FormingLimitCurve flc = v_shaped(250.0, 1.0);
  EXPECT_NEAR(flc.flc_ratio(0.3, -0.1), 1.0, 1e-14);
  EXPECT_NEAR(flc.flc_ratio(0.15, -0.05), 0.5, 1e-14);
  EXPECT_NEAR(flc.flc_ratio(0.1, 0.0), 0.5, 1e-14);
  EXPECT_EQ(flc.flc_ratio(-0.01, -0.02), 0.0);
  EXPECT_EQ(flc.flc_ratio(0.0, 0.0), 0.0);
  // A thickening path (major + minor < 0, path ratio below -1) cannot neck: ratio 0, however
  // large the strain; just on the thinning side (rho = -0.9) the left extension holds,
  // eps1 + eps2 = 0.2: the limit is 2.0.
  EXPECT_EQ(flc.flc_ratio(0.5, -0.6), 0.0);
  EXPECT_NEAR(flc.flc_ratio(0.5, -0.45), 0.25, 1e-14);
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
  // One curve down to rho = -1, the other stopping at -0.5: the blend leaves out -1 (no
  // limit in the short one) and keeps the others.
  const FormingLimitCurveSet mixed(
      {FormingLimitCurve(200.0, {{-2.0, 2.0}, {-0.2, 0.4}, {0.0, 0.2}}), v_shaped(300.0, 1.0)});
  const FormingLimitCurve blended = mixed.at_temperature(250.0);
  EXPECT_NEAR(blended.major_limit_at_path_ratio(0.0), 0.2, 1e-15);
  EXPECT_NEAR(blended.points().front().minor_strain / blended.points().front().major_strain, -0.5,
              1e-14);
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
