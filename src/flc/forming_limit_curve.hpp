#pragma once
// Forming limit curves as the coupled run and the FLD use them: a polyline of (minor,
// major) limit strains per temperature, from the M-K code or from a user's measured table,
// interpolated in temperature, answering the limit major strain at a minor strain or along a
// strain path, and each element's FLC ratio (its margin to necking/fracture).
#include <iosfwd>
#include <string>
#include <vector>

#include "flc/marciniak_kuczynski.hpp"

namespace hgmf::flc {

struct StrainPoint {
  double minor_strain;  ///< eps2, true strain
  double major_strain;  ///< eps1, true strain, > 0
};

/// The FLC at one temperature.  Its points are sorted by minor strain; the path ratio
/// minor/major must increase along the curve (every strain path from the origin crosses it
/// once).  Beyond its ends: on the left (path ratios below the first point's, which the M-K
/// curve reaches only if it stops short of -1) along the line of constant thinning
/// eps1 + eps2 through the first point, the shape of Hill's 1952 left branch, rising without
/// bound towards rho = -1 (a path that does not thin does not neck); on the right
/// horizontally (the last point's major strain: conservative, the right branch rises).
class FormingLimitCurve {
 public:
  /// Throws hgmf::InputError if there is no point, a value is not finite, a major strain is
  /// <= 0, two points share a minor strain, or the path ratio does not increase.
  FormingLimitCurve(double temperature_C, std::vector<StrainPoint> points);
  /// From M-K or Hill points (their minor and major strains).
  [[nodiscard]] static FormingLimitCurve from_flc_points(double temperature_C,
                                                         const std::vector<FlcPoint>& points);

  [[nodiscard]] double temperature_C() const noexcept { return temperature_C_; }
  [[nodiscard]] const std::vector<StrainPoint>& points() const noexcept { return points_; }

  /// The limit major strain at a minor strain (linear between points; left of the first
  /// point eps1 + eps2 constant, right of the last constant).
  [[nodiscard]] double major_limit(double minor_strain) const noexcept;
  /// The limit major strain along the proportional path minor = rho * major: where that ray
  /// from the origin meets the curve or its extensions (+infinity for rho <= -1 left of the
  /// curve: no thinning, no neck).
  [[nodiscard]] double major_limit_at_path_ratio(double path_ratio) const noexcept;
  /// major / (FLC major at the same path ratio minor/major): 1 on the curve, 0 for
  /// major <= 0 (no stretching) and for a thickening path (major + minor < 0: no necking),
  /// NaN if a strain is NaN.
  [[nodiscard]] double flc_ratio(double major_strain, double minor_strain) const noexcept;

 private:
  double temperature_C_;
  std::vector<StrainPoint> points_;
  std::vector<double> path_ratios_;  ///< minor/major of each point, increasing
};

/// FLCs at several temperatures.
class FormingLimitCurveSet {
 public:
  /// Throws hgmf::InputError if empty or two curves share a temperature.
  explicit FormingLimitCurveSet(std::vector<FormingLimitCurve> curves);
  /// The curve at a temperature: linear in temperature between the two neighbouring curves
  /// along each path ratio of either (major strains blended at equal minor/major), the
  /// nearest curve outside the tabulated range.
  [[nodiscard]] FormingLimitCurve at_temperature(double temperature_C) const;
  [[nodiscard]] const std::vector<FormingLimitCurve>& curves() const noexcept { return curves_; }

 private:
  std::vector<FormingLimitCurve> curves_;  ///< by increasing temperature
};

/// A user's FLC table, CSV with a header naming the columns temperature_C, minor_strain and
/// major_strain (any order; other columns ignored; '#' starts a comment line; blank lines
/// skipped); one curve per distinct temperature.  Throws hgmf::InputError naming the source
/// and line for a bad header or row, or a curve that FormingLimitCurve rejects.
[[nodiscard]] FormingLimitCurveSet parse_flc_table_csv(std::istream& input,
                                                       const std::string& source_name);
/// The same from a file (InputError if it cannot be opened).
[[nodiscard]] FormingLimitCurveSet read_flc_table_csv(const std::string& path);

}  // namespace hgmf::flc
