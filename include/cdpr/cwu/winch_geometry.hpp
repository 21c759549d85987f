/// @file
/// Winch geometries of cable winding/unwinding (CWU) systems (seed sec. 3, models.md sec. 6): the
/// winding radius R(theta), the free rope length l_w(theta) from the winch to the pulley, the rope
/// angle gamma(theta), their theta-derivatives, the axial travel c_theta of a multi-row winch, the
/// wound length L_w(theta) and the phase (sector) the winding is in.
///
/// Conventions (this module):
/// - The winch plane is x_w-y_w; O is the winch axis; the pulley point B lies at horizontal offset
///   a and vertical offset b from O (the seed's a, b read as in models.md sec. 6). The pulley
///   radius is neglected, so the free rope AB is the tangent from B to the winding: with
///   D = sqrt(a^2 + b^2), l_w = sqrt(D^2 - R^2) and gamma = atan2(b, a) +- asin(R / D).
/// - theta is the **winding angle**: positive when the winch winds rope on (the seed's Figs. 20,
///   25: theta rises while the load is lifted, R rises with theta). It is the winding-positive
///   q of docs/conventions.md (the CPR's pay-out-positive angle is -theta). theta = 0 is the
///   configuration the parameters describe (the start of a case); each parameter struct places
///   it inside the winding (layer, sector, angle).
/// - R is the winding radius of the rope's centreline, i.e. the moment arm of the free rope about
///   O. Every layered geometry has a finite range [theta_min(), theta_max()] from the empty winch
///   (layer 0 starts at the rope's anchor) to the full one; evaluating outside it throws.
///
/// Units: m, rad. Bad parameters throw cdpr::InvalidArgument naming the field and its value.
#pragma once

#include <limits>
#include <numbers>
#include <string>
#include <variant>
#include <vector>

