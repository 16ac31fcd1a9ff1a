#include "dem/spheres/sphere_bulk_porosity.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "core/constants.hpp"

namespace hgmf::dem {

namespace {

constexpr double quarter_turn_tolerance = 1e-9;

bool is_quadrant(const SectorRegion& region) noexcept {
  return region.axis == SectorAxis::mirror &&
         std::abs(region.sector_angle_rad - 0.5 * pi) < quarter_turn_tolerance;
}

/// Area of {z >= w, x^2 + z^2 <= r^2}: the circular segment r^2 acos(w/r) - w sqrt(r^2 - w^2).
double segment_area(const double r, const double w) noexcept {
  if (!(r > w)) return 0.0;
  return r * r * std::acos(w / r) - w * std::sqrt(r * r - w * w);
}

/// Area of {x >= w, z >= w, x^2 + z^2 <= r^2} (w >= 0): the integral from x = w to
/// c = sqrt(r^2 - w^2) of sqrt(r^2 - x^2) - w, with F(x) = (x sqrt(r^2 - x^2) + r^2 asin(x/r))/2.
double corner_area(const double r, const double w) noexcept {
  if (!(r * r > 2.0 * w * w)) return 0.0;
  const double c = std::sqrt(r * r - w * w);
  const auto primitive = [r](const double x) {
    return 0.5 * (x * std::sqrt(std::max(r * r - x * x, 0.0)) +
                  r * r * std::asin(std::clamp(x / r, -1.0, 1.0)));
  };
  return primitive(c) - primitive(w) - w * (c - w);
}

double overlap(const double a0, const double a1, const double b0, const double b1) noexcept {
  return std::max(0.0, std::min(a1, b1) - std::max(a0, b0));
}

/// Length of the chord [z0, z1] at abscissa x inside the region's horizontal section.
double chord_in_region(const SectorRegion& region, const double x, const double z0,
                       const double z1) noexcept {
  const bool mirror = region.axis == SectorAxis::mirror;
  if (is_quadrant(region) && x < region.plane_inset_m) return 0.0;
  const double b = region.rho_high_m;
  const double a = region.rho_low_m;
  if (std::abs(x) >= b) return 0.0;
  const double zb = std::sqrt(b * b - x * x);
  const double z_min = mirror ? region.plane_inset_m : -std::numeric_limits<double>::infinity();
  const double low = std::max(z0, z_min);
  if (low >= z1) return 0.0;
  if (std::abs(x) < a) {
    const double za = std::sqrt(a * a - x * x);
    return overlap(low, z1, -zb, -za) + overlap(low, z1, za, zb);
  }
  return overlap(low, z1, -zb, zb);
}

/// Gauss-Legendre, 5 points on [-1, 1] (Abramowitz & Stegun 1964, table 25.4).
constexpr std::array<double, 5> gauss_nodes{-0.9061798459386640, -0.5384693101056831, 0.0,
                                            0.5384693101056831, 0.9061798459386640};
constexpr std::array<double, 5> gauss_weights{0.2369268850561891, 0.4786286704993665,
                                              0.5688888888888889, 0.4786286704993665,
                                              0.2369268850561891};
/// Composite Gauss-Legendre of f over [lo, hi] in n_panels panels.
template <class F>
double integrate(const double lo, const double hi, const int n_panels, const F& f) {
  const double width = (hi - lo) / n_panels;
  double sum = 0.0;
  for (int p = 0; p < n_panels; ++p) {
    const double centre = lo + (p + 0.5) * width;
    for (std::size_t q = 0; q < gauss_nodes.size(); ++q) {
      sum += gauss_weights[q] * f(centre + 0.5 * width * gauss_nodes[q]);
    }
  }
  return 0.5 * width * sum;
}

/// Abscissae in (xc - s, xc + s) where the chord length of the disk (xc, zc, s) inside the
/// region changes its form: the planes' inset, the circles' vertical tangents x = +/-c and
/// the points where the disk's rim crosses a circle or the plane z = w.  Between two of
/// them the integrand is smooth, so the quadrature is split there.
std::vector<double> breakpoints(const SectorRegion& region, const double xc, const double zc,
                                const double s) {
  std::vector<double> x{xc - s, xc + s};
  const auto add = [&](const double value) {
    if (value > xc - s && value < xc + s) x.push_back(value);
  };
  const double d = std::hypot(xc, zc);
  for (const double c : {region.rho_low_m, region.rho_high_m}) {
    if (!(c > 0.0)) continue;
    add(c);
    add(-c);
    // The rim meets the circle x^2 + z^2 = c^2 where |s - c| < d < s + c.
    if (d > std::abs(s - c) && d < s + c && d > 0.0) {
      const double along = (c * c - s * s + d * d) / (2.0 * d);
      const double across = std::sqrt(std::max(c * c - along * along, 0.0));
      add((along * xc - across * zc) / d);
      add((along * xc + across * zc) / d);
    }
  }
  if (region.axis == SectorAxis::mirror) {
    const double w = region.plane_inset_m;
    if (is_quadrant(region)) add(w);
    const double dz = w - zc;
    if (std::abs(dz) < s) {
      const double half = std::sqrt(s * s - dz * dz);
      add(xc - half);
      add(xc + half);
    }
  }
  std::sort(x.begin(), x.end());
  return x;
}

/// Area of the disk (xc, zc, s) inside the region's horizontal section: x = xc + s sin u
/// (the rim gives no square-root ends), split at the breakpoints.
double disk_area_in_region(const SectorRegion& region, const double xc, const double zc,
                           const double s) {
  if (!(s > 0.0)) return 0.0;
  const std::vector<double> x = breakpoints(region, xc, zc, s);
  const auto angle = [&](const double value) {
    return std::asin(std::clamp((value - xc) / s, -1.0, 1.0));
  };
  double area = 0.0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    const double u0 = angle(x[i]);
    const double u1 = angle(x[i + 1]);
    if (!(u1 > u0)) continue;
    area += integrate(u0, u1, 2, [&](const double u) {
      const double h = s * std::cos(u);
      return chord_in_region(region, xc + s * std::sin(u), zc - h, zc + h) * h;
    });
  }
  return area;
}

/// Panels in height (y = y_c + r sin t): the area's kinks where the disk meets a side are
/// mild; 12 x 5 points keep a sphere cut by a side within 1e-4 of its volume (tested).
constexpr int n_height_panels = 12;

}  // namespace

