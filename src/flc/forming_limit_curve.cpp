#include "flc/forming_limit_curve.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <limits>
#include <map>
#include <sstream>
#include <utility>

#include "core/errors.hpp"

namespace hgmf::flc {

FormingLimitCurve::FormingLimitCurve(const double temperature_C, std::vector<StrainPoint> points)
    : temperature_C_(temperature_C), points_(std::move(points)) {
  const std::string where = fmt::format("forming limit curve at {} degC", temperature_C_);
  if (!std::isfinite(temperature_C_)) throw InputError(where + ": temperature is not finite");
  if (points_.empty()) throw InputError(where + ": no points");
  for (const StrainPoint& p : points_) {
    if (!std::isfinite(p.minor_strain) || !std::isfinite(p.major_strain)) {
      throw InputError(where + ": a strain is not finite");
    }
    if (!(p.major_strain > 0.0)) {
      throw InputError(fmt::format("{}: major strain must be > 0, got {}", where, p.major_strain));
    }
  }
  std::sort(points_.begin(), points_.end(), [](const StrainPoint& a, const StrainPoint& b) {
    return a.minor_strain < b.minor_strain;
  });
  path_ratios_.reserve(points_.size());
  for (std::size_t i = 0; i < points_.size(); ++i) {
    path_ratios_.push_back(points_[i].minor_strain / points_[i].major_strain);
    if (i > 0 && !(points_[i].minor_strain > points_[i - 1].minor_strain)) {
      throw InputError(
          fmt::format("{}: two points at minor strain {}", where, points_[i].minor_strain));
    }
    if (i > 0 && !(path_ratios_[i] > path_ratios_[i - 1])) {
      throw InputError(fmt::format(
          "{}: the path ratio minor/major must increase with the minor strain (points at minor "
          "strain {} and {}): a strain path would cross the curve twice",
          where, points_[i - 1].minor_strain, points_[i].minor_strain));
    }
  }
}

FormingLimitCurve FormingLimitCurve::from_flc_points(const double temperature_C,
                                                     const std::vector<FlcPoint>& points) {
  std::vector<StrainPoint> strains;
  strains.reserve(points.size());
  for (const FlcPoint& p : points) strains.push_back({p.minor_strain, p.major_strain});
  return FormingLimitCurve(temperature_C, std::move(strains));
}

namespace {

/// eps1 + eps2 (= -eps3) of a point: the thinning that the left-side extension keeps.
double thinning(const StrainPoint& p) noexcept { return p.major_strain + p.minor_strain; }

}  // namespace

double FormingLimitCurve::major_limit(const double minor_strain) const noexcept {
  // Left of the curve: the line of constant thinning eps1 + eps2 through the first point.
  if (!(minor_strain > points_.front().minor_strain)) {
    return std::max(thinning(points_.front()) - minor_strain, points_.front().major_strain);
  }
  if (minor_strain >= points_.back().minor_strain) return points_.back().major_strain;
  const auto upper = std::upper_bound(
      points_.begin(), points_.end(), minor_strain,
      [](const double value, const StrainPoint& p) { return value < p.minor_strain; });
  const StrainPoint& b = *upper;
  const StrainPoint& a = *(upper - 1);
  const double w = (minor_strain - a.minor_strain) / (b.minor_strain - a.minor_strain);
  return a.major_strain + w * (b.major_strain - a.major_strain);
}

double FormingLimitCurve::major_limit_at_path_ratio(const double path_ratio) const noexcept {
  if (!(path_ratio > path_ratios_.front())) {
    // Left of the first point (a curve that stops short of rho = -1): the neck needs the
    // same thinning eps1 + eps2 = (1 + rho) eps1 as at that point (Hill's 1952 left branch
    // is such a line), so eps1 = c / (1 + rho); no limit where the path does not thin.
    if (path_ratio == path_ratios_.front()) return points_.front().major_strain;
    const double c = thinning(points_.front());
    return 1.0 + path_ratio > 0.0 && c > 0.0 ? c / (1.0 + path_ratio)
                                             : std::numeric_limits<double>::infinity();
  }
  if (path_ratio >= path_ratios_.back()) return points_.back().major_strain;
  const auto upper = std::upper_bound(path_ratios_.begin(), path_ratios_.end(), path_ratio);
  const auto i = static_cast<std::size_t>(upper - path_ratios_.begin());
  const StrainPoint& a = points_[i - 1];
  const StrainPoint& b = points_[i];
  // Ray minor = rho * major through a + s (b - a).
  const double d_minor = b.minor_strain - a.minor_strain;
  const double d_major = b.major_strain - a.major_strain;
  const double s =
      (path_ratio * a.major_strain - a.minor_strain) / (d_minor - path_ratio * d_major);
  return a.major_strain + s * d_major;
}

double FormingLimitCurve::flc_ratio(const double major_strain,
                                    const double minor_strain) const noexcept {
  // A NaN strain stays NaN (a broken element must not read as "far from necking").
  if (std::isnan(major_strain) || std::isnan(minor_strain)) return major_strain + minor_strain;
  if (!(major_strain > 0.0)) return 0.0;
  // A thickening element (eps1 + eps2 < 0: path ratio below -1, the flange's drawing) does
  // not neck: localized necking needs thinning (Hill 1952; M-K's groove thins), and the
  // FLD's region below the line eps2 = -eps1 is the wrinkling side.  The FLC does not apply.
  if (major_strain + minor_strain < 0.0) return 0.0;
  return major_strain / major_limit_at_path_ratio(minor_strain / major_strain);
}

FormingLimitCurveSet::FormingLimitCurveSet(std::vector<FormingLimitCurve> curves)
    : curves_(std::move(curves)) {
  if (curves_.empty()) throw InputError("forming limit curves: none given");
  std::sort(curves_.begin(), curves_.end(),
            [](const FormingLimitCurve& a, const FormingLimitCurve& b) {
              return a.temperature_C() < b.temperature_C();
            });
  for (std::size_t i = 1; i < curves_.size(); ++i) {
    if (curves_[i].temperature_C() == curves_[i - 1].temperature_C()) {
      throw InputError(
          fmt::format("forming limit curves: two curves at {} degC", curves_[i].temperature_C()));
    }
  }
}

FormingLimitCurve FormingLimitCurveSet::at_temperature(const double temperature_C) const {
  if (!(temperature_C > curves_.front().temperature_C())) {
    return FormingLimitCurve(temperature_C, curves_.front().points());
  }
  if (temperature_C >= curves_.back().temperature_C()) {
    return FormingLimitCurve(temperature_C, curves_.back().points());
  }
  std::size_t i = 1;
  while (curves_[i].temperature_C() <= temperature_C) ++i;
  const FormingLimitCurve& low = curves_[i - 1];
  const FormingLimitCurve& high = curves_[i];
  const double w =
      (temperature_C - low.temperature_C()) / (high.temperature_C() - low.temperature_C());
  std::vector<double> ratios;
  for (const FormingLimitCurve* curve : {&low, &high}) {
    for (const StrainPoint& p : curve->points()) ratios.push_back(p.minor_strain / p.major_strain);
  }
  std::sort(ratios.begin(), ratios.end());
  ratios.erase(std::unique(ratios.begin(), ratios.end()), ratios.end());
  std::vector<StrainPoint> points;
  points.reserve(ratios.size());
  for (const double rho : ratios) {
    const double major =
        (1.0 - w) * low.major_limit_at_path_ratio(rho) + w * high.major_limit_at_path_ratio(rho);
    // A ratio where one curve has no limit (rho = -1 of one curve, beyond the other's end)
    // is left out; the blended curve extends there by the same rule.
    if (std::isfinite(major)) points.push_back({rho * major, major});
  }
  return FormingLimitCurve(temperature_C, std::move(points));
}

namespace {

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) return {};
  const auto last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream stream(line);
  std::string field;
  while (std::getline(stream, field, ',')) fields.push_back(trim(field));
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

}  // namespace