namespace cdpr {

/// Which of the two tangents from B to the winding circle the free rope is (only gamma depends
/// on it; R, l_w and the sectors do not). The seed's gamma falls while winding ("when cable is
/// winding both l_w and gamma decrease", sec. 3.6, Fig. 28) as R rises, which is kMinus: the
/// default. models.md sec. 6 writes the kPlus formula, which makes gamma rise.
enum class TangentBranch {
  kPlus,   ///< gamma = atan2(b, a) + asin(R / D): gamma rises with R
  kMinus,  ///< gamma = atan2(b, a) - asin(R / D): gamma falls with R (seed Fig. 28; default)
};

/// Pulley point B relative to the winch axis O.
struct PulleyPosition {
  double a{0.0};  ///< horizontal offset of B from O [m]
  double b{0.0};  ///< vertical offset of B from O [m]
  TangentBranch branch{TangentBranch::kMinus};
};

/// A plain drum of constant winding radius (one layer, no axial motion): R, l_w, gamma constant.
/// Unbounded range.
struct ConstantDrum {
  double radius{0.0};  ///< R, winding radius of the rope centreline [m], > 0
};

/// Standard circular drum, single-row radial multi-layer winding (seed Fig. 18, the "jumpy"
/// process): every turn lies on the previous one, so R = R0 + d/2 + n d on layer n and jumps by
/// exactly d once per revolution, at theta = jump_angle + 2 pi k. Between jumps dR/dtheta = 0;
/// R is right-continuous (at a jump angle it has the new value) and the jumps are reported as
/// boundaries with jump() true.
struct StandardDrum {
  double core_radius{0.0};    ///< R0, drum surface radius [m], > 0
  double rope_diameter{0.0};  ///< d [m], > 0
  int layers{1};              ///< layers the flanges hold (one turn each), >= 1
  int initial_layer{0};       ///< layer n at theta = 0, 0 <= n < layers
  /// theta of the first jump after theta = 0 [rad], in (0, 2 pi]: 2 pi puts theta = 0 right
  /// at the start of initial_layer, a small value right before its end.
  double jump_angle{2.0 * std::numbers::pi};
};

/// Two-cylinder winch (seed Fig. 19b, models.md sec. 6): half-cylinder 1 of radius
/// r1 = R_i0 about O and half-cylinder 2 of radius r2 = R~_i0 about O2, |O O2| = eps = r2 - r1,
/// meeting smoothly at one junction and with a step 2 eps at the other (E). With a rope of
/// diameter d = 2 eps every turn climbs exactly one layer, smoothly. Per turn of layer n:
/// - con sector, sector phase psi in [0, pi): R = R_con,n = r1 + d/2 + n d, constant;
/// - smvar sector, psi in [pi, 2 pi): R = R_con,n + eps (1 - cos(psi - pi)), rising to R_con,n+1.
/// The sector phase follows the tangent point A along the drum, hence the seed's gamma-dependent
/// bounds (con for gamma < theta_seed < pi + gamma): as R grows the tangent from B turns, and A
/// moves against the drum's rotation, so
///   psi(theta) = initial_phase + theta + asin(R(theta)/D) - asin(R(0)/D),
/// solved together with R (scalar Newton, dtheta/dpsi = 1 - R_psi/l_w >= 1 - eps/l_w). This is
/// the seed's psi = theta_seed - gamma with gamma falling as R grows (TangentBranch::kMinus, as
/// the seed's Fig. 28 describes); with kPlus, gamma's own sign is the other way round but A
/// moves the same way, so psi is the same function of theta on both branches.
///
/// Construction (exact for the moment arm, checked against the eccentric circle in the tests): on
/// body 2 the rope of layer n lies on the circle (O2, rho = r2 + d/2 + n d). The free rope is
/// tangent to it, so its distance from O, the winding radius, is rho - eps cos(phi) =
/// R_con,n + eps (1 - cos phi) with phi the drum-frame angle of the tangent point's normal from
/// the smooth junction: models.md's formula is exact with phi = psi - pi. Approximations kept:
/// l_w = sqrt(D^2 - R^2) runs from B to the foot of the perpendicular from O, which is off the
/// true tangent point on circle (O2, rho) by up to eps |sin phi| (0.4 mm on the seed's winch); the
/// rope is taken as wound in its own plane (no helix), the pulley radius as zero.
struct TwoCylinderWinch {
  double small_radius{0.0};   ///< r1 = R_i0 [m], > 0
  double large_radius{0.0};   ///< r2 = R~_i0 [m], > r1
  double rope_diameter{0.0};  ///< d [m]; must equal 2 (r2 - r1) (the only smooth case)
  int layers{1};              ///< layers the flanges hold, >= 1: psi_abs in [0, 2 pi layers]
  int initial_layer{0};       ///< layer n at theta = 0, 0 <= n < layers
  /// Sector phase psi at theta = 0 [rad], in [0, 2 pi): [0, pi) con, [pi, 2 pi) smvar. In the
  /// seed's Fig. 20 angle, psi = theta_seed - gamma.
  double initial_phase{0.0};
};

/// Spiral winch (seed Fig. 19c): R = R0 + d/2 + d alpha / (2 pi), alpha = initial_angle + theta
/// the angle along the spiral from its start; smooth everywhere, dR/dtheta = d / (2 pi).
struct SpiralWinch {
  double core_radius{0.0};    ///< R0, spiral radius at its start [m], > 0
  double rope_diameter{0.0};  ///< d, also the radial pitch per turn [m], > 0
  double turns{1.0};          ///< turns the winch holds, > 0: alpha in [0, 2 pi turns]
  double initial_angle{0.0};  ///< alpha at theta = 0 [rad], in [0, 2 pi turns]
};

/// Multi-row radial + axial winch (seed Figs. 21-23): helical layers of N = floor(drum_width / d)
/// turns; the winch travels axially c_theta = d alpha / (2 pi) within a layer (eq. 28), reversing
/// at the flanges (even layers move away from c = 0, odd layers back). alpha = initial_angle +
/// theta is the wound angle from the anchor (start of layer 0); layer k = floor(alpha / (2 pi N)).
/// R = R0 + d/2 on layer 0 (constant, seed Fig. 22) and, for k >= 1,
///   R = R0 + d/2 + k d [1 - (1 - cos 30 deg) sin^2(alpha - section_cc_angle)]
/// (models.md's interpolation: k d at section C-C, k d cos 30 deg at A-A 90 deg later).
/// The layer change is not described by the seed: here the rope climbs from layer k-1 to k over
/// the first riser_angle of layer k, R blending as k-1+s(u), s = (1 - cos(pi u))/2,
/// u = (alpha - alpha_k)/riser_angle, which keeps R, l_w and gamma C1; riser_angle = 0 gives a jump
/// of R at every layer start (reported as a jump boundary).
struct MultiRowWinch {
  double core_radius{0.0};       ///< R0 [m], > 0
  double rope_diameter{0.0};     ///< d [m], > 0
  double drum_width{0.0};        ///< axial width between the flanges [m], >= d
  double flange_height{0.0};     ///< radial height of the flanges above R0 [m], >= layers d
  int layers{1};                 ///< layers wound at most, >= 1
  double initial_angle{0.0};     ///< alpha at theta = 0 [rad], in [0, 2 pi N layers]
  double section_cc_angle{0.0};  ///< drum angle of section C-C (R largest) [rad]
  double riser_angle{std::numbers::pi / 2.0};  ///< climb to the next layer [rad], [0, 2 pi N)
};

enum class WinchType { kConstantDrum, kStandardDrum, kTwoCylinder, kSpiral, kMultiRow };
/// "constant_drum", "standard_drum", "two_cylinder", "spiral", "multi_row".
[[nodiscard]] std::string to_string(WinchType type);

/// The kind of winding at a winch angle.
enum class PhaseKind {
  kConstant,  ///< constant drum
  kLayer,     ///< a layer of the standard drum (R constant) or of the multi-row winch
  kCon,       ///< two-cylinder con sector (R constant)
  kSmvar,     ///< two-cylinder smvar sector (R rising)
  kSpiral,    ///< spiral winch
  kRiser,     ///< multi-row climb from layer - 1 to layer
};
/// "constant", "layer", "con", "smvar", "spiral", "riser".
[[nodiscard]] std::string to_string(PhaseKind kind);

/// Phase kind plus the layer it belongs to (0 for kConstant and kSpiral).
struct WindingPhase {
  PhaseKind kind{PhaseKind::kConstant};
  int layer{0};
  [[nodiscard]] bool operator==(const WindingPhase&) const = default;
};
/// "con 1", "smvar 1", "layer 2", "riser 3"; "constant", "spiral".
[[nodiscard]] std::string to_string(const WindingPhase& phase);

/// Everything the geometry gives at one winding angle.
struct WinchState {
  double theta{0.0};            ///< winding angle [rad]
  double radius{0.0};           ///< R [m]
  double dradius_dtheta{0.0};   ///< dR/dtheta [m/rad] (0 between the jumps of a jumpy winch)
  double l_w{0.0};              ///< free length AB = sqrt(D^2 - R^2) [m]
  double dl_w_dtheta{0.0};      ///< = -R dR/dtheta / l_w [m/rad]
  double gamma{0.0};            ///< direction of AB [rad]
  double dgamma_dtheta{0.0};    ///< = +-(dR/dtheta) / l_w, the sign of the branch [1]
  double c_theta{0.0};          ///< axial position of a multi-row winch [m] (0 otherwise)
  double dc_theta_dtheta{0.0};  ///< +-d/(2 pi) on a multi-row winch [m/rad] (0 otherwise)
  double wound_length{0.0};     ///< L_w = integral_0^theta R dtheta' [m] (negative for theta < 0)
  WindingPhase phase;
  /// Two-cylinder: the absolute sector phase psi of the tangent point and dpsi/dtheta, kept so
  /// that an evaluate() at a nearby angle can start its psi solve here (NaN for other types).
  double sector_phase{std::numeric_limits<double>::quiet_NaN()};
  double dsector_dtheta{std::numeric_limits<double>::quiet_NaN()};
};

/// A winch angle where the phase changes (or R jumps, or the axial motion reverses).
struct WindingBoundary {
  double theta{0.0};           ///< [rad]
  WindingPhase before;         ///< phase just below theta
  WindingPhase after;          ///< phase at and just above theta
  double radius_before{0.0};   ///< R just below theta [m]
  double radius_after{0.0};    ///< R at theta [m]
  double l_w_before{0.0};      ///< [m]
  double l_w_after{0.0};       ///< [m]
  bool axial_reversal{false};  ///< c_theta changes direction here (multi-row layer start)
  [[nodiscard]] bool jump() const noexcept { return radius_after != radius_before; }
};

/// One winch with its pulley, as a validated, copyable value.
class WinchGeometry {
 public:
  using Spec =
      std::variant<ConstantDrum, StandardDrum, TwoCylinderWinch, SpiralWinch, MultiRowWinch>;

