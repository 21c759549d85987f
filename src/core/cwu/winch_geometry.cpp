#include "cdpr/cwu/winch_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "../number_text.hpp"
#include "cdpr/error.hpp"

namespace cdpr {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();
// 1 - cos 30 deg: the relative drop of the layer height from section C-C to A-A (seed Fig. 23).
constexpr double kCos30Drop = 1.0 - 0.5 * std::numbers::sqrt3;
// theta within this of the range is clamped onto it (round-off of the range ends) [rad].
constexpr double kRangeSlack = 1e-9;
// Two-cylinder: |d - 2 eps| allowed, relative to d (the geometry is smooth only for d = 2 eps).
constexpr double kRopeMatchRelTol = 1e-6;

std::string num(double x) { return internal::number_text(x); }

[[noreturn]] void fail(const std::string& what) { throw InvalidArgument("WinchGeometry: " + what); }

void require_positive(const std::string& name, double x, const char* unit) {
  if (!std::isfinite(x) || !(x > 0.0)) {
    fail(name + " must be a finite number > 0 [" + unit + "], got " + num(x));
  }
}

void require_finite(const std::string& name, double x, const char* unit) {
  if (!std::isfinite(x)) fail(name + " must be finite [" + unit + "], got " + num(x));
}

// Turns of rope in one multi-row layer (drum_width / rope_diameter) beyond any real drum.
constexpr double kMaxTurnsPerLayer = 1e6;

void require_layers(const std::string& type, int layers, int initial_layer) {
  if (layers < 1) fail(type + ".layers must be >= 1, got " + std::to_string(layers));
  if (initial_layer < 0 || initial_layer >= layers) {
    fail(type + ".initial_layer must be in [0, layers - 1] = [0, " + std::to_string(layers - 1) +
         "], got " + std::to_string(initial_layer));
  }
}

// integral_0^t cos(k tau + phi) d tau = t cos(k t / 2 + phi) sinc(k t / 2), finite for k -> 0.
double integral_cos(double k, double phi, double t) {
  const double z = 0.5 * k * t;
  const double sinc = std::abs(z) < 1e-4 ? 1.0 - z * z / 6.0 : std::sin(z) / z;
  return t * std::cos(z + phi) * sinc;
}

// floor(x / period) for a layer index, nudged up by a few ulps so that an angle computed as
// (boundary - offset) + offset lands on the layer that starts there (R is right-continuous).
int layer_index(double x, double period, int layers) {
  const double nudged =
      x + 8.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(x));
  return std::clamp(static_cast<int>(std::floor(nudged / period)), 0, layers - 1);
}

// Radius part of a state: what each geometry computes before the common pulley part.
struct RadiusPart {
  double radius{0.0};
  double dradius_dtheta{0.0};
  double c_theta{0.0};
  double dc_theta_dtheta{0.0};
  double wound_length{0.0};
  WindingPhase phase;
  double sector_phase{std::numeric_limits<double>::quiet_NaN()};
  double dsector_dtheta{std::numeric_limits<double>::quiet_NaN()};
};

}  // namespace

// ---------------------------------------------------------------------------------------------
// Per-type formulas. Member of the class's friend so that they see the derived data.
struct WinchGeometryImpl {
  using Derived = WinchGeometry::Derived;

  // ---- standard drum (jumpy): alpha = angle from the anchor, layer = floor(alpha / 2 pi) ----
  static double standard_layer_radius(const StandardDrum& p, int n) {
    return p.core_radius + 0.5 * p.rope_diameter + n * p.rope_diameter;
  }
  // integral_0^alpha R.
  static double standard_integral(const StandardDrum& p, double alpha) {
    const int n = layer_index(alpha, kTwoPi, p.layers);
    const double base = p.core_radius + 0.5 * p.rope_diameter;
    const double full = kTwoPi * (n * base + p.rope_diameter * 0.5 * n * (n - 1));
    return full + standard_layer_radius(p, n) * (alpha - kTwoPi * n);
  }
  static RadiusPart standard(const StandardDrum& p, const Derived& d, double theta) {
    const double alpha = d.alpha_start + theta;
    const int n = layer_index(alpha, kTwoPi, p.layers);
    RadiusPart r;
    r.radius = standard_layer_radius(p, n);
    r.wound_length = standard_integral(p, alpha) - d.integral_start;
    r.phase = {PhaseKind::kLayer, n};
    return r;
  }