double sector_region_area_m2(const SectorRegion& region) noexcept {
  const double a = std::max(region.rho_low_m, 0.0);
  const double b = region.rho_high_m;
  if (!(b > a) || !(region.y_high_m > region.y_low_m)) return 0.0;
  if (region.axis == SectorAxis::core) return 0.5 * region.sector_angle_rad * (b * b - a * a);
  const double w = region.plane_inset_m;
  if (is_quadrant(region)) return corner_area(b, w) - corner_area(a, w);
  return segment_area(b, w) - segment_area(a, w);
}

double sphere_volume_in_region(const SectorRegion& region, const Vec3 centre_m,
                               const double radius_m) noexcept {
  const double r = radius_m;
  const double t0 = std::asin(std::clamp((region.y_low_m - centre_m.y) / r, -1.0, 1.0));
  const double t1 = std::asin(std::clamp((region.y_high_m - centre_m.y) / r, -1.0, 1.0));
  if (!(t1 > t0)) return 0.0;
  // A periodic sector's annulus is round: the sphere is looked at turned to phi = 0.
  const double rho = std::hypot(centre_m.x, centre_m.z);
  const bool mirror = region.axis == SectorAxis::mirror;
  const double xc = mirror ? centre_m.x : rho;
  const double zc = mirror ? centre_m.z : 0.0;
  const double w = region.plane_inset_m;
  const bool quadrant = is_quadrant(region);
  if (rho + r <= region.rho_low_m || rho - r >= region.rho_high_m || (mirror && zc + r <= w) ||
      (quadrant && xc + r <= w)) {
    return 0.0;
  }
  if (rho - r >= region.rho_low_m && rho + r <= region.rho_high_m && (!mirror || zc - r >= w) &&
      (!quadrant || xc - r >= w)) {
    return sphere_volume_between(region.y_low_m, region.y_high_m, centre_m.y, r);
  }
  // y = y_c + r sin t with s = r cos t, dy = r cos t dt: the sphere's own rim gives no
  // square-root end to the integrand.
  return integrate(t0, t1, n_height_panels, [&](const double t) {
    const double s = r * std::cos(t);
    return disk_area_in_region(region, xc, zc, s) * r * std::cos(t);
  });
}

SectorRegion bulk_region(const SectorContainer& container, const double top_m,
                         const double inset_m) noexcept {
  SectorRegion region;
  region.y_low_m = container.floor_y_m + inset_m;
  region.y_high_m = top_m - inset_m;
  region.rho_high_m = container.radius_m - inset_m;
  region.sector_angle_rad = container.sector_angle_rad;
  region.axis = container.axis;
  if (container.axis == SectorAxis::core) {
    region.rho_low_m = container.core_radius_m + inset_m;
  } else {
    region.plane_inset_m = inset_m;  // the planes' inset keeps the region off the axis too
  }
  return region;
}

double region_porosity(const SphereStore& s, const SectorRegion& region) {
  const double volume = sector_region_area_m2(region) * (region.y_high_m - region.y_low_m);
  if (!(volume > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  double solid = 0.0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    solid += sphere_volume_in_region(region, s.position_m[k], s.radius_m[k]);
  }
  return 1.0 - solid / volume;
}

std::vector<double> bulk_porosity_by_inset(const SphereStore& s, const SectorContainer& container,
                                           const std::size_t n_insets) {
  double top = container.floor_y_m;
  double max_diameter = 0.0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    top = std::max(top, s.position_m[k].y + s.radius_m[k]);
    max_diameter = std::max(max_diameter, 2.0 * s.radius_m[k]);
  }
  // As measure_sphere_bed: the rough top surface's diameter is left out.
  top = std::max(top - max_diameter, container.floor_y_m);
  std::vector<double> porosity;
  for (std::size_t i = 0; i < n_insets; ++i) {
    porosity.push_back(
        region_porosity(s, bulk_region(container, top, max_diameter * static_cast<double>(i))));
  }
  return porosity;
}

}  // namespace hgmf::dem