  /// Validates and builds. Throws InvalidArgument on bad data: non-positive or non-finite
  /// radii, rope diameters or sizes; R~_i0 <= R_i0 or d != 2 (R~_i0 - R_i0) for the two-cylinder
  /// winch; more layers than the flanges hold; an initial layer, phase or angle outside the
  /// winding; the pulley inside the winding (D <= largest R over the range); non-finite a, b.
  WinchGeometry(const Spec& spec, const PulleyPosition& pulley);

  [[nodiscard]] WinchType type() const noexcept;
  [[nodiscard]] const Spec& spec() const noexcept { return spec_; }
  [[nodiscard]] const PulleyPosition& pulley() const noexcept { return pulley_; }
  /// D = |OB| [m].
  [[nodiscard]] double pulley_distance() const noexcept { return distance_; }

  /// Range of theta [rad]: -inf/+inf for the constant drum.
  [[nodiscard]] double theta_min() const noexcept { return theta_min_; }
  [[nodiscard]] double theta_max() const noexcept { return theta_max_; }
  /// Smallest and largest R over the range [m].
  [[nodiscard]] double min_radius() const noexcept { return radius_min_; }
  [[nodiscard]] double max_radius() const noexcept { return radius_max_; }

  /// Everything at theta. Throws InvalidArgument for theta NaN or outside the range (a slack of
  /// 1e-9 rad is clamped).
  [[nodiscard]] WinchState evaluate(double theta) const { return evaluate(theta, nullptr); }
  /// As evaluate(theta), starting the two-cylinder's inner solve from `near` (a state at a
  /// nearby angle, may be null): same result to round-off, about half the work.
  [[nodiscard]] WinchState evaluate(double theta, const WinchState* near) const;