  // ---- two-cylinder: functions of the absolute sector phase psi (0 at the start of layer 0) ----
  static double con_radius(const TwoCylinderWinch& p, int n) {
    return p.small_radius + 0.5 * p.rope_diameter + n * p.rope_diameter;
  }
  struct PsiPart {
    double radius{0.0};
    double dradius_dpsi{0.0};
    double integral{0.0};  // integral_0^psi R dpsi'
    WindingPhase phase;
  };
  static PsiPart two_cylinder_at_psi(const TwoCylinderWinch& p, double eps, double psi) {
    const int n = std::clamp(static_cast<int>(std::floor(psi / kTwoPi)), 0, p.layers - 1);
    const double in_turn = psi - kTwoPi * n;  // [0, 2 pi]
    const double rc = con_radius(p, n);
    const double base = p.small_radius + 0.5 * p.rope_diameter;
    // complete turns: 2 pi R_con,m (con + smvar base) + pi eps (the smvar's mean rise) each
    const double full = kTwoPi * (n * base + p.rope_diameter * 0.5 * n * (n - 1)) + kPi * eps * n;
    PsiPart r;
    if (in_turn < kPi) {
      r.radius = rc;
      r.integral = full + rc * in_turn;
      r.phase = {PhaseKind::kCon, n};
    } else {
      const double phi = in_turn - kPi;
      r.radius = rc + eps * (1.0 - std::cos(phi));
      r.dradius_dpsi = eps * std::sin(phi);
      r.integral = full + rc * in_turn + eps * (phi - std::sin(phi));
      r.phase = {PhaseKind::kSmvar, n};
    }
    return r;
  }
  // The sector phase advances with the tangent point along the drum profile. In space the free
  // rope's normal turns with the direction of AB, gamma = beta + sign asin(R / D); winding on
  // that tangent needs the drum to turn against sign (the surface at A must move away from B),
  // so relative to the drum the tangent point advances by dtheta + dasin(R / D) on either branch:
  //   psi - psi_start = theta + asin(R / D) - asin(R(0) / D).
  // (On the kMinus branch, where gamma falls as R grows, this is the seed's psi = theta - gamma.)
  // theta(psi) is therefore explicit:
  static double two_cylinder_theta(const WinchGeometry& g, double psi) {
    const auto& p = std::get<TwoCylinderWinch>(g.spec_);
    const PsiPart s = two_cylinder_at_psi(p, g.derived_.eps, psi);
    return psi - g.derived_.psi_start - (std::asin(s.radius / g.distance_) - g.derived_.asin_start);
  }
  // Solves theta(psi) = theta for psi by Newton and returns the radius part there:
  // dtheta/dpsi = 1 - R_psi / l_w lies in [1 - eps / l_w, 1], so Newton converges from any start.
  // Without `near`, the start (the mean rise d / 2 pi per rad folded into the asin term) is within
  // about eps / l_w of the root; with it, the first-order step from the nearby state is much
  // closer. A step whose quadratic remainder c step^2 (c = |h''| / 2|h'|) is below round-off is
  // taken without a further check.
  static PsiPart two_cylinder_solve(const WinchGeometry& g, double theta, const WinchState* near,
                                    double& psi_out) {
    const auto& p = std::get<TwoCylinderWinch>(g.spec_);
    const double eps = g.derived_.eps;
    const double psi_hi = kTwoPi * p.layers;
    const double D = g.distance_;
    double psi = 0.0;
    if (near != nullptr && std::isfinite(near->sector_phase) &&
        std::isfinite(near->dsector_dtheta)) {
      psi = near->sector_phase + (theta - near->theta) * near->dsector_dtheta;
    } else {
      const double lw_start = D * std::cos(g.derived_.asin_start);
      psi = g.derived_.psi_start + theta + p.rope_diameter * theta / (kTwoPi * lw_start);
    }
    psi = std::clamp(psi, 0.0, psi_hi);
    constexpr double kRound = 2.0 * std::numeric_limits<double>::epsilon();
    PsiPart s;
    for (int it = 0; it < 60; ++it) {
      s = two_cylinder_at_psi(p, eps, psi);
      const double h =
          psi - g.derived_.psi_start - (std::asin(s.radius / D) - g.derived_.asin_start) - theta;
      const double tol = kRound * std::max(1.0, psi);
      if (std::abs(h) <= tol) break;
      const double lw = std::sqrt(D * D - s.radius * s.radius);
      const double slope = 1.0 - s.dradius_dpsi / lw;
      const double next = std::clamp(psi - h / slope, 0.0, psi_hi);
      if (next == psi) break;
      // |h''| <= eps / l_w + R eps^2 / l_w^3 (R_psipsi = eps cos phi, R_psi <= eps).
      const double c = (eps / lw + s.radius * eps * eps / (lw * lw * lw)) / (2.0 * slope);
      const double step = next - psi;
      psi = next;
      if (c * step * step <= 0.25 * tol) {
        s = two_cylinder_at_psi(p, eps, psi);
        break;
      }
    }
    psi_out = psi;
    return s;
  }
  static RadiusPart two_cylinder(const WinchGeometry& g, double theta, const WinchState* near) {
    double psi = 0.0;
    const PsiPart s = two_cylinder_solve(g, theta, near, psi);
    const double D = g.distance_;
    const double lw = std::sqrt(D * D - s.radius * s.radius);
    const double lw_start = D * std::cos(g.derived_.asin_start);  // l_w at theta = 0
    RadiusPart r;
    r.radius = s.radius;
    r.dradius_dtheta = s.dradius_dpsi / (1.0 - s.dradius_dpsi / lw);
    // integral R dtheta = integral R dpsi - integral R dR / l_w = I(psi) + l_w + C
    r.wound_length = s.integral - g.derived_.integral_start + (lw - lw_start);
    r.phase = s.phase;
    r.sector_phase = psi;
    r.dsector_dtheta = 1.0 / (1.0 - s.dradius_dpsi / lw);
    return r;
  }

