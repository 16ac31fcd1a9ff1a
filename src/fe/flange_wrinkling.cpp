#include "fe/flange_wrinkling.hpp"

// GCC 12 reports -Wmaybe-uninitialized inside Eigen's AVX-512 packet code it inlines here (the
// _mm256_undefined_pd() of avx512fintrin.h, a known false positive); silenced for this file.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace hgmf::fe {
namespace {

// Three-point Gauss-Legendre rule on [-1, 1]: exact for polynomials of degree 5, so the
// element integrals are resolved far below the discretisation error of the element-wise
// constant forces.
constexpr std::array<double, 3> gauss_points{-0.7745966692414834, 0.0, 0.7745966692414834};
constexpr std::array<double, 3> gauss_weights{5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};

int edge_order(const EdgeSupport support) noexcept {
  switch (support) {
    case EdgeSupport::free:
      return 0;
    case EdgeSupport::hinged:
      return 1;
    case EdgeSupport::clamped:
      return 2;
  }
  return 0;
}

// x^n for integer n, 0 for negative n (those terms carry a zero factor).
double integer_power(const double x, const int n) noexcept {
  if (n < 0) return 0.0;
  double result = 1.0;
  for (int k = 0; k < n; ++k) result *= x;
  return result;
}

// At most this many Ritz terms: the matrices live on the stack, and Eigen takes its small-matrix
// paths (no blocked products, no allocation).
constexpr int max_terms = 8;
using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, max_terms, max_terms>;
using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, max_terms, 1>;

struct ModeMatrices {
  Matrix bending;   // K: U = (pi/2) c^T K c
  Matrix membrane;  // G: V = (pi/2) c^T G c
};

// What the matrices need at one quadrature point of the span, for every wave number alike:
// the basis functions there and their derivatives in r.  Evaluated once per analysis and
// reused for each N (evaluated for every N, they took a third of the search's time over
// N = 2 ... 1000).
struct SpanPoint {
  double r = 0.0;
  double weight = 0.0;  // r dr
  double bending_stiffness_N_m = 0.0;
  double radial_force_N_per_m = 0.0;
  double hoop_force_N_per_m = 0.0;
  Vector phi, dphi, k_rr;
};

std::vector<SpanPoint> span_points(const std::span<const FlangeElement> flange,
                                   const double hinge_radius_m, const double span_outer_radius_m,
                                   const ModeBasis& basis) {
  std::vector<SpanPoint> points;
  const auto n = static_cast<Eigen::Index>(std::clamp(basis.n_terms, 1, max_terms));
  const double width_m = span_outer_radius_m - hinge_radius_m;
  if (width_m <= 0.0) return points;
  for (const FlangeElement& element : flange) {
    const double r_a = std::max(element.inner_radius_m, hinge_radius_m);
    const double r_b = std::min(element.outer_radius_m, span_outer_radius_m);
    if (r_b <= r_a) continue;
    const double half = 0.5 * (r_b - r_a);
    const double middle = 0.5 * (r_a + r_b);
    for (std::size_t q = 0; q < gauss_points.size(); ++q) {
      SpanPoint point;
      point.r = middle + half * gauss_points[q];
      point.weight = half * gauss_weights[q] * point.r;
      point.bending_stiffness_N_m = element.bending_stiffness_N_m;
      point.radial_force_N_per_m = element.radial_force_N_per_m;
      point.hoop_force_N_per_m = element.hoop_force_N_per_m;
      point.phi.resize(n);
      point.dphi.resize(n);
      point.k_rr.resize(n);
      const double xi = (point.r - hinge_radius_m) / width_m;
      for (Eigen::Index i = 0; i < n; ++i) {
        const ShapeValue shape = mode_basis_function(basis, static_cast<int>(i), xi);
        point.phi[i] = shape.phi;
        point.dphi[i] = shape.dphi_dxi / width_m;
        point.k_rr[i] = shape.d2phi_dxi2 / (width_m * width_m);
      }
      points.push_back(point);
    }
  }
  return points;
}

ModeMatrices mode_matrices(const std::span<const SpanPoint> points, const ModeBasis& basis,
                           const int n_waves, const double poisson_ratio) {
  const auto n = static_cast<Eigen::Index>(std::clamp(basis.n_terms, 1, max_terms));
  ModeMatrices matrices{Matrix::Zero(n, n), Matrix::Zero(n, n)};
  const double waves = static_cast<double>(n_waves);
  const double waves2 = waves * waves;
  double k_tt[max_terms];
  double k_rt[max_terms];
  double trace[max_terms];
  const double bending_twist = 1.0 - poisson_ratio;
  for (const SpanPoint& point : points) {
    const double r = point.r;
    const Vector& phi = point.phi;
    const Vector& dphi = point.dphi;
    const Vector& k_rr = point.k_rr;
    for (Eigen::Index i = 0; i < n; ++i) {
      k_tt[i] = dphi[i] / r - waves2 * phi[i] / (r * r);
      k_rt[i] = waves * (dphi[i] / r - phi[i] / (r * r));
      trace[i] = k_rr[i] + k_tt[i];
    }
    // The energy densities as symmetric bilinear forms of two shapes, entry by entry:
    //   bending   w D [trace trace^T - (1 - nu) (k_rr k_tt^T + k_tt k_rr^T - 2 k_rt k_rt^T)],
    //   membrane  w [N_r dphi dphi^T + N_theta N^2 / r^2 phi phi^T].
    // Each entry's terms are symmetric in (i, j) as written, so both matrices are exactly
    // symmetric and only their upper triangles are computed.  (As Eigen outer products,
    // before 18 Dec 2026, the same sums took three to four times as long and rounded in
    // another order: the load ratios' last bits differ from that form's.)
    const double weighted_stiffness = point.weight * point.bending_stiffness_N_m;
    const double hoop = point.hoop_force_N_per_m * waves2 / (r * r);
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = i; j < n; ++j) {
        const double twist = (k_rr[i] * k_tt[j] + k_tt[i] * k_rr[j]) - 2.0 * (k_rt[i] * k_rt[j]);
        const double bending = weighted_stiffness * (trace[i] * trace[j] - bending_twist * twist);
        const double membrane = point.weight * (point.radial_force_N_per_m * (dphi[i] * dphi[j]) +
                                                hoop * (phi[i] * phi[j]));
        matrices.bending(i, j) += bending;
        matrices.membrane(i, j) += membrane;
        if (j != i) {
          matrices.bending(j, i) += bending;
          matrices.membrane(j, i) += membrane;
        }
      }
    }
  }
  return matrices;
}

