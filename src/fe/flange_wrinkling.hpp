#pragma once
// Onset and height of flange wrinkles in the blank-holder clearance (docs/wrinkling.md).
//
// The flange (the annulus of sheet between the die's flat-face edge and the rim) is a
// plate under its membrane forces N_r (radial) and N_theta (hoop).  A wrinkled shape
// w(r, theta) = phi(xi) sin(N theta), xi = (r - r_h) / (R - r_h), with N waves round the
// ring, releases the membrane energy
//     V = (pi/2) int [ N_r phi'^2 + N_theta N^2 phi^2 / r^2 ] r dr     (< 0 in compression)
// and stores the bending energy of a polar plate (Timoshenko & Woinowsky-Krieger, Theory of
// Plates and Shells, 1959, eq. 111)
//     U = (pi/2) int D [ (k_rr + k_tt)^2 - 2 (1 - nu) (k_rr k_tt - k_rt^2) ] r dr,
//     k_rr = phi'',  k_tt = phi'/r - N^2 phi / r^2,  k_rt = N (phi'/r - phi / r^2).
// The flange wrinkles when some shape makes U + V < 0: the energy method of Senior (1956,
// "Flange wrinkling in deep-drawing operations", J. Mech. Phys. Solids 4, 235-246) and of Yu
// and Johnson (1982, "The buckling of annular plates in relation to the deep-drawing process",
// Int. J. Mech. Sci. 24, 175-188), here with the actual distribution of N_r, N_theta, t and D
// over the flange's elements.  phi is a Ritz sum of polynomials that meet the edge conditions;
// for each N the largest load ratio -V/U over the sums is the largest eigenvalue of
// (-G) c = lambda K c (K, G the bending and membrane matrices of the basis), solved with
// Eigen.  load_ratio = max over N: the factor by which the membrane forces exceed the
// critical ones, >= 1 wrinkled.
//
// Edges: at the die edge the flange continues into the sheet drawn over the fillet, which is
// pressed onto the fillet and stretched along the meridian: it neither lifts nor turns out of
// plane, so the flange is clamped there.  The rim is free while it is clear of the holder; an
// element thickened to the gap is pinched between die and holder, which ends the span that
// can wrinkle and clamps it there.  In the plastic range D comes from the tangent modulus
// (the bifurcation load of Shanley 1947; Hutchinson 1974, "Plastic buckling", Adv. Appl.
// Mech. 14, 67-144): plate_bending_stiffness().
//
// Height: past onset a yielding plate has no post-buckling stiffness to stop the wave, so it
// grows until the tools stop it.  An element whose hoop compression exceeds its own bending
// resistance at the mode's wave number, -N_theta > D k^2 (k = N / r), presses the wave
// against die and holder: its peak-to-peak height is the clearance gap - t.  The others
// carry their wave themselves; their height follows the mode shape, 2 A |phi|, with A the
// largest amplitude that fits the clearance everywhere, and never exceeds their clearance.
#include <span>
#include <vector>

namespace hgmf::fe {

/// One shell element of the flange, current state; forces per unit length, tension > 0.
struct FlangeElement {
  double inner_radius_m = 0.0;
  double outer_radius_m = 0.0;
  double thickness_m = 0.0;
  double radial_force_N_per_m = 0.0;   ///< N_r (meridional membrane force)
  double hoop_force_N_per_m = 0.0;     ///< N_theta
  double bending_stiffness_N_m = 0.0;  ///< D, see plate_bending_stiffness
};

/// How an edge of the wrinkling span is held.
enum class EdgeSupport {
  free,     ///< no condition
  hinged,   ///< w = 0
  clamped,  ///< w = 0 and dw/dr = 0
};

/// The Ritz basis of the mode's radial shape: n_terms polynomials in xi in [0, 1] that meet
/// the edge conditions at xi = 0 (inner) and xi = 1 (outer); at most 8 terms are used.
struct ModeBasis {
  EdgeSupport inner = EdgeSupport::clamped;
  EdgeSupport outer = EdgeSupport::free;
  int n_terms = 4;
};

struct ShapeValue {
  double phi = 0.0;
  double dphi_dxi = 0.0;
  double d2phi_dxi2 = 0.0;
};

/// Basis function `term` (0-based) at xi: xi^(p + term) (1 - xi)^q, p and q the orders the
/// inner and outer conditions need (free 0, hinged 1, clamped 2).
[[nodiscard]] ShapeValue mode_basis_function(const ModeBasis& basis, int term, double xi) noexcept;

/// D = E_b t^3 / (12 (1 - nu^2)), E_b the elastic modulus for an elastic element, the
/// elastic-plastic tangent modulus E h / (E + h) for a yielding one (h = d sigma / d eps_p).
[[nodiscard]] double plate_bending_stiffness(double youngs_modulus_Pa, double hardening_modulus_Pa,
                                             bool yielding, double thickness_m,
                                             double poisson_ratio) noexcept;

/// The most critical shape of the span [hinge_radius_m, span_outer_radius_m] with n_waves
/// waves: its load ratio -V/U (0 when no shape is compressed) and its Ritz coefficients.
struct RadialMode {
  double load_ratio = 0.0;
  std::vector<double> coefficients;
};
[[nodiscard]] RadialMode critical_radial_mode(std::span<const FlangeElement> flange,
                                              double hinge_radius_m, double span_outer_radius_m,
                                              const ModeBasis& basis, int n_waves,
                                              double poisson_ratio);

/// The flange's wrinkling state at one instant.
struct FlangeWrinkling {
  bool wrinkled = false;
  int n_waves = 0;          ///< N of the most critical mode (0: no compressive mode at all)
  double load_ratio = 0.0;  ///< max over N of -V/U: >= 1 wrinkled
  ModeBasis basis;          ///< the edge conditions of the span
  /// The span that can wrinkle: from the hinge out to the rim (free) or to the first element
  /// pinched between the tools, thickness >= gap (clamped there) [m].
  double span_outer_radius_m = 0.0;
  std::vector<double> height_m;  ///< per element of `flange`: peak-to-peak wrinkle height
  /// Per element: the wave presses on both tools (-N_theta > D k^2 in a wrinkled span).
  std::vector<bool> pressing;
};

/// Finds the span, its most critical mode over N = 2 ... max_waves and, when it wrinkles, the
/// wave height per element (bounded by the clearance gap - t).  `flange`: the elements
/// outside the hinge (the die's flat-face edge), ordered outwards.
[[nodiscard]] FlangeWrinkling analyse_flange_wrinkling(std::span<const FlangeElement> flange,
                                                       double hinge_radius_m, double gap_m,
                                                       double poisson_ratio, int max_waves,
                                                       int n_terms = 4);

}  // namespace hgmf::fe