  // ---- spiral ----
  static RadiusPart spiral(const SpiralWinch& p, const Derived& d, double theta) {
    const double base = p.core_radius + 0.5 * p.rope_diameter;
    const double alpha = d.alpha_start + theta;
    RadiusPart r;
    r.radius = base + p.rope_diameter * alpha / kTwoPi;
    r.dradius_dtheta = p.rope_diameter / kTwoPi;
    // integral_{alpha0}^{alpha0 + theta} R, written without cancellation
    r.wound_length =
        theta * (base + p.rope_diameter * (2.0 * d.alpha_start + theta) / (2.0 * kTwoPi));
    r.phase = {PhaseKind::kSpiral, 0};
    return r;
  }

  // ---- multi-row: f(x) = 1 - c sin^2 x = af + bf cos(2 tau + phi), x = tau - theta_cc ----
  struct MultiRowShape {
    double af{1.0 - 0.5 * kCos30Drop};
    double bf{0.5 * kCos30Drop};
    double phi{0.0};
    double omega{0.0};  // pi / riser_angle
  };
  static MultiRowShape shape(const MultiRowWinch& p) {
    MultiRowShape s;
    s.phi = -2.0 * p.section_cc_angle;
    s.omega = p.riser_angle > 0.0 ? kPi / p.riser_angle : 0.0;
    return s;
  }
  // P(t) = integral_0^t f over a layer's local angle tau (the same for every layer: the layer
  // length 2 pi N is a multiple of f's period pi).
  static double multi_row_p(const MultiRowShape& s, double t) {
    return s.af * t + s.bf * integral_cos(2.0, s.phi, t);
  }
  // S(t) = integral_0^t s(tau / riser) f, s(u) = (1 - cos(pi u)) / 2, closed form.
  static double multi_row_s(const MultiRowShape& s, double t) {
    return 0.5 * s.af * t - 0.5 * s.af * integral_cos(s.omega, 0.0, t) +
           0.5 * s.bf * integral_cos(2.0, s.phi, t) -
           0.25 * s.bf *
               (integral_cos(s.omega + 2.0, s.phi, t) + integral_cos(s.omega - 2.0, -s.phi, t));
  }
  // integral_0^alpha R from the anchor.
  static double multi_row_integral(const MultiRowWinch& p, const Derived& d, double alpha) {
    const MultiRowShape s = shape(p);
    const double layer_angle = kTwoPi * d.turns_per_layer;
    const int k = layer_index(alpha, layer_angle, p.layers);
    const double tau = alpha - k * layer_angle;
    const double riser = p.riser_angle;
    const double p_full = multi_row_p(s, layer_angle);
    // complete layers 1..k-1 each give j P(A) - P(riser) + S(riser); layer 0 gives 0
    double kappa_f = 0.0;
    if (k >= 1) {
      kappa_f = p_full * 0.5 * k * (k - 1) + (k - 1) * (d.riser_s - d.riser_p);
      if (tau < riser) {
        kappa_f += (k - 1) * multi_row_p(s, tau) + multi_row_s(s, tau);
      } else {
        kappa_f += (k - 1) * d.riser_p + d.riser_s + k * (multi_row_p(s, tau) - d.riser_p);
      }
    }
    return (p.core_radius + 0.5 * p.rope_diameter) * alpha + p.rope_diameter * kappa_f;
  }
  static RadiusPart multi_row(const MultiRowWinch& p, const Derived& d, double theta) {
    const double layer_angle = kTwoPi * d.turns_per_layer;
    const double alpha = d.alpha_start + theta;
    const int k = layer_index(alpha, layer_angle, p.layers);
    const double tau = std::max(0.0, alpha - k * layer_angle);
    const double x = alpha - p.section_cc_angle;
    const double sx = std::sin(x);
    const double f = 1.0 - kCos30Drop * sx * sx;
    const double df = -kCos30Drop * std::sin(2.0 * x);
    double kappa = k;
    double dkappa = 0.0;
    RadiusPart r;
    r.phase = {PhaseKind::kLayer, k};
    if (k >= 1 && tau < p.riser_angle) {
      const double u = tau / p.riser_angle;
      kappa = k - 1 + 0.5 * (1.0 - std::cos(kPi * u));
      dkappa = 0.5 * kPi / p.riser_angle * std::sin(kPi * u);
      r.phase = {PhaseKind::kRiser, k};
    }
    const double dd = p.rope_diameter;
    r.radius = p.core_radius + 0.5 * dd + dd * kappa * f;
    r.dradius_dtheta = dd * (dkappa * f + kappa * df);
    const double pitch = dd / kTwoPi;
    if (k % 2 == 0) {
      r.c_theta = pitch * tau;
      r.dc_theta_dtheta = pitch;
    } else {
      r.c_theta = d.turns_per_layer * dd - pitch * tau;
      r.dc_theta_dtheta = -pitch;
    }
    r.wound_length = multi_row_integral(p, d, alpha) - d.integral_start;
    return r;
  }
  static double multi_row_radius_at(const MultiRowWinch& p, double alpha, double kappa) {
    const double sx = std::sin(alpha - p.section_cc_angle);
    return p.core_radius + 0.5 * p.rope_diameter +
           p.rope_diameter * kappa * (1.0 - kCos30Drop * sx * sx);
  }