// The most critical shape with n_waves waves from the span's points.
RadialMode critical_mode_at(const std::span<const SpanPoint> points, const ModeBasis& basis,
                            const int n_waves, const double poisson_ratio) {
  RadialMode mode;
  const ModeMatrices m = mode_matrices(points, basis, n_waves, poisson_ratio);
  if (m.bending.size() == 0 || points.empty()) return mode;
  // The largest lambda of (-G) c = lambda K c; K is positive definite for D > 0.
  const Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> solver(-m.membrane, m.bending);
  if (solver.info() != Eigen::Success) return mode;
  const Eigen::Index last = solver.eigenvalues().size() - 1;
  const double ratio = solver.eigenvalues()[last];
  if (!(ratio > 0.0)) return mode;
  mode.load_ratio = ratio;
  const Vector c = solver.eigenvectors().col(last);
  mode.coefficients.assign(c.data(), c.data() + c.size());
  return mode;
}

double shape_at(const ModeBasis& basis, const std::vector<double>& coefficients, const double xi) {
  double value = 0.0;
  for (std::size_t i = 0; i < coefficients.size(); ++i)
    value += coefficients[i] * mode_basis_function(basis, static_cast<int>(i), xi).phi;
  return value;
}

}  // namespace

ShapeValue mode_basis_function(const ModeBasis& basis, const int term, const double xi) noexcept {
  // f = xi^a (1 - xi)^b and its first two derivatives.
  const int a = edge_order(basis.inner) + term;
  const int b = edge_order(basis.outer);
  const double s = 1.0 - xi;
  const double da = static_cast<double>(a);
  const double db = static_cast<double>(b);
  ShapeValue value;
  value.phi = integer_power(xi, a) * integer_power(s, b);
  value.dphi_dxi = da * integer_power(xi, a - 1) * integer_power(s, b) -
                   db * integer_power(xi, a) * integer_power(s, b - 1);
  value.d2phi_dxi2 = da * (da - 1.0) * integer_power(xi, a - 2) * integer_power(s, b) -
                     2.0 * da * db * integer_power(xi, a - 1) * integer_power(s, b - 1) +
                     db * (db - 1.0) * integer_power(xi, a) * integer_power(s, b - 2);
  return value;
}