FormingLimitCurveSet parse_flc_table_csv(std::istream& input, const std::string& source_name) {
  std::string line;
  int line_number = 0;
  int column_temperature = -1;
  int column_minor = -1;
  int column_major = -1;
  std::size_t n_columns = 0;
  std::map<double, std::vector<StrainPoint>> by_temperature;
  while (std::getline(input, line)) {
    ++line_number;
    const std::string text = trim(line);
    if (text.empty() || text.front() == '#') continue;
    const std::vector<std::string> fields = split_csv(text);
    if (column_temperature < 0) {
      for (std::size_t i = 0; i < fields.size(); ++i) {
        if (fields[i] == "temperature_C") column_temperature = static_cast<int>(i);
        if (fields[i] == "minor_strain") column_minor = static_cast<int>(i);
        if (fields[i] == "major_strain") column_major = static_cast<int>(i);
      }
      if (column_temperature < 0 || column_minor < 0 || column_major < 0) {
        throw InputError(source_name, line_number, {},
                         "the header must name the columns temperature_C, minor_strain and "
                         "major_strain, got '" +
                             text + "'");
      }
      n_columns = fields.size();
      continue;
    }
    if (fields.size() != n_columns) {
      throw InputError(source_name, line_number, {},
                       fmt::format("expected {} fields, got {}", n_columns, fields.size()));
    }
    const auto number = [&](const int column, const char* name) {
      const std::string& field = fields[static_cast<std::size_t>(column)];
      char* end = nullptr;
      errno = 0;
      const double value = std::strtod(field.c_str(), &end);
      if (field.empty() || end != field.c_str() + field.size() || errno == ERANGE ||
          !std::isfinite(value)) {
        throw InputError(source_name, line_number, name,
                         "expected a finite number, got '" + field + "'");
      }
      return value;
    };
    const double temperature = number(column_temperature, "temperature_C");
    const double minor = number(column_minor, "minor_strain");
    const double major = number(column_major, "major_strain");
    if (!(major > 0.0)) {
      throw InputError(source_name, line_number, "major_strain",
                       fmt::format("the major strain must be > 0, got {}", major));
    }
    if (minor > major) {
      throw InputError(
          source_name, line_number, "minor_strain",
          fmt::format("the minor strain {} exceeds the major strain {}", minor, major));
    }
    by_temperature[temperature].push_back({minor, major});
  }
  if (column_temperature < 0) throw InputError(source_name, 0, {}, "no header line");
  if (by_temperature.empty()) throw InputError(source_name, 0, {}, "no data rows");
  std::vector<FormingLimitCurve> curves;
  for (auto& [temperature, points] : by_temperature) {
    try {
      curves.emplace_back(temperature, std::move(points));
    } catch (const InputError& error) {
      throw InputError(source_name, 0, {}, error.detail());
    }
  }
  return FormingLimitCurveSet(std::move(curves));
}

FormingLimitCurveSet read_flc_table_csv(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw InputError(path, 0, {}, "cannot open the FLC table");
  return parse_flc_table_csv(file, path);
}

}  // namespace hgmf::flc