  static RadiusPart radius_part(const WinchGeometry& g, double theta, const WinchState* near) {
    return std::visit(
        [&](const auto& p) -> RadiusPart {
          using T = std::decay_t<decltype(p)>;
          if constexpr (std::is_same_v<T, ConstantDrum>) {
            RadiusPart r;
            r.radius = p.radius;
            r.wound_length = p.radius * theta;
            r.phase = {PhaseKind::kConstant, 0};
            return r;
          } else if constexpr (std::is_same_v<T, StandardDrum>) {
            return standard(p, g.derived_, theta);
          } else if constexpr (std::is_same_v<T, TwoCylinderWinch>) {
            return two_cylinder(g, theta, near);
          } else if constexpr (std::is_same_v<T, SpiralWinch>) {
            return spiral(p, g.derived_, theta);
          } else {
            return multi_row(p, g.derived_, theta);
          }
        },
        g.spec_);
  }

  static double l_w(const WinchGeometry& g, double radius) {
    return std::sqrt(g.distance_ * g.distance_ - radius * radius);
  }

  // ---- construction: validation and derived data per type ----
  static void build(WinchGeometry& g, const ConstantDrum& p) {
    require_positive("constant_drum.radius", p.radius, "m");
    g.theta_min_ = -kInf;
    g.theta_max_ = kInf;
    g.radius_min_ = g.radius_max_ = p.radius;
  }
  static void build(WinchGeometry& g, const StandardDrum& p) {
    require_positive("standard_drum.core_radius", p.core_radius, "m");
    require_positive("standard_drum.rope_diameter", p.rope_diameter, "m");
    require_layers("standard_drum", p.layers, p.initial_layer);
    if (!std::isfinite(p.jump_angle) || !(p.jump_angle > 0.0) || p.jump_angle > kTwoPi) {
      fail("standard_drum.jump_angle must be in (0, 2 pi] [rad], got " + num(p.jump_angle));
    }
    Derived& d = g.derived_;
    d.alpha_start = kTwoPi * (p.initial_layer + 1) - p.jump_angle;
    d.integral_start = standard_integral(p, d.alpha_start);
    g.theta_min_ = -d.alpha_start;
    g.theta_max_ = kTwoPi * p.layers - d.alpha_start;
    g.radius_min_ = standard_layer_radius(p, 0);
    g.radius_max_ = standard_layer_radius(p, p.layers - 1);
  }
  static void build(WinchGeometry& g, const TwoCylinderWinch& p) {
    require_positive("two_cylinder.small_radius (R_i0)", p.small_radius, "m");
    require_positive("two_cylinder.large_radius (R~_i0)", p.large_radius, "m");
    require_positive("two_cylinder.rope_diameter", p.rope_diameter, "m");
    if (!(p.large_radius > p.small_radius)) {
      fail("two_cylinder.large_radius (R~_i0) = " + num(p.large_radius) +
           " m must exceed small_radius (R_i0) = " + num(p.small_radius) +
           " m: the second half-cylinder is the larger one (seed Fig. 19b)");
    }
    const double eps = p.large_radius - p.small_radius;
    if (std::abs(p.rope_diameter - 2.0 * eps) > kRopeMatchRelTol * p.rope_diameter) {
      fail("two_cylinder.rope_diameter = " + num(p.rope_diameter) +
           " m must equal 2 (large_radius - small_radius) = " + num(2.0 * eps) +
           " m: the winding is smooth only when the rope fills the step (models.md sec. 6); "
           "use a standard_drum for jumpy winding");
    }
    require_layers("two_cylinder", p.layers, p.initial_layer);
    if (!std::isfinite(p.initial_phase) || p.initial_phase < 0.0 || !(p.initial_phase < kTwoPi)) {
      fail(
          "two_cylinder.initial_phase must be in [0, 2 pi) [rad] ([0, pi) con, [pi, 2 pi) "
          "smvar), got " +
          num(p.initial_phase));
    }
    g.radius_min_ = con_radius(p, 0);
    g.radius_max_ = con_radius(p, p.layers);  // end of the last smvar
  }
  static void finish(WinchGeometry& g, const TwoCylinderWinch& p) {
    Derived& d = g.derived_;
    d.eps = 0.5 * p.rope_diameter;
    d.psi_start = kTwoPi * p.initial_layer + p.initial_phase;
    const PsiPart s = two_cylinder_at_psi(p, d.eps, d.psi_start);
    d.asin_start = std::asin(s.radius / g.distance_);
    d.integral_start = s.integral;
    g.theta_min_ = two_cylinder_theta(g, 0.0);
    g.theta_max_ = two_cylinder_theta(g, kTwoPi * p.layers);
  }
  static void build(WinchGeometry& g, const SpiralWinch& p) {
    require_positive("spiral.core_radius", p.core_radius, "m");
    require_positive("spiral.rope_diameter", p.rope_diameter, "m");
    require_positive("spiral.turns", p.turns, "1");
    const double alpha_max = kTwoPi * p.turns;
    if (!std::isfinite(p.initial_angle) || p.initial_angle < 0.0 || p.initial_angle > alpha_max) {
      fail("spiral.initial_angle must be in [0, 2 pi turns] = [0, " + num(alpha_max) +
           "] [rad], got " + num(p.initial_angle));
    }
    g.derived_.alpha_start = p.initial_angle;
    g.theta_min_ = -p.initial_angle;
    g.theta_max_ = alpha_max - p.initial_angle;
    g.radius_min_ = p.core_radius + 0.5 * p.rope_diameter;
    g.radius_max_ = g.radius_min_ + p.rope_diameter * p.turns;
  }
  static void build(WinchGeometry& g, const MultiRowWinch& p) {
    require_positive("multi_row.core_radius", p.core_radius, "m");
    require_positive("multi_row.rope_diameter", p.rope_diameter, "m");
    require_positive("multi_row.drum_width", p.drum_width, "m");
    require_positive("multi_row.flange_height", p.flange_height, "m");
    require_finite("multi_row.section_cc_angle", p.section_cc_angle, "rad");
    if (p.layers < 1) fail("multi_row.layers must be >= 1, got " + std::to_string(p.layers));
    const double turns = std::floor(p.drum_width / p.rope_diameter * (1.0 + 1e-12));
    if (turns < 1.0) {
      fail("multi_row.drum_width = " + num(p.drum_width) +
           " m holds no turn of the rope: it must be >= rope_diameter = " + num(p.rope_diameter) +
           " m");
    }
    // turns_per_layer is an int: a wider ratio would overflow the conversion (undefined)
    if (turns > kMaxTurnsPerLayer) {
      fail("multi_row.drum_width / rope_diameter = " + num(p.drum_width / p.rope_diameter) +
           " turns per layer, more than the " + num(kMaxTurnsPerLayer) + " supported");
    }
    if (p.layers * p.rope_diameter > p.flange_height * (1.0 + 1e-12)) {
      fail("multi_row.layers = " + std::to_string(p.layers) +
           " need layers * rope_diameter = " + num(p.layers * p.rope_diameter) +
           " m, more than flange_height = " + num(p.flange_height) + " m holds (at most " +
           std::to_string(static_cast<long>(std::floor(p.flange_height / p.rope_diameter))) +
           " layers)");
    }
    Derived& d = g.derived_;
    d.turns_per_layer = static_cast<int>(turns);
    const double layer_angle = kTwoPi * d.turns_per_layer;
    if (!std::isfinite(p.riser_angle) || p.riser_angle < 0.0 || !(p.riser_angle < layer_angle)) {
      fail("multi_row.riser_angle must be in [0, 2 pi N) = [0, " + num(layer_angle) +
           ") [rad] with N = " + std::to_string(d.turns_per_layer) + " turns per layer, got " +
           num(p.riser_angle));
    }
    const double alpha_max = layer_angle * p.layers;
    if (!std::isfinite(p.initial_angle) || p.initial_angle < 0.0 || p.initial_angle > alpha_max) {
      fail("multi_row.initial_angle must be in [0, 2 pi N layers] = [0, " + num(alpha_max) +
           "] [rad], got " + num(p.initial_angle));
    }
    const MultiRowShape s = shape(p);
    d.riser_p = multi_row_p(s, p.riser_angle);
    d.riser_s = multi_row_s(s, p.riser_angle);
    d.alpha_start = p.initial_angle;
    d.integral_start = multi_row_integral(p, d, p.initial_angle);
    g.theta_min_ = -p.initial_angle;
    g.theta_max_ = alpha_max - p.initial_angle;
    g.radius_min_ = p.core_radius + 0.5 * p.rope_diameter;
    g.radius_max_ = g.radius_min_ + (p.layers - 1) * p.rope_diameter;
  }