  /// Shortcuts for evaluate(theta).radius etc.
  [[nodiscard]] double radius(double theta) const { return evaluate(theta).radius; }
  [[nodiscard]] double l_w(double theta) const { return evaluate(theta).l_w; }
  [[nodiscard]] double gamma(double theta) const { return evaluate(theta).gamma; }
  [[nodiscard]] WindingPhase phase(double theta) const { return evaluate(theta).phase; }

  /// L_w(theta) = integral_0^theta R dtheta' [m], closed form for every geometry.
  [[nodiscard]] double wound_length(double theta) const { return evaluate(theta).wound_length; }
  /// The theta with wound_length(theta) = length (monotone: R > 0). Throws InvalidArgument if the
  /// length is outside [wound_length(theta_min), wound_length(theta_max)].
  [[nodiscard]] double theta_for_wound_length(double length) const;

  /// The boundaries with from <= theta <= to, ascending (from <= to, both finite).
  [[nodiscard]] std::vector<WindingBoundary> boundaries(double from, double to) const;

 private:
  /// Per-type data derived at construction.
  struct Derived {
    double eps{0.0};             ///< two-cylinder: eps = d/2
    double psi_start{0.0};       ///< two-cylinder: absolute sector phase at theta = 0
    double asin_start{0.0};      ///< two-cylinder: asin(R(0) / D)
    double alpha_start{0.0};     ///< standard, spiral, multi-row: angle from the anchor at theta 0
    int turns_per_layer{0};      ///< multi-row N
    double integral_start{0.0};  ///< integral of R from the anchor (psi = 0) to theta = 0
    double riser_p{0.0};         ///< multi-row: P(riser_angle)
    double riser_s{0.0};         ///< multi-row: S(riser_angle)
  };

  Spec spec_;
  PulleyPosition pulley_;
  double distance_{0.0};
  double beta_{0.0};  ///< atan2(b, a)
  double sign_{1.0};  ///< +1 for kPlus, -1 for kMinus
  double theta_min_{0.0};
  double theta_max_{0.0};
  double radius_min_{0.0};
  double radius_max_{0.0};
  Derived derived_;

  friend struct WinchGeometryImpl;  // defined in winch_geometry.cpp
};

}  // namespace cdpr
