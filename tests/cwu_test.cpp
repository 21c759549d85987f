// CWU winches (seed sec. 3, models.md sec. 6): continuity where the seed says smooth and the jump
// where it says jumpy, derivatives against finite differences, the wound length against
// quadrature, the three kinematic forms (exact, physical, seed_literal) on constructed cases
// and on the seed's CWUSOFT case, the power balance, and the rejection of bad input.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cdpr/cwu/cwu_kinematics.hpp"
#include "cdpr/cwu/winch_geometry.hpp"
#include "cdpr/error.hpp"
#include "cdpr/trajectory/trajectory.hpp"

namespace cdpr {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

PulleyPosition seed_pulley() { return {0.147, 0.045, TangentBranch::kPlus}; }

// The seed's two-cylinder winch (R_i0 = 13.6 mm, R~_i0 = 14 mm, d = 0.8 mm), 6 layers, starting
// a third of the way into the con sector of layer 1.
TwoCylinderWinch seed_two_cylinder() {
  TwoCylinderWinch w;
  w.small_radius = 0.0136;
  w.large_radius = 0.014;
  w.rope_diameter = 0.0008;
  w.layers = 6;
  w.initial_layer = 1;
  w.initial_phase = 1.0;
  return w;
}

SpiralWinch test_spiral() {
  SpiralWinch w;
  w.core_radius = 0.012;
  w.rope_diameter = 0.001;
  w.turns = 12.0;
  w.initial_angle = 7.0;
  return w;
}

MultiRowWinch test_multi_row(double riser = kPi / 2.0) {
  MultiRowWinch w;
  w.core_radius = 0.02;
  w.rope_diameter = 0.002;
  w.drum_width = 0.0061;  // N = 3 turns per layer
  w.flange_height = 0.01;
  w.layers = 4;
  w.initial_angle = 2.5;
  w.section_cc_angle = 0.3;
  w.riser_angle = riser;
  return w;
}

StandardDrum test_standard_drum() {
  StandardDrum w;
  w.core_radius = 0.015;
  w.rope_diameter = 0.001;
  w.layers = 6;
  w.initial_layer = 2;
  w.jump_angle = 1.3;
  return w;
}

// The geometries whose winding the seed calls smooth.
std::vector<WinchGeometry> smooth_geometries() {
  std::vector<WinchGeometry> out;
  out.emplace_back(seed_two_cylinder(), seed_pulley());
  out.emplace_back(seed_two_cylinder(), PulleyPosition{0.147, 0.045, TangentBranch::kMinus});
  out.emplace_back(test_spiral(), seed_pulley());
  out.emplace_back(test_multi_row(), PulleyPosition{0.3, -0.1, TangentBranch::kPlus});
  return out;
}

// Vertical lift (or lowering) from y0 by `length` with a trapezoid.
Trajectory vertical_line(double y0, double length, double v_max, double accel_time) {
  return Trajectory::trapezoid_line(Vec3(0.0, y0, 0.0), Vec3(0.0, y0 + length, 0.0), v_max,
                                    TrapezoidTiming{accel_time, 0.0});
}

// ------------------------------------------------------------------------------------------
// Continuity and jumps

// Scanning the whole range in steps h: |dR| <= max|R'| h (no jump), and l_w, gamma follow, for
// every geometry the seed calls smooth (two-cylinder with d = 2 eps, spiral, multi-row).
TEST(CwuGeometry, SmoothWindingsHaveNoJumps) {
  for (const WinchGeometry& g : smooth_geometries()) {
    SCOPED_TRACE(to_string(g.type()));
    const double h = 5e-4;
    const double lo = g.theta_min();
    const double hi = g.theta_max();
    const auto n = static_cast<int>((hi - lo) / h);
    WinchState prev = g.evaluate(lo);
    double max_slope = 0.0;
    for (int k = 0; k <= n; ++k)
      max_slope = std::max(max_slope, std::abs(g.evaluate(lo + k * h).dradius_dtheta));
    for (int k = 1; k <= n; ++k) {
      const WinchState s = g.evaluate(lo + k * h);
      const double dr = std::abs(s.radius - prev.radius);
      ASSERT_LE(dr, 1.01 * max_slope * h + 1e-15) << "theta = " << s.theta;
      ASSERT_LE(std::abs(s.l_w - prev.l_w), 1.01 * s.radius / s.l_w * dr + 1e-15);
      ASSERT_LE(std::abs(s.gamma - prev.gamma), 1.01 * dr / s.l_w + 1e-15);
      ASSERT_LE(std::abs(s.wound_length - prev.wound_length),
                1.01 * std::max(s.radius, prev.radius) * h);
      prev = s;
    }
    for (const WindingBoundary& b : g.boundaries(lo, hi)) EXPECT_FALSE(b.jump()) << b.theta;
  }
}

// Two-cylinder: R = R_con,n = r1 + d/2 + n d on the whole con sector (R, l_w, gamma constant),
// rising in smvar by exactly d to the next layer's con value; con and smvar alternate, each pi
// long in the sector phase (a little more than pi in theta: gamma grows in smvar).
TEST(CwuGeometry, TwoCylinderConAndSmvarSectors) {
  const TwoCylinderWinch w = seed_two_cylinder();
  const WinchGeometry g(w, seed_pulley());
  const double d = w.rope_diameter;
  const std::vector<WindingBoundary> bounds = g.boundaries(g.theta_min(), g.theta_max());
  ASSERT_EQ(bounds.size(), static_cast<std::size_t>(2 * w.layers - 1));
  for (std::size_t i = 0; i < bounds.size(); ++i) {
    const WindingBoundary& b = bounds[i];
    const double next = i + 1 < bounds.size() ? bounds[i + 1].theta : g.theta_max();
    const double mid = 0.5 * (b.theta + next);
    const WinchState s = g.evaluate(mid);
    EXPECT_EQ(s.phase, b.after);
    if (b.after.kind == PhaseKind::kCon) {
      const double r_con = w.small_radius + 0.5 * d + b.after.layer * d;
      EXPECT_DOUBLE_EQ(s.radius, r_con);
      EXPECT_EQ(s.dradius_dtheta, 0.0);
      EXPECT_EQ(s.dl_w_dtheta, 0.0);
      EXPECT_EQ(s.dgamma_dtheta, 0.0);
      EXPECT_NEAR(next - b.theta, kPi, 1e-12);  // gamma constant: the sector is pi long
      EXPECT_NEAR(g.radius(next - 1e-9), r_con, 1e-12);
    } else {
      ASSERT_EQ(b.after.kind, PhaseKind::kSmvar);
      EXPECT_GT(s.dradius_dtheta, 0.0);  // R rises, l_w falls (seed sec. 3.6)
      EXPECT_LT(s.dl_w_dtheta, 0.0);
      const double r_con = w.small_radius + 0.5 * d + b.after.layer * d;
      EXPECT_NEAR(g.radius(b.theta), r_con, 1e-15);
      EXPECT_NEAR(g.radius(next), r_con + d, 1e-15);  // one layer up per turn
      // the tangent point runs ahead as R grows: the sector is pi - (asin(R_con+d / D) -
      // asin(R_con / D)) of theta long (= pi + delta gamma on the kMinus branch, the seed's rule)
      const double dasin =
          std::asin((r_con + d) / g.pulley_distance()) - std::asin(r_con / g.pulley_distance());
      EXPECT_NEAR(next - b.theta, kPi - dasin, 1e-12);
      // models.md: R = R_con + eps (1 - cos phi), phi the angle into the sector, reached at
      // theta = theta_b + phi - (asin(R / D) - asin(R_con / D))
      for (double phi : {0.3, 1.2, 2.9}) {
        const double r_phi = r_con + 0.5 * d * (1.0 - std::cos(phi));
        const double theta =
            b.theta + phi -
            (std::asin(r_phi / g.pulley_distance()) - std::asin(r_con / g.pulley_distance()));
        const double l_w = std::sqrt(std::pow(g.pulley_distance(), 2) - r_phi * r_phi);
        EXPECT_NEAR(g.radius(theta), r_phi, 1e-15);
        EXPECT_NEAR(g.evaluate(theta).dradius_dtheta,
                    0.5 * d * std::sin(phi) / (1.0 - 0.5 * d * std::sin(phi) / l_w), 1e-15);
      }
    }
  }
  // theta = 0 sits at initial_phase = 1 rad into the con sector of layer 1
  EXPECT_EQ(g.phase(0.0), (WindingPhase{PhaseKind::kCon, 1}));
  EXPECT_NEAR(bounds[2].theta, kPi - 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(g.radius(0.0), 0.0148);
}

// The smvar radius against an independent construction: the drum turns (against the branch
// sign, so that it winds), body 2's layer circle (O2, rho = R_con + eps) turns with it, and the
// true tangent from B to that circle has the distance R from O that the geometry gives, on both
// tangent branches.
// The warm start of the psi solve (a nearby state) changes the work, not the result: near
// states a small step away, across sector boundaries, and whole layers away.
TEST(CwuGeometry, TwoCylinderWarmStartGivesTheColdResult) {
  const WinchGeometry g(seed_two_cylinder(), {0.147, 0.045, TangentBranch::kPlus});
  const WinchGeometry gm(seed_two_cylinder(), {0.147, 0.045, TangentBranch::kMinus});
  for (const WinchGeometry* geo : {&g, &gm}) {
    const double lo = geo->theta_min();
    const double hi = geo->theta_max();
    for (const double offset : {1e-6, 4e-3, 0.3, -0.3, 2.0 * kPi, -9.0}) {
      for (int k = 0; k <= 400; ++k) {
        const double theta = lo + (hi - lo) * k / 400.0;
        const double from = std::clamp(theta + offset, lo, hi);
        const WinchState near = geo->evaluate(from);
        ASSERT_TRUE(std::isfinite(near.sector_phase));
        const WinchState cold = geo->evaluate(theta);
        const WinchState warm = geo->evaluate(theta, &near);
        const double tol = 1e-14 * std::max(1.0, std::abs(theta));
        EXPECT_NEAR(warm.radius, cold.radius, 1e-15) << theta << " from " << from;
        EXPECT_NEAR(warm.dradius_dtheta, cold.dradius_dtheta, 1e-13) << theta;
        EXPECT_NEAR(warm.wound_length, cold.wound_length, tol) << theta;
        EXPECT_NEAR(warm.sector_phase, cold.sector_phase, tol) << theta;
        EXPECT_EQ(warm.phase, cold.phase) << theta;
      }
    }
  }
  // Other winch types carry no sector phase; a hint is ignored.
  const WinchGeometry spiral(test_spiral(), seed_pulley());
  EXPECT_TRUE(std::isnan(spiral.evaluate(1.0).sector_phase));
}

TEST(CwuGeometry, TwoCylinderSmvarRadiusIsTheExactMomentArm) {
  for (TangentBranch branch : {TangentBranch::kPlus, TangentBranch::kMinus}) {
    const PulleyPosition pulley{0.147, 0.045, branch};
    const TwoCylinderWinch w = seed_two_cylinder();
    const WinchGeometry g(w, pulley);
    const double sign = branch == TangentBranch::kPlus ? 1.0 : -1.0;
    const double eps = 0.5 * w.rope_diameter;
    const Eigen::Vector2d B(pulley.a, pulley.b);
    const double D = B.norm();
    const double beta = std::atan2(B.y(), B.x());
    const std::vector<WindingBoundary> bounds = g.boundaries(g.theta_min(), g.theta_max());
    int checked = 0;
    for (std::size_t i = 0; i + 1 < bounds.size(); ++i) {
      if (bounds[i].after.kind != PhaseKind::kSmvar) continue;
      const double theta_b = bounds[i].theta;
      const double theta_e = bounds[i + 1].theta;
      const double r_con = bounds[i].radius_after;
      const double rho = r_con + eps;
      // at the sector start the normal of the free rope points along the smooth junction
      const double g_b = beta + sign * std::asin(r_con / D);
      const Eigen::Vector2d u_b(std::cos(g_b), std::sin(g_b));
      const Eigen::Vector2d n_b = (B - B.dot(u_b) * u_b).normalized();
      for (int k = 1; k < 50; ++k) {
        const double theta = theta_b + (theta_e - theta_b) * k / 50.0;
        const double turn = -sign * (theta - theta_b);  // the drum's rotation
        const Eigen::Vector2d e(std::cos(turn) * n_b.x() - std::sin(turn) * n_b.y(),
                                std::sin(turn) * n_b.x() + std::cos(turn) * n_b.y());
        const Eigen::Vector2d o2 = -eps * e;
        const Eigen::Vector2d to_b = B - o2;
        const double dir = std::atan2(to_b.y(), to_b.x()) + sign * std::asin(rho / to_b.norm());
        const double arm = std::abs(B.x() * std::sin(dir) - B.y() * std::cos(dir));
        ASSERT_NEAR(g.radius(theta), arm, 1e-14) << "theta = " << theta;
        ++checked;
      }
    }
    EXPECT_GT(checked, 100);
  }
}

// Standard drum ("jumpy", seed Fig. 18): R constant between jumps, dR/dtheta = 0 there, and R
// jumps by exactly d once per revolution, at jump_angle + 2 pi k.
TEST(CwuGeometry, StandardDrumJumpsByOneRopeDiameterPerTurn) {
  const StandardDrum w = test_standard_drum();
  const WinchGeometry g(w, seed_pulley());
  const std::vector<WindingBoundary> bounds = g.boundaries(g.theta_min(), g.theta_max());
  ASSERT_EQ(bounds.size(), static_cast<std::size_t>(w.layers - 1));
  for (std::size_t i = 0; i < bounds.size(); ++i) {
    const WindingBoundary& b = bounds[i];
    EXPECT_TRUE(b.jump());
    EXPECT_NEAR(b.radius_after - b.radius_before, w.rope_diameter, 1e-15);
    EXPECT_NEAR(g.radius(b.theta + 1e-9) - g.radius(b.theta - 1e-9), w.rope_diameter, 1e-15);
    EXPECT_NEAR(b.l_w_after - b.l_w_before, g.l_w(b.theta + 1e-9) - g.l_w(b.theta - 1e-9), 1e-15);
    EXPECT_LT(b.l_w_after, b.l_w_before);
    if (i > 0) {
      EXPECT_NEAR(b.theta - bounds[i - 1].theta, kTwoPi, 1e-12);
    }
  }
  EXPECT_NEAR(bounds[static_cast<std::size_t>(w.initial_layer)].theta, w.jump_angle, 1e-12);
  // scan: exactly one jump (of d) per revolution, nothing in between
  const double h = 1e-3;
  int jumps = 0;
  double prev = g.radius(g.theta_min());
  for (double theta = g.theta_min() + h; theta <= g.theta_max(); theta += h) {
    const WinchState s = g.evaluate(theta);
    EXPECT_EQ(s.dradius_dtheta, 0.0);
    const double dr = s.radius - prev;
    if (dr != 0.0) {
      EXPECT_NEAR(dr, w.rope_diameter, 1e-15) << theta;
      ++jumps;
    }
    prev = s.radius;
  }
  EXPECT_EQ(jumps, w.layers - 1);
  EXPECT_DOUBLE_EQ(g.radius(0.0), w.core_radius + 0.5 * w.rope_diameter + 2 * w.rope_diameter);
}

// Multi-row winch: layer 0 constant R0 + d/2; layer k: R0 + d/2 + k d at C-C and + k d cos 30 deg
// 90 deg later (A-A); c_theta = d alpha / 2 pi on layer 0 (eq. 28), a continuous zigzag in
// [0, N d] reversing at every layer change; riser_angle = 0 gives a jump instead.
TEST(CwuGeometry, MultiRowLayersSectionsAndAxialTravel) {
  const MultiRowWinch w = test_multi_row();
  const WinchGeometry g(w, PulleyPosition{0.3, -0.1, TangentBranch::kPlus});
  const double d = w.rope_diameter;
  const double base = w.core_radius + 0.5 * d;
  const int n_turns = 3;
  const double layer = kTwoPi * n_turns;
  auto theta_of = [&](double alpha) { return alpha - w.initial_angle; };
  EXPECT_DOUBLE_EQ(g.radius(theta_of(1.0)), base);
  EXPECT_EQ(g.evaluate(theta_of(1.0)).dradius_dtheta, 0.0);
  EXPECT_EQ(g.phase(theta_of(1.0)), (WindingPhase{PhaseKind::kLayer, 0}));
  for (int k = 1; k < w.layers; ++k) {
    // a C-C section past the riser of layer k
    const double alpha_cc = k * layer + w.section_cc_angle + kTwoPi;
    EXPECT_NEAR(g.radius(theta_of(alpha_cc)), base + k * d, 1e-15);
    EXPECT_NEAR(g.radius(theta_of(alpha_cc + kPi / 2.0)), base + k * d * std::cos(kPi / 6.0),
                1e-15);
    EXPECT_EQ(g.phase(theta_of(alpha_cc)), (WindingPhase{PhaseKind::kLayer, k}));
    EXPECT_EQ(g.phase(theta_of(k * layer + 0.5 * w.riser_angle)),
              (WindingPhase{PhaseKind::kRiser, k}));
  }
  // axial travel
  for (double alpha = 0.0; alpha <= layer * w.layers; alpha += 0.01) {
    const WinchState s = g.evaluate(theta_of(alpha));
    const int k = std::min(static_cast<int>(alpha / layer), w.layers - 1);
    const double tau = alpha - k * layer;
    const double expected = k % 2 == 0 ? d * tau / kTwoPi : n_turns * d - d * tau / kTwoPi;
    ASSERT_NEAR(s.c_theta, expected, 1e-15) << alpha;
    ASSERT_GE(s.c_theta, -1e-15);
    ASSERT_LE(s.c_theta, n_turns * d + 1e-15);
    ASSERT_NEAR(std::abs(s.dc_theta_dtheta), d / kTwoPi, 1e-18);
  }
  const std::vector<WindingBoundary> bounds = g.boundaries(g.theta_min(), g.theta_max());
  ASSERT_EQ(bounds.size(), static_cast<std::size_t>(2 * (w.layers - 1)));
  int reversals = 0;
  for (const WindingBoundary& b : bounds) reversals += b.axial_reversal ? 1 : 0;
  EXPECT_EQ(reversals, w.layers - 1);

  // without a riser, R jumps by d f(alpha) at each layer start
  const WinchGeometry jumpy(test_multi_row(0.0), PulleyPosition{0.3, -0.1, TangentBranch::kPlus});
  const std::vector<WindingBoundary> jb = jumpy.boundaries(jumpy.theta_min(), jumpy.theta_max());
  ASSERT_EQ(jb.size(), static_cast<std::size_t>(w.layers - 1));
  for (const WindingBoundary& b : jb) {
    EXPECT_TRUE(b.jump());
    EXPECT_TRUE(b.axial_reversal);
    EXPECT_GT(b.radius_after - b.radius_before, d * std::cos(kPi / 6.0) - 1e-15);
    EXPECT_LE(b.radius_after - b.radius_before, d + 1e-15);
  }
}

TEST(CwuGeometry, ConstantDrumIsConstant) {
  const WinchGeometry g(ConstantDrum{0.02}, seed_pulley());
  EXPECT_EQ(g.type(), WinchType::kConstantDrum);
  EXPECT_TRUE(std::isinf(g.theta_min()));
  EXPECT_TRUE(std::isinf(g.theta_max()));
  const double D = std::hypot(0.147, 0.045);
  for (double theta : {-100.0, 0.0, 3.0, 1e4}) {
    const WinchState s = g.evaluate(theta);
    EXPECT_EQ(s.radius, 0.02);
    EXPECT_EQ(s.dradius_dtheta, 0.0);
    EXPECT_DOUBLE_EQ(s.l_w, std::sqrt(D * D - 0.02 * 0.02));
    EXPECT_DOUBLE_EQ(s.gamma, std::atan2(0.045, 0.147) + std::asin(0.02 / D));
    EXPECT_DOUBLE_EQ(s.wound_length, 0.02 * theta);
  }
  EXPECT_TRUE(g.boundaries(-10.0, 10.0).empty());
  EXPECT_DOUBLE_EQ(g.theta_for_wound_length(0.5), 25.0);
}

// ------------------------------------------------------------------------------------------
// Derivatives and the wound length

// dR/dtheta, dl_w/dtheta, dgamma/dtheta and dc/dtheta against central differences (h = 1e-6
// rad). The first derivatives are continuous wherever the seed says smooth (at the sector and
// riser ends the second derivative jumps, which costs at most h |jump| / 4 < 1e-8 here); c_theta
// has a kink at the flanges, skipped.
TEST(CwuGeometry, DerivativesMatchFiniteDifferences) {
  std::vector<WinchGeometry> geometries = smooth_geometries();
  geometries.emplace_back(test_standard_drum(), seed_pulley());
  for (const WinchGeometry& g : geometries) {
    SCOPED_TRACE(to_string(g.type()));
    const std::vector<WindingBoundary> bounds = g.boundaries(g.theta_min(), g.theta_max());
    const double h = 1e-6;
    int checked = 0;
    for (int k = 0; k < 2000; ++k) {
      const double theta = g.theta_min() + (g.theta_max() - g.theta_min()) * (k + 0.5) / 2000.0;
      const bool near_boundary = std::any_of(bounds.begin(), bounds.end(), [&](const auto& b) {
        return std::abs(b.theta - theta) < 2.0 * h && (b.jump() || b.axial_reversal);
      });
      if (near_boundary) continue;
      ++checked;
      const WinchState s = g.evaluate(theta);
      const WinchState p = g.evaluate(theta + h);
      const WinchState m = g.evaluate(theta - h);
      ASSERT_NEAR(s.dradius_dtheta, (p.radius - m.radius) / (2 * h), 1e-8) << theta;
      ASSERT_NEAR(s.dl_w_dtheta, (p.l_w - m.l_w) / (2 * h), 1e-8) << theta;
      ASSERT_NEAR(s.dgamma_dtheta, (p.gamma - m.gamma) / (2 * h), 1e-7) << theta;
      ASSERT_NEAR(s.dc_theta_dtheta, (p.c_theta - m.c_theta) / (2 * h), 1e-9) << theta;
      ASSERT_NEAR(s.radius, (p.wound_length - m.wound_length) / (2 * h), 1e-8) << theta;
    }
    EXPECT_GT(checked, 1900);
  }
}

// Gauss-Legendre (10 points) on panels of at most 0.05 rad, split at every boundary.
double quadrature_of_radius(const WinchGeometry& g, double a, double b) {
  static constexpr std::array<double, 5> kNodes = {0.1488743389816312, 0.4333953941292472,
                                                   0.6794095682990244, 0.8650633666889845,
                                                   0.9739065285171717};
  static constexpr std::array<double, 5> kWeights = {0.2955242247147529, 0.2692667193099963,
                                                     0.2190863625159820, 0.1494513491505806,
                                                     0.0666713443086881};
  const double sign = b >= a ? 1.0 : -1.0;
  const double lo = std::min(a, b);
  const double hi = std::max(a, b);
  std::vector<double> cuts{lo};
  for (const WindingBoundary& w : g.boundaries(lo, hi)) cuts.push_back(w.theta);
  cuts.push_back(hi);
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double span = cuts[i + 1] - cuts[i];
    const int panels = std::max(1, static_cast<int>(std::ceil(span / 0.05)));
    for (int p = 0; p < panels; ++p) {
      const double x0 = cuts[i] + span * p / panels;
      const double half = 0.5 * span / panels;
      const double mid = x0 + half;
      for (std::size_t j = 0; j < kNodes.size(); ++j) {
        sum += half * kWeights[j] *
               (g.radius(mid - half * kNodes[j]) + g.radius(mid + half * kNodes[j]));
      }
    }
  }
  return sign * sum;
}

// L_w(theta) = integral_0^theta R (closed form) against quadrature of R, to 1e-10 m, over the
// whole range of every geometry (both directions from theta = 0), and its inverse.
TEST(CwuGeometry, WoundLengthMatchesQuadratureAndInverts) {
  std::vector<WinchGeometry> geometries = smooth_geometries();
  geometries.emplace_back(test_standard_drum(), seed_pulley());
  geometries.emplace_back(test_multi_row(0.0), PulleyPosition{0.3, -0.1, TangentBranch::kPlus});
  for (const WinchGeometry& g : geometries) {
    SCOPED_TRACE(to_string(g.type()));
    for (int k = 0; k <= 20; ++k) {
      const double theta = g.theta_min() + (g.theta_max() - g.theta_min()) * k / 20.0;
      const double exact = g.wound_length(theta);
      ASSERT_NEAR(exact, quadrature_of_radius(g, 0.0, theta), 1e-10) << theta;
      ASSERT_NEAR(g.theta_for_wound_length(exact), theta, 1e-9) << theta;
    }
    EXPECT_EQ(g.wound_length(0.0), 0.0);
  }
}

// ------------------------------------------------------------------------------------------
// Kinematic forms on constructed cases

// seed_literal is eq. (27) as printed: theta' = -(y_s' + l_w' + theta R') / R with y_s = -y,
// l_w' = dl_w/dtheta theta', R' = dR/dtheta theta'. Evaluated by hand on a spiral winch.
TEST(CwuKinematics, SeedLiteralIsEquation27ByHand) {
  const SpiralWinch w = test_spiral();
  const PulleyPosition pulley = seed_pulley();
  const CwuKinematics kin(WinchGeometry(w, pulley), CwuForm::kSeedLiteral);
  const double theta = 9.5;
  const double y_dot = 0.05;
  // by hand
  const double alpha = w.initial_angle + theta;
  const double r = w.core_radius + w.rope_diameter / 2 + w.rope_diameter * alpha / (2 * kPi);
  const double dr = w.rope_diameter / (2 * kPi);
  const double dd = 0.147 * 0.147 + 0.045 * 0.045;
  const double lw = std::sqrt(dd - r * r);
  const double dlw = -r * dr / lw;
  // eq. (27): theta' R = -(-y' + dlw theta' + theta dr theta')  =>  theta' = y' / (R + dlw + theta
  // dr)
  const double theta_dot = y_dot / (r + dlw + theta * dr);
  const WinchState s = kin.geometry().evaluate(theta);
  EXPECT_NEAR(s.radius, r, 1e-16);
  EXPECT_NEAR(s.l_w, lw, 1e-16);
  const double got = kin.theta_rate(s, y_dot);
  EXPECT_NEAR(got, theta_dot, 1e-13);
  // ... and it satisfies eq. (27) written with rates
  const double ys_dot = -y_dot;
  const double lw_dot = dlw * got;
  const double r_dot = dr * got;
  EXPECT_NEAR(got, -(ys_dot / r + lw_dot / r + theta * r_dot / r), 1e-13);
  // the physical form differs by the theta dR term only, the exact form also by dl_w
  const CwuKinematics phys(WinchGeometry(w, pulley), CwuForm::kPhysical);
  const CwuKinematics arm(WinchGeometry(w, pulley), CwuForm::kExact);
  EXPECT_NEAR(phys.theta_rate(s, y_dot), y_dot / (r + dlw), 1e-13);
  EXPECT_NEAR(arm.theta_rate(s, y_dot), y_dot / r, 1e-13);
  // eq. (34) in rates = the finite form -F (R + theta dR + dl_w) (models.md note 1)
  const double force = 3.0;
  EXPECT_NEAR(load_torque_eq34(force, y_dot, r, lw_dot, theta, r_dot),
              -force * (r + theta * dr + dlw), 1e-14);
  EXPECT_NEAR(kin.load_torque(s, force), -force * (r + theta * dr + dlw), 1e-15);
  // the integrated relation is eq. (23): theta R + l_w - l_w(0) = y - y0
  EXPECT_NEAR(kin.load_rise(theta), theta * r + lw - kin.geometry().l_w(0.0), 1e-15);
}

// A time series of seed_literal also satisfies eq. (27) sample by sample, and RK4 on the ODE
// agrees with the exact inversion of its integral.
TEST(CwuKinematics, SeedLiteralTimeSeriesSatisfiesEquation27) {
  const WinchGeometry g(seed_two_cylinder(), seed_pulley());
  const Trajectory traj = vertical_line(-0.8, 0.3, 0.06, 0.5);
  CwuSettings settings;
  settings.form = CwuForm::kSeedLiteral;
  const CwuResult exact = cwu_kinematics(g, traj, settings);
  ASSERT_EQ(exact.status, CwuStatus::kCompleted) << exact.message;
  for (const CwuSample& s : exact.samples) {
    const double ys_dot = -s.y_dot;
    ASSERT_NEAR(s.theta_dot, -(ys_dot + s.l_w_dot + s.theta * s.radius_dot) / s.radius, 1e-12)
        << s.t;
  }
  settings.integrator = CwuIntegrator::kRk4;
  const CwuResult rk4 = cwu_kinematics(g, traj, settings);
  ASSERT_EQ(rk4.status, CwuStatus::kCompleted);
  ASSERT_EQ(rk4.samples.size(), exact.samples.size());
  for (std::size_t k = 0; k < exact.samples.size(); ++k) {
    ASSERT_NEAR(rk4.samples[k].theta, exact.samples[k].theta, 1e-7) << exact.samples[k].t;
  }
}

// Each form is consistent with itself: F y' + M theta' = 0 at every sample with its own torque
// M = -F R_eff and F = m (g + y''), and the load rise is its G: the wound length L_w for the
// exact form, L_w plus the free-length change l_w - l_w(0) for the physical one.
TEST(CwuKinematics, FormsAreSelfConsistentAndConserveTheirRope) {
  for (const WinchGeometry& g : smooth_geometries()) {
    SCOPED_TRACE(to_string(g.type()));
    const Trajectory traj = vertical_line(-1.0, 0.25, 0.08, 0.4);
    for (const CwuForm form : {CwuForm::kExact, CwuForm::kPhysical}) {
      SCOPED_TRACE(to_string(form));
      CwuSettings settings;
      settings.form = form;
      settings.load_mass = 0.5;
      const CwuResult run = cwu_kinematics(g, traj, settings);
      ASSERT_EQ(run.status, CwuStatus::kCompleted) << run.message;
      const CwuSample& first = run.samples.front();
      double power_scale = 0.0;
      for (const CwuSample& s : run.samples) {
        power_scale = std::max(power_scale, std::abs(s.force * s.y_dot));
      }
      ASSERT_GT(power_scale, 0.0);
      for (const CwuSample& s : run.samples) {
        ASSERT_NEAR(s.force, 0.5 * (9.81 + s.y_ddot), 1e-12);
        ASSERT_NEAR(s.force * s.y_dot + s.torque * s.theta_dot, 0.0, 1e-12 * power_scale) << s.t;
        const WinchState w = g.evaluate(s.theta);
        const bool exact = form == CwuForm::kExact;
        const double free_change = exact ? 0.0 : s.l_w - first.l_w;
        ASSERT_NEAR(-(s.y - first.y) + free_change + w.wound_length, 0.0, 1e-12) << s.t;
        ASSERT_NEAR(s.torque, -s.force * (w.radius + (exact ? 0.0 : w.dl_w_dtheta)), 1e-14);
      }
    }
  }
}

// Winding a length and unwinding it again returns theta to 0: exactly for the exact inversion of
// every form (each is holonomic), and to RK4 accuracy for the integrated ODEs.
TEST(CwuKinematics, WindingThenUnwindingReturnsThetaToZero) {
  const Trajectory up_down =
      Trajectory::waypoints({Vec3(0.0, -0.9, 0.0), Vec3(0.0, -0.5, 0.0), Vec3(0.0, -0.9, 0.0)},
                            TrapezoidLegs{0.06, 0.5}, 0.3);
  for (const WinchGeometry& g : smooth_geometries()) {
    for (CwuForm form : {CwuForm::kExact, CwuForm::kPhysical, CwuForm::kSeedLiteral}) {
      for (CwuIntegrator integrator : {CwuIntegrator::kExactInversion, CwuIntegrator::kRk4}) {
        SCOPED_TRACE(to_string(g.type()) + " " + to_string(form) +
                     (integrator == CwuIntegrator::kRk4 ? " rk4" : " exact"));
        CwuSettings settings;
        settings.form = form;
        settings.integrator = integrator;
        settings.output_period = 5e-3;
        settings.rk4_step = 5e-4;
        const CwuResult run = cwu_kinematics(g, up_down, settings);
        ASSERT_EQ(run.status, CwuStatus::kCompleted) << run.message;
        const double peak =
            std::max_element(run.samples.begin(), run.samples.end(),
                             [](const auto& a, const auto& b) { return a.theta < b.theta; })
                ->theta;
        EXPECT_GT(peak, 10.0);
        const double tol = integrator == CwuIntegrator::kRk4 ? 1e-6 : 1e-11;
        EXPECT_NEAR(run.summary.theta_final, 0.0, tol);
        EXPECT_NEAR(run.summary.radius_final, run.summary.radius_initial, 1e-9);
        // the phases retrace themselves: the list is a palindrome of kinds
        const auto& ph = run.summary.phases;
        for (std::size_t i = 0; i < ph.size(); ++i) {
          EXPECT_EQ(ph[i].phase, ph[ph.size() - 1 - i].phase);
        }
        if (form == CwuForm::kSeedLiteral && integrator == CwuIntegrator::kRk4 &&
            g.type() == WinchType::kTwoCylinder && g.pulley().branch == TangentBranch::kPlus) {
          std::printf(
              "[ seed_literal RK4 two-cylinder: theta after winding %.3f rad and "
              "unwinding: %.3e rad ]\n",
              peak, run.summary.theta_final);
        }
      }
    }
  }
}

// On a standard drum the rope jumps a layer once per turn: the run reports one jump event per
// turn (R up by d), and all three forms coincide (dR/dtheta = 0 between jumps).
TEST(CwuKinematics, StandardDrumReportsJumpsAndFormsCoincide) {
  const WinchGeometry g(test_standard_drum(), seed_pulley());
  const Trajectory traj = vertical_line(-1.0, 0.3, 0.05, 0.5);
  std::array<double, 3> totals{};
  int i = 0;
  for (CwuForm form : {CwuForm::kExact, CwuForm::kPhysical, CwuForm::kSeedLiteral}) {
    CwuSettings settings;
    settings.form = form;
    const CwuResult run = cwu_kinematics(g, traj, settings);
    ASSERT_EQ(run.status, CwuStatus::kCompleted) << run.message;
    totals[static_cast<std::size_t>(i++)] = run.summary.theta_total;
    const auto& ev = run.summary.events;
    ASSERT_GE(ev.size(), 2U);
    for (std::size_t k = 0; k < ev.size(); ++k) {
      EXPECT_EQ(ev[k].kind, CwuEventKind::kJump);
      EXPECT_NEAR(ev[k].radius_after - ev[k].radius_before, 0.001, 1e-15);
      if (k > 0) {
        EXPECT_NEAR(ev[k].theta - ev[k - 1].theta, kTwoPi, 1e-12);
      }
      EXPECT_NEAR(ev[k].t, run.summary.phases[k + 1].t_start, 1e-12);
      // located in time: the load has risen by exactly the wound length at the jump
      EXPECT_NEAR(traj.sample(ev[k].t).position.y() - (-1.0), g.wound_length(ev[k].theta), 1e-10);
    }
    // with R piecewise constant the winding is L_w^-1 of the load rise
    EXPECT_NEAR(run.summary.theta_total, g.theta_for_wound_length(0.3), 1e-9);
  }
  EXPECT_NEAR(totals[0], totals[1], 1e-9);
  EXPECT_NEAR(totals[0], totals[2], 1e-9);
}

// Multi-row winch on layer 0: theta' = -y_s'/R = y'/R (eq. 30) and c' = d y' / (2 pi R) (eq. 31),
// the axial motion following eq. (28), c = d theta / 2 pi.
TEST(CwuKinematics, MultiRowFirstLayerFollowsEquations28To31) {
  MultiRowWinch w = test_multi_row();
  w.initial_angle = 0.0;
  w.drum_width = 0.0401;  // 20 turns on layer 0
  const WinchGeometry g(w, PulleyPosition{0.3, -0.1, TangentBranch::kPlus});
  const Trajectory traj = vertical_line(-1.0, 0.8, 0.1, 0.5);  // 6 turns of layer 0
  const CwuResult run = cwu_kinematics(g, traj, {});
  ASSERT_EQ(run.status, CwuStatus::kCompleted) << run.message;
  const double r = w.core_radius + 0.5 * w.rope_diameter;
  for (const CwuSample& s : run.samples) {
    ASSERT_NEAR(s.theta_dot, s.y_dot / r, 1e-12);
    ASSERT_NEAR(s.c_theta, w.rope_diameter * s.theta / kTwoPi, 1e-15);
    ASSERT_NEAR(s.c_theta_dot, w.rope_diameter * s.y_dot / (kTwoPi * r), 1e-14);
  }
  ASSERT_EQ(run.summary.phases.size(), 1U);
  EXPECT_EQ(run.summary.phases[0].phase, (WindingPhase{PhaseKind::kLayer, 0}));
}

// A lift beyond the winch's capacity stops with kOutOfRange (samples up to it); the seed-literal
// form can lose monotonicity (R + theta dR/dtheta <= 0 when unwinding a spiral far below its
// theta = 0) and stops with kSingular, where the exact form carries on.
TEST(CwuKinematics, OutOfRangeAndSingularAreReported) {
  const WinchGeometry g(seed_two_cylinder(), seed_pulley());
  const CwuResult run = cwu_kinematics(g, vertical_line(-2.0, 1.9, 0.2, 0.5), {});
  EXPECT_EQ(run.status, CwuStatus::kOutOfRange);
  EXPECT_THAT(run.message, HasSubstr("more rope than the winch"));
  ASSERT_FALSE(run.samples.empty());
  EXPECT_LT(run.samples.back().t, 9.0);
  EXPECT_LE(run.samples.back().theta, g.theta_max());

  SpiralWinch w;
  w.core_radius = 0.001;
  w.rope_diameter = 0.01;
  w.turns = 12.0;
  w.initial_angle = 20.0 * kPi;
  const WinchGeometry spiral(w, PulleyPosition{0.5, 0.2, TangentBranch::kPlus});
  const Trajectory down = vertical_line(-0.5, -2.5, 0.5, 0.5);
  CwuSettings settings;
  settings.form = CwuForm::kSeedLiteral;
  const CwuResult literal = cwu_kinematics(spiral, down, settings);
  EXPECT_EQ(literal.status, CwuStatus::kSingular);
  EXPECT_THAT(literal.message, HasSubstr("seed_literal"));
  settings.form = CwuForm::kExact;
  EXPECT_EQ(cwu_kinematics(spiral, down, settings).status, CwuStatus::kCompleted);
}

// ------------------------------------------------------------------------------------------
// The seed's CWUSOFT case (sec. 3.6-3.7)

struct CwusoftFigures {
  double theta_total;
  double theta_dot_max;
  double radius_initial;
  double con_end;
  double smvar_end;
};

CwusoftFigures run_cwusoft(CwuForm form,
                           CwuIntegrator integrator = CwuIntegrator::kExactInversion) {
  const CwuCase c = cwusoft_seed_case();
  CwuSettings settings;
  settings.form = form;
  settings.integrator = integrator;
  settings.load_mass = c.load_mass;
  const CwuResult run = cwu_kinematics(c.geometry, c.trajectory, settings);
  EXPECT_EQ(run.status, CwuStatus::kCompleted) << run.message;
  const auto& ph = run.summary.phases;
  EXPECT_GE(ph.size(), 3U);
  if (ph.size() < 3) return {};
  // the sectors alternate con, smvar, con, ... climbing one layer per turn
  for (std::size_t i = 0; i < ph.size(); ++i) {
    EXPECT_EQ(ph[i].phase.kind, i % 2 == 0 ? PhaseKind::kCon : PhaseKind::kSmvar);
    EXPECT_EQ(ph[i].phase.layer, 1 + static_cast<int>(i / 2));
    if (i > 0) {
      EXPECT_EQ(ph[i].t_start, ph[i - 1].t_end);
    }
  }
  std::printf(
      "[ CWUSOFT %-12s theta %.4f rad, max theta' %.4f rad/s at t = %.3f s, R %.5f -> "
      "%.5f m, l_w %.5f -> %.5f m, con 0-%.4f s, smvar %.4f-%.4f s, %zu phases, "
      "max |M| %.3f mN m ]\n",
      to_string(form).c_str(), run.summary.theta_total, run.summary.theta_dot_max,
      run.summary.t_theta_dot_max, run.summary.radius_initial, run.summary.radius_final,
      run.summary.l_w_initial, run.summary.l_w_final, ph[0].t_end, ph[1].t_start, ph[1].t_end,
      ph.size(), 1e3 * run.summary.torque_max);
  return {run.summary.theta_total, run.summary.theta_dot_max, run.summary.radius_initial,
          ph[0].t_end, ph[1].t_end};
}

// The default (exact) form against the seed's figures: theta 0 -> 28.82 rad, max theta' 4.235
// rad/s, R = 0.0148 m in the first con phase, con 0-0.48 s, smvar 0.48-1.26 s. Targets: 1.5 % on
// theta and the max rate, 0.05 s on the phase ends, 0.1 mm on R_initial.
TEST(CwuSeedCase, ExactFormMatchesTheSeedFigures) {
  using Seed = CwusoftSeedFigures;
  const CwusoftFigures f = run_cwusoft(CwuSettings{}.form);
  EXPECT_NEAR(f.theta_total, Seed::theta_total, 0.015 * Seed::theta_total);
  EXPECT_NEAR(f.theta_dot_max, Seed::theta_dot_max, 0.015 * Seed::theta_dot_max);
  EXPECT_NEAR(f.radius_initial, Seed::radius_first_con, 1e-4);
  EXPECT_NEAR(f.con_end, Seed::con_end, 0.05);
  EXPECT_NEAR(f.smvar_end, Seed::smvar_end, 0.05);
  // models.md sec. 6: the exact form gives 28.72 rad (28.716 here), 4.24-4.26 rad/s
  EXPECT_NEAR(f.theta_total, 28.716, 0.005);
  EXPECT_NEAR(f.theta_dot_max, 4.248, 0.005);
  std::printf(
      "[ exact vs seed: theta %+.2f %%, max rate %+.2f %%, smvar end %+.3f s; vs "
      "experiment 27.3 rad: %+.2f %% ]\n",
      100.0 * (f.theta_total / Seed::theta_total - 1.0),
      100.0 * (f.theta_dot_max / Seed::theta_dot_max - 1.0), f.smvar_end - Seed::smvar_end,
      100.0 * (f.theta_total / Seed::theta_experiment - 1.0));
  // RK4 on the ODE gives the same
  const CwusoftFigures r = run_cwusoft(CwuForm::kExact, CwuIntegrator::kRk4);
  EXPECT_NEAR(r.theta_total, f.theta_total, 1e-6);
  EXPECT_NEAR(r.theta_dot_max, f.theta_dot_max, 1e-6);
  EXPECT_NEAR(r.smvar_end, f.smvar_end, 1e-6);
}

// seed_literal (eq. 27 with its theta dR term) winds less: 26.58 rad (models.md: ~26.5), clearly
// apart; physical (dl_w/dtheta counted again) winds 0.08 % more than exact: 28.740 rad, models.md's
// first reconstruction (28.74-28.75 rad).
TEST(CwuSeedCase, SeedLiteralAndPhysicalForms) {
  const CwusoftFigures exact = run_cwusoft(CwuForm::kExact);
  const CwusoftFigures lit = run_cwusoft(CwuForm::kSeedLiteral);
  const CwusoftFigures phys = run_cwusoft(CwuForm::kPhysical);
  EXPECT_NEAR(lit.theta_total, 26.576, 0.01);
  EXPECT_NEAR(lit.theta_dot_max, 4.199, 0.01);
  EXPECT_GT(exact.theta_total - lit.theta_total, 2.0);
  EXPECT_NEAR(lit.con_end, 0.48, 1e-9);  // R, l_w constant in con: every form agrees there
  EXPECT_NEAR(phys.theta_total, 28.745, 0.015);
  EXPECT_NEAR(phys.theta_dot_max, 4.25, 0.01);
  EXPECT_NEAR(phys.theta_total / exact.theta_total - 1.0, 8.1e-4, 0.5e-4);
  std::printf(
      "[ seed_literal vs seed: theta %+.2f %%; physical: %+.2f %%; physical vs exact %+.3f %% ]\n",
      100.0 * (lit.theta_total / CwusoftSeedFigures::theta_total - 1.0),
      100.0 * (phys.theta_total / CwusoftSeedFigures::theta_total - 1.0),
      100.0 * (phys.theta_total / exact.theta_total - 1.0));
}

// Power balance against the true statics (eq. 32, F y' + M theta' = 0): the rope pulls along the
// line through the pulley point B = (a, b) in the direction gamma, so its torque about O is
// M = -F |a sin(gamma) - b cos(gamma)| (the moment arm from the geometry's own gamma, not from
// any form's R_eff). Along the seed case it vanishes for the default form (to round-off; 1e-9 W
// against rope powers of 0.04 W) and not for physical, whose theta' = y'/(R + dl_w/dtheta) is
// off by up to dR/dtheta / l_w = 0.26 %.
TEST(CwuSeedCase, PowerBalanceWithTheMomentArmHoldsForTheDefaultForm) {
  const CwuCase c = cwusoft_seed_case();
  const PulleyPosition& pulley = c.geometry.pulley();
  const auto worst_residual = [&](CwuForm form, double& worst_rel_reff) {
    CwuSettings settings;
    settings.form = form;
    settings.load_mass = c.load_mass;
    const CwuResult run = cwu_kinematics(c.geometry, c.trajectory, settings);
    EXPECT_EQ(run.status, CwuStatus::kCompleted) << run.message;
    const CwuKinematics kin(c.geometry, form);
    double worst = 0.0;
    worst_rel_reff = 0.0;
    for (const CwuSample& s : run.samples) {
      const double arm = std::abs(pulley.a * std::sin(s.gamma) - pulley.b * std::cos(s.gamma));
      const double torque = -s.force * arm;
      worst = std::max(worst, std::abs(s.force * s.y_dot + torque * s.theta_dot));
      const WinchState w = c.geometry.evaluate(s.theta);
      worst_rel_reff = std::max(worst_rel_reff, std::abs(kin.effective_radius(w) / arm - 1.0));
    }
    return worst;
  };
  double rel_default = 0.0, rel_physical = 0.0;
  const double by_default = worst_residual(CwuSettings{}.form, rel_default);
  const double physical = worst_residual(CwuForm::kPhysical, rel_physical);
  EXPECT_LT(by_default, 1e-9);
  EXPECT_LT(rel_default, 1e-12);
  EXPECT_GT(physical, 1e-5);  // [W]: ~1e-4 W where R climbs fastest
  EXPECT_NEAR(rel_physical, 2.6e-3, 0.1e-3);
  std::printf(
      "[ seed case max |F y' + M theta'|: default %.2e W, physical %.2e W; max |R_eff/R - "
      "1|: %.2e, %.3f %% ]\n",
      by_default, physical, rel_default, 100.0 * rel_physical);
}

// Seed sec. 3.6, Fig. 28: "when cable is winding both l_w and gamma decrease their values", and
// both are constant in the con sectors. The default tangent branch gives that; kPlus would make
// gamma rise.
TEST(CwuSeedCase, GammaFallsWhileWinding) {
  EXPECT_EQ(PulleyPosition{}.branch, TangentBranch::kMinus);
  const CwuCase c = cwusoft_seed_case();
  EXPECT_EQ(c.geometry.pulley().branch, TangentBranch::kMinus);
  CwuSettings settings;
  settings.load_mass = c.load_mass;
  const CwuResult run = cwu_kinematics(c.geometry, c.trajectory, settings);
  ASSERT_EQ(run.status, CwuStatus::kCompleted) << run.message;
  int falling = 0;
  for (const CwuSample& s : run.samples) {
    ASSERT_GE(s.theta_dot, 0.0) << s.t;  // lifting: winding all along
    ASSERT_LE(s.gamma_dot, 0.0) << s.t;
    ASSERT_LE(s.l_w_dot, 0.0) << s.t;
    if (s.phase.kind == PhaseKind::kCon) {
      ASSERT_EQ(s.gamma_dot, 0.0) << s.t;
    } else if (s.theta_dot > 0.0 && s.radius_dot > 0.0) {
      ASSERT_LT(s.gamma_dot, 0.0) << s.t;
      ++falling;
    }
  }
  EXPECT_GT(falling, 1000);
  const double drop = run.samples.front().gamma - run.samples.back().gamma;
  // gamma = beta - asin(R / D): R 14.8 -> 18.77 mm on D = 153.7 mm
  const double d = c.geometry.pulley_distance();
  EXPECT_NEAR(drop,
              std::asin(run.summary.radius_final / d) - std::asin(run.summary.radius_initial / d),
              1e-12);
  EXPECT_GT(drop, 0.02);
}

TEST(CwuSeedCase, CaseData) {
  const CwuCase c = cwusoft_seed_case();
  EXPECT_EQ(c.geometry.type(), WinchType::kTwoCylinder);
  EXPECT_DOUBLE_EQ(c.load_mass, 0.064);
  EXPECT_NEAR(c.trajectory.duration(), 8.2, 1e-12);
  EXPECT_NEAR(c.trajectory.max_speed(), 0.063, 1e-12);
  // t_a = 8.2 - 0.48 / 0.063: the speed reaches 0.063 m/s there
  const double t_a = 8.2 - 0.48 / 0.063;
  EXPECT_NEAR(c.trajectory.sample(t_a).velocity.y(), 0.063, 1e-12);
  EXPECT_LT(c.trajectory.sample(t_a - 0.01).velocity.y(), 0.063);
  EXPECT_EQ(c.geometry.phase(0.0), (WindingPhase{PhaseKind::kCon, 1}));
  EXPECT_NEAR(c.geometry.radius(0.0), 0.0148, 1e-15);
  EXPECT_NEAR(c.geometry.pulley_distance(), 0.15373, 1e-5);
}

// ------------------------------------------------------------------------------------------
// Bad input

template <class Spec>
std::string construction_error(const Spec& spec, PulleyPosition pulley = seed_pulley()) {
  try {
    const WinchGeometry g(spec, pulley);
    (void)g;
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return "no exception";
}

TEST(CwuGeometry, RejectsBadInputWithClearMessages) {
  {  // rope diameter <= 0, per type
    TwoCylinderWinch w = seed_two_cylinder();
    w.rope_diameter = 0.0;
    EXPECT_THAT(construction_error(w), AllOf(HasSubstr("two_cylinder.rope_diameter"),
                                             HasSubstr("> 0"), HasSubstr("got 0")));
    SpiralWinch s = test_spiral();
    s.rope_diameter = -0.001;
    EXPECT_THAT(construction_error(s),
                AllOf(HasSubstr("spiral.rope_diameter"), HasSubstr("-0.001")));
    StandardDrum d = test_standard_drum();
    d.rope_diameter = std::nan("");
    EXPECT_THAT(construction_error(d), HasSubstr("standard_drum.rope_diameter"));
    MultiRowWinch m = test_multi_row();
    m.rope_diameter = 0.0;
    EXPECT_THAT(construction_error(m), HasSubstr("multi_row.rope_diameter"));
    EXPECT_THAT(construction_error(ConstantDrum{0.0}), HasSubstr("constant_drum.radius"));
  }
  {  // R~_i0 < R_i0: the second half-cylinder must be the larger
    TwoCylinderWinch w = seed_two_cylinder();
    w.large_radius = 0.0132;
    EXPECT_THAT(construction_error(w),
                AllOf(HasSubstr("large_radius (R~_i0) = 0.0132"),
                      HasSubstr("small_radius (R_i0) = 0.0136"), HasSubstr("larger")));
    w.large_radius = w.small_radius;
    EXPECT_THAT(construction_error(w), HasSubstr("must exceed"));
  }
  {  // rope not matching the step: not the smooth winch
    TwoCylinderWinch w = seed_two_cylinder();
    w.rope_diameter = 0.001;
    EXPECT_THAT(construction_error(w),
                AllOf(HasSubstr("rope_diameter = 0.001"), HasSubstr("0.0008")));
  }
  {  // pulley inside the winding over its range
    EXPECT_THAT(construction_error(ConstantDrum{0.2}),
                AllOf(HasSubstr("inside the winding"), HasSubstr("D = 0.153")));
    TwoCylinderWinch w = seed_two_cylinder();
    w.layers = 200;  // R up to 0.174 m
    EXPECT_THAT(construction_error(w), HasSubstr("inside the winding"));
    EXPECT_THAT(construction_error(test_spiral(), PulleyPosition{0.01, 0.01, TangentBranch::kPlus}),
                HasSubstr("inside the winding"));
  }
  {  // more layers than the flanges hold
    MultiRowWinch m = test_multi_row();
    m.layers = 6;  // 6 * 2 mm > 10 mm
    EXPECT_THAT(construction_error(m),
                AllOf(HasSubstr("multi_row.layers = 6"), HasSubstr("flange_height = 0.01"),
                      HasSubstr("at most 5 layers")));
    m = test_multi_row();
    m.drum_width = 0.0015;
    EXPECT_THAT(construction_error(m), HasSubstr("holds no turn"));
    m = test_multi_row();
    m.riser_angle = 100.0;
    EXPECT_THAT(construction_error(m), HasSubstr("riser_angle"));
  }
  {  // initial layer / phase / angle outside the winding
    TwoCylinderWinch w = seed_two_cylinder();
    w.initial_layer = 6;
    EXPECT_THAT(construction_error(w), AllOf(HasSubstr("initial_layer"), HasSubstr("[0, 5]")));
    w = seed_two_cylinder();
    w.initial_phase = 7.0;
    EXPECT_THAT(construction_error(w), HasSubstr("initial_phase"));
    StandardDrum d = test_standard_drum();
    d.initial_layer = -1;
    EXPECT_THAT(construction_error(d), HasSubstr("initial_layer"));
    d = test_standard_drum();
    d.jump_angle = 0.0;
    EXPECT_THAT(construction_error(d), HasSubstr("jump_angle"));
    SpiralWinch s = test_spiral();
    s.initial_angle = 100.0;
    EXPECT_THAT(construction_error(s), HasSubstr("spiral.initial_angle"));
    MultiRowWinch m = test_multi_row();
    m.initial_angle = -1.0;
    EXPECT_THAT(construction_error(m), HasSubstr("multi_row.initial_angle"));
  }
  {  // non-finite pulley
    EXPECT_THAT(
        construction_error(test_spiral(), PulleyPosition{std::nan(""), 0.1, TangentBranch::kPlus}),
        HasSubstr("pulley.a"));
  }
  {  // evaluation outside the range, bad settings
    const WinchGeometry g(seed_two_cylinder(), seed_pulley());
    EXPECT_THROW((void)g.evaluate(g.theta_max() + 1.0), InvalidArgument);
    EXPECT_THROW((void)g.evaluate(std::nan("")), InvalidArgument);
    EXPECT_THROW((void)g.theta_for_wound_length(10.0), InvalidArgument);
    CwuSettings settings;
    settings.output_period = 0.0;
    try {
      (void)cwu_kinematics(g, vertical_line(-1.0, 0.1, 0.1, 0.2), settings);
      ADD_FAILURE() << "no exception";
    } catch (const InvalidArgument& e) {
      EXPECT_THAT(e.what(), HasSubstr("output_period"));
    }
  }
}

TEST(CwuKinematics, NamesRoundTrip) {
  for (CwuForm f : {CwuForm::kExact, CwuForm::kPhysical, CwuForm::kSeedLiteral}) {
    EXPECT_EQ(parse_cwu_form(to_string(f)), f);
  }
  EXPECT_EQ(parse_cwu_form("moment_arm"), CwuForm::kExact);  // the former name
  EXPECT_FALSE(parse_cwu_form("literal").has_value());
  EXPECT_EQ(CwuSettings{}.form, CwuForm::kExact);
  EXPECT_EQ(to_string(WindingPhase{PhaseKind::kSmvar, 2}), "smvar 2");
  EXPECT_EQ(to_string(WindingPhase{PhaseKind::kSpiral, 0}), "spiral");
  EXPECT_EQ(to_string(PhaseKind::kCon), "con");
  EXPECT_EQ(to_string(WinchType::kMultiRow), "multi_row");
  EXPECT_EQ(to_string(CwuEventKind::kJump), "jump");
  EXPECT_EQ(to_string(CwuStatus::kOutOfRange), "out_of_range");
}

}  // namespace
}  // namespace cdpr