  // ---- boundaries ----
  static void add_boundary(const WinchGeometry& g, std::vector<WindingBoundary>& out, double theta,
                           WindingPhase before, WindingPhase after, double r_before, double r_after,
                           bool reversal) {
    WindingBoundary b;
    b.theta = theta;
    b.before = before;
    b.after = after;
    b.radius_before = r_before;
    b.radius_after = r_after;
    b.l_w_before = l_w(g, r_before);
    b.l_w_after = l_w(g, r_after);
    b.axial_reversal = reversal;
    out.push_back(b);
  }
  static std::vector<WindingBoundary> boundaries(const WinchGeometry& g, double from, double to) {
    std::vector<WindingBoundary> out;
    std::visit(
        [&](const auto& p) {
          using T = std::decay_t<decltype(p)>;
          if constexpr (std::is_same_v<T, StandardDrum>) {
            for (int k = 1; k < p.layers; ++k) {
              const double theta = kTwoPi * k - g.derived_.alpha_start;
              if (theta < from || theta > to) continue;
              add_boundary(g, out, theta, {PhaseKind::kLayer, k - 1}, {PhaseKind::kLayer, k},
                           standard_layer_radius(p, k - 1), standard_layer_radius(p, k), false);
            }
          } else if constexpr (std::is_same_v<T, TwoCylinderWinch>) {
            for (int k = 1; k < 2 * p.layers; ++k) {
              const double theta = two_cylinder_theta(g, kPi * k);
              if (theta < from || theta > to) continue;
              const int n = k / 2;
              const double r = con_radius(p, n);  // R is continuous at both kinds of boundary
              if (k % 2 == 1) {
                add_boundary(g, out, theta, {PhaseKind::kCon, n}, {PhaseKind::kSmvar, n}, r, r,
                             false);
              } else {
                add_boundary(g, out, theta, {PhaseKind::kSmvar, n - 1}, {PhaseKind::kCon, n}, r, r,
                             false);
              }
            }
          } else if constexpr (std::is_same_v<T, MultiRowWinch>) {
            const double layer_angle = kTwoPi * g.derived_.turns_per_layer;
            for (int k = 1; k < p.layers; ++k) {
              const double alpha = layer_angle * k;
              const double theta = alpha - g.derived_.alpha_start;
              const double r_before = multi_row_radius_at(p, alpha, k - 1);
              if (theta >= from && theta <= to) {
                if (p.riser_angle > 0.0) {
                  add_boundary(g, out, theta, {PhaseKind::kLayer, k - 1}, {PhaseKind::kRiser, k},
                               r_before, r_before, true);
                } else {
                  add_boundary(g, out, theta, {PhaseKind::kLayer, k - 1}, {PhaseKind::kLayer, k},
                               r_before, multi_row_radius_at(p, alpha, k), true);
                }
              }
              const double theta_end = theta + p.riser_angle;
              if (p.riser_angle > 0.0 && theta_end >= from && theta_end <= to) {
                const double r = multi_row_radius_at(p, alpha + p.riser_angle, k);
                add_boundary(g, out, theta_end, {PhaseKind::kRiser, k}, {PhaseKind::kLayer, k}, r,
                             r, false);
              }
            }
          }
        },
        g.spec_);
    return out;
  }
};