double plate_bending_stiffness(const double youngs_modulus_Pa, const double hardening_modulus_Pa,
                               const bool yielding, const double thickness_m,
                               const double poisson_ratio) noexcept {
  const double hardening_Pa = std::max(hardening_modulus_Pa, 0.0);
  const double modulus_Pa =
      yielding ? youngs_modulus_Pa * hardening_Pa / (youngs_modulus_Pa + hardening_Pa)
               : youngs_modulus_Pa;
  return modulus_Pa * thickness_m * thickness_m * thickness_m /
         (12.0 * (1.0 - poisson_ratio * poisson_ratio));
}

RadialMode critical_radial_mode(const std::span<const FlangeElement> flange,
                                const double hinge_radius_m, const double span_outer_radius_m,
                                const ModeBasis& basis, const int n_waves,
                                const double poisson_ratio) {
  return critical_mode_at(span_points(flange, hinge_radius_m, span_outer_radius_m, basis), basis,
                          n_waves, poisson_ratio);
}

FlangeWrinkling analyse_flange_wrinkling(const std::span<const FlangeElement> flange,
                                         const double hinge_radius_m, const double gap_m,
                                         const double poisson_ratio, const int max_waves,
                                         const int n_terms) {
  FlangeWrinkling result;
  result.height_m.assign(flange.size(), 0.0);
  result.pressing.assign(flange.size(), false);
  if (flange.empty()) return result;
  // The span runs out to the first element pinched between die and holder.
  std::size_t n_span = 0;
  while (n_span < flange.size() && flange[n_span].thickness_m < gap_m) ++n_span;
  result.basis = {EdgeSupport::clamped,
                  n_span == flange.size() ? EdgeSupport::free : EdgeSupport::clamped, n_terms};
  result.span_outer_radius_m =
      n_span == flange.size() ? flange.back().outer_radius_m : flange[n_span].inner_radius_m;
  if (n_span == 0 || result.span_outer_radius_m <= hinge_radius_m) return result;
  const std::span<const FlangeElement> span = flange.first(n_span);

  const std::vector<SpanPoint> points =
      span_points(span, hinge_radius_m, result.span_outer_radius_m, result.basis);
  RadialMode best;
  for (int n = 2; n <= max_waves; ++n) {
    RadialMode mode = critical_mode_at(points, result.basis, n, poisson_ratio);
    if (mode.load_ratio > best.load_ratio) {
      best = std::move(mode);
      result.n_waves = n;
    }
  }
  result.load_ratio = best.load_ratio;
  result.wrinkled = result.load_ratio >= 1.0;
  if (!result.wrinkled) return result;

  // The shape normalised to its largest magnitude over the span, the largest amplitude that
  // fits the clearance, then the heights: the elements that press on the tools fill their
  // clearance, the others follow the shape.
  const double width_m = result.span_outer_radius_m - hinge_radius_m;
  std::vector<double> shape(n_span, 0.0);
  double largest = 0.0;
  for (std::size_t e = 0; e < n_span; ++e) {
    const double r_a = std::max(span[e].inner_radius_m, hinge_radius_m);
    const double r_b = std::min(span[e].outer_radius_m, result.span_outer_radius_m);
    if (r_b <= r_a) continue;
    const double r_mid = 0.5 * (r_a + r_b);
    shape[e] =
        std::abs(shape_at(result.basis, best.coefficients, (r_mid - hinge_radius_m) / width_m));
    largest = std::max(largest, shape[e]);
    const double k = static_cast<double>(result.n_waves) / r_mid;
    result.pressing[e] = -span[e].hoop_force_N_per_m > span[e].bending_stiffness_N_m * k * k;
  }
  double amplitude_m = std::numeric_limits<double>::infinity();
  for (std::size_t e = 0; e < n_span; ++e) {
    if (largest > 0.0) shape[e] /= largest;
    if (shape[e] > 0.0)
      amplitude_m = std::min(amplitude_m, 0.5 * (gap_m - span[e].thickness_m) / shape[e]);
  }
  if (!std::isfinite(amplitude_m)) amplitude_m = 0.0;
  for (std::size_t e = 0; e < n_span; ++e) {
    const double clearance_m = gap_m - span[e].thickness_m;
    result.height_m[e] =
        result.pressing[e] ? clearance_m : std::min(clearance_m, 2.0 * amplitude_m * shape[e]);
  }
  return result;
}

}  // namespace hgmf::fe

#pragma GCC diagnostic pop