// ---------------------------------------------------------------------------------------------

std::string to_string(WinchType type) {
  switch (type) {
    case WinchType::kConstantDrum:
      return "constant_drum";
    case WinchType::kStandardDrum:
      return "standard_drum";
    case WinchType::kTwoCylinder:
      return "two_cylinder";
    case WinchType::kSpiral:
      return "spiral";
    case WinchType::kMultiRow:
      return "multi_row";
  }
  return "unknown";
}

std::string to_string(PhaseKind kind) {
  switch (kind) {
    case PhaseKind::kConstant:
      return "constant";
    case PhaseKind::kLayer:
      return "layer";
    case PhaseKind::kCon:
      return "con";
    case PhaseKind::kSmvar:
      return "smvar";
    case PhaseKind::kSpiral:
      return "spiral";
    case PhaseKind::kRiser:
      return "riser";
  }
  return "unknown";
}

std::string to_string(const WindingPhase& phase) {
  if (phase.kind == PhaseKind::kConstant || phase.kind == PhaseKind::kSpiral) {
    return to_string(phase.kind);
  }
  return to_string(phase.kind) + " " + std::to_string(phase.layer);
}

WinchGeometry::WinchGeometry(const Spec& spec, const PulleyPosition& pulley)
    : spec_(spec), pulley_(pulley) {
  require_finite("pulley.a", pulley.a, "m");
  require_finite("pulley.b", pulley.b, "m");
  distance_ = std::hypot(pulley.a, pulley.b);
  beta_ = std::atan2(pulley.b, pulley.a);
  sign_ = pulley.branch == TangentBranch::kPlus ? 1.0 : -1.0;
  std::visit([&](const auto& p) { WinchGeometryImpl::build(*this, p); }, spec_);
  if (!(distance_ > radius_max_)) {
    fail("the pulley point B at (a, b) = (" + num(pulley.a) + ", " + num(pulley.b) +
         ") m, D = " + num(distance_) +
         " m, lies inside the winding: D must exceed the largest "
         "winding radius over the range, " +
         num(radius_max_) + " m (" + to_string(type()) + ")");
  }
  if (const auto* p = std::get_if<TwoCylinderWinch>(&spec_)) WinchGeometryImpl::finish(*this, *p);
}

WinchType WinchGeometry::type() const noexcept { return static_cast<WinchType>(spec_.index()); }

WinchState WinchGeometry::evaluate(double theta, const WinchState* near) const {
  if (std::isnan(theta) || theta < theta_min_ - kRangeSlack || theta > theta_max_ + kRangeSlack) {
    fail("theta = " + num(theta) + " rad is outside the " + to_string(type()) + " winch's range [" +
         num(theta_min_) + ", " + num(theta_max_) + "] rad (empty to full)");
  }
  theta = std::clamp(theta, theta_min_, theta_max_);
  const RadiusPart r = WinchGeometryImpl::radius_part(*this, theta, near);
  WinchState s;
  s.theta = theta;
  s.radius = r.radius;
  s.dradius_dtheta = r.dradius_dtheta;
  s.l_w = WinchGeometryImpl::l_w(*this, r.radius);
  s.dl_w_dtheta = -r.radius * r.dradius_dtheta / s.l_w;
  s.gamma = beta_ + sign_ * std::asin(r.radius / distance_);
  s.dgamma_dtheta = sign_ * r.dradius_dtheta / s.l_w;
  s.c_theta = r.c_theta;
  s.dc_theta_dtheta = r.dc_theta_dtheta;
  s.wound_length = r.wound_length;
  s.phase = r.phase;
  s.sector_phase = r.sector_phase;
  s.dsector_dtheta = r.dsector_dtheta;
  return s;
}

double WinchGeometry::theta_for_wound_length(double length) const {
  if (const auto* p = std::get_if<ConstantDrum>(&spec_)) {
    if (!std::isfinite(length)) fail("wound length must be finite [m], got " + num(length));
    return length / p->radius;
  }
  const double lo_len = wound_length(theta_min_);
  const double hi_len = wound_length(theta_max_);
  if (!(length >= lo_len && length <= hi_len)) {
    fail("wound length " + num(length) + " m is outside the winch's range [" + num(lo_len) + ", " +
         num(hi_len) + "] m");
  }
  // Safeguarded Newton on the increasing L_w (dL_w/dtheta = R >= min_radius() > 0).
  double lo = theta_min_;
  double hi = theta_max_;
  double x = std::clamp(length / radius_min_, lo, hi);
  for (int it = 0; it < 200; ++it) {
    const WinchState s = evaluate(x);
    const double r = s.wound_length - length;
    if (r == 0.0) return x;
    if (r < 0.0) {
      lo = x;
    } else {
      hi = x;
    }
    double next = x - r / s.radius;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - x) <=
            2.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(x)) ||
        hi - lo <= 2.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(x))) {
      return next;
    }
    x = next;
  }
  return x;
}

std::vector<WindingBoundary> WinchGeometry::boundaries(double from, double to) const {
  if (std::isnan(from) || std::isnan(to) || from > to) {
    fail("boundaries(from, to) needs from <= to, got [" + num(from) + ", " + num(to) + "]");
  }
  return WinchGeometryImpl::boundaries(*this, from, to);
}

}  // namespace cdpr
