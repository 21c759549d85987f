/// @file
/// Kinematics of a cable winding/unwinding (CWU) system (seed sec. 3.4, eqs. 23-34, 40;
/// models.md sec. 6): a load hanging on a vertical line below the pulley of one winch, the winch
/// angle theta(t) that a load trajectory y(t) needs, the load torque, and the seed's CWUSOFT case.
///
/// Signs (this module): y is the load's height, **up-positive** (the seed's y_start = -0.815 m,
/// y_end = -0.335 m: lifting raises y); theta is the winding angle of winch_geometry.hpp
/// (positive while winding, i.e. while lifting), so theta here is the seed's reported |theta|.
/// The seed's eqs. (23)-(27) become consistent with its own figures (theta rising while lifting,
/// R rising with theta, l_w falling) when their y is read as the hanging depth -y; that is how they
/// are written below. M is the torque the rope exerts on the shaft in the winding sense (the
/// seed's sign: eq. 40, M = -F R, negative while the rope pulls); docs/conventions.md's
/// pay-out-sense load torque is -M. The power balance eq. (32) reads F y' + M theta' = 0.
///
/// Three kinematic forms, each a holonomic relation y - y0 = G(theta) with theta = 0 at y = y0,
/// so theta' = y' / R_eff and M = -F R_eff with R_eff = dG/dtheta:
/// - `exact` (default, models.md sec. 6 note 2): G = L_w(theta) = integral R dtheta, R_eff = R.
///   R is the moment arm of the free rope about O, so the rope's torque on the shaft is -F R and
///   power balance (eq. 32, F y' + M theta' = 0) forces y' = R theta': for a fixed pulley point
///   and a taut rope on a convex winding, the rope drawn past B per radian (free plus wrapped) is
///   exactly R (d(|BA| + arc)/dtheta = R). The change of l_w is already inside it.
///   "moment_arm" is accepted as an alias of the name.
/// - `physical` (kept as a labelled variant; the form of models.md note 2 as first written):
///   (y_B - y) + l_w(theta) + L_w(theta) = const, i.e. G = L_w + l_w - l_w(0),
///   R_eff = R + dl_w/dtheta. It adds the free-length change a second time (dl_w/dtheta =
///   -R dR/dtheta / l_w, up to 0.26 % of R on the seed's winch, +0.08 % on theta_total), so
///   F y' + M theta' != 0 with the true torque -F R.
/// - `seed_literal`: eq. (27) as printed, theta' = -(y_s' + l_w' + theta R')/R with y_s = -y,
///   l_w' = dl_w/dtheta theta', R' = dR/dtheta theta'; solved for theta':
///   theta' (R + dl_w/dtheta + theta dR/dtheta) = y'. It integrates exactly to eq. (23),
///   G = theta R(theta) + l_w(theta) - l_w(0) (the theta dR term treats the wound rope as if it all
///   sat at the current radius), and depends on where theta = 0 is.
///
/// Jumps (standard drum, multi-row winch with riser_angle = 0): between jumps dR/dtheta = 0, and
/// a jump feeds no impulse into any form (R_eff stays finite); the l_w step of a jump and the
/// theta dR term of a jump are left out of G, which keeps G continuous. On a standard drum the
/// three forms therefore coincide (theta' = y'/R).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cdpr/cwu/winch_geometry.hpp"
#include "cdpr/trajectory/trajectory.hpp"

namespace cdpr {

/// The kinematic form (see the file comment). kExact is the default everywhere.
enum class CwuForm {
  kExact,        ///< G = L_w, R_eff = R (power balance with the moment arm)
  kPhysical,     ///< G = L_w + l_w - l_w(0): counts the free-length change twice
  kSeedLiteral,  ///< eq. (27)/(23) as printed
};
/// "exact", "physical", "seed_literal".
[[nodiscard]] std::string to_string(CwuForm form);
/// Inverse of to_string, also reading "moment_arm" as kExact (its former name); nothing for an
/// unknown name.
[[nodiscard]] std::optional<CwuForm> parse_cwu_form(std::string_view name);

enum class CwuStatus {
  kCompleted,   ///< the whole trajectory was followed
  kOutOfRange,  ///< the load went further than the winch can wind or unwind (empty or full)
  kSingular,    ///< R_eff <= 0: the form has no monotone solution (seed_literal can, for large
                ///< theta |dR/dtheta|, e.g. on a multi-row winch)
};
/// "completed", "out_of_range", "singular".
[[nodiscard]] std::string to_string(CwuStatus status);

/// theta of a kinematic relation y - y0 = G(theta): the result of CwuKinematics::theta_for_rise.
struct CwuSolution {
  double theta{0.0};  ///< [rad]; the nearest end of the range when out of range
  CwuStatus status{CwuStatus::kCompleted};
};

/// One winch geometry under one kinematic form: G(theta), R_eff, the inversion theta(y), rates and
/// the load torque. A copyable value; all queries are const and allocation-free.
class CwuKinematics {
 public:
  explicit CwuKinematics(WinchGeometry geometry, CwuForm form = CwuForm::kExact);

  [[nodiscard]] const WinchGeometry& geometry() const noexcept { return geometry_; }
  [[nodiscard]] CwuForm form() const noexcept { return form_; }

  /// G(theta) = y - y0 [m]: the rise of the load when the winch has wound from 0 to theta.
  [[nodiscard]] double load_rise(const WinchState& state) const;
  [[nodiscard]] double load_rise(double theta) const {
    return load_rise(geometry_.evaluate(theta));
  }

  /// R_eff = dG/dtheta [m]: exact R, physical R + dl_w/dtheta, seed_literal R + theta dR/dtheta +
  /// dl_w/dtheta.
  [[nodiscard]] double effective_radius(const WinchState& state) const;
  [[nodiscard]] double effective_radius(double theta) const {
    return effective_radius(geometry_.evaluate(theta));
  }

  /// theta' = y' / R_eff [rad/s] for a load velocity y' [m/s] (up-positive).
  [[nodiscard]] double theta_rate(const WinchState& state, double y_dot) const {
    return y_dot / effective_radius(state);
  }

  /// Load torque M = -F R_eff [N m] in the winding sense for a rope force F [N]: eq. (40)
  /// M = -F R for exact; eq. (34) in the finite form of models.md note 1 for seed_literal.
  [[nodiscard]] double load_torque(const WinchState& state, double force) const {
    return -force * effective_radius(state);
  }

  /// The theta with G(theta) = rise [m], by safeguarded Newton from guess [rad] (to 1e-13 |theta|
  /// or better). kOutOfRange if the rise is beyond G(theta_min) or G(theta_max); kSingular if
  /// R_eff <= 0 at the solution.
  [[nodiscard]] CwuSolution theta_for_rise(double rise, double guess = 0.0) const;
  /// As above, also giving the geometry's state at the solution (saves an evaluation). On entry,
  /// `state` may hold the state of a nearby earlier solve: the geometry then starts from it.
  [[nodiscard]] CwuSolution theta_for_rise(double rise, double guess, WinchState& state) const;

  /// Every boundary of the geometry over its range (none for an unbounded range), ascending.
  [[nodiscard]] const std::vector<WindingBoundary>& boundaries() const noexcept {
    return boundaries_;
  }

 private:
  // Signed sums over the jumps between 0 and theta (see the file comment): theta_j dR_j, dl_w_j.
  [[nodiscard]] double jump_sum(const std::vector<double>& prefix, double theta) const;

  WinchGeometry geometry_;
  CwuForm form_;
  double l_w0_{0.0};
  std::vector<WindingBoundary> boundaries_;
  std::vector<double> jump_theta_;       // theta of every jump, ascending
  std::vector<double> prefix_theta_dr_;  // prefix sums of theta_j (R_after - R_before)
  std::vector<double> prefix_dl_w_;      // prefix sums of (l_w_after - l_w_before)
  int jumps_below_zero_{0};              // jumps with theta_j <= 0
};

/// F = m (g + y'') [N]: the rope force of a hanging load of mass m [kg] with acceleration y''
/// [m/s^2] (up-positive).
[[nodiscard]] double hanging_load_force(double mass, double y_ddot, double gravity = 9.81);

/// Eq. (34) exactly as printed, in rates, with this module's signs (y_s = -y):
/// M = -F y_s' / (y_s'/R + l_w'/R + theta R'/R) = F y' / (-y'/R + l_w'/R + theta R'/R) [N m].
/// 0/0 at y' = 0 (returns NaN there); CwuKinematics::load_torque is its finite form.
[[nodiscard]] double load_torque_eq34(double force, double y_dot, double radius, double l_w_dot,
                                      double theta, double radius_dot);

enum class CwuIntegrator {
  kExactInversion,  ///< theta(t) = G^-1(y(t) - y0) at every output time (default; exact)
  kRk4,             ///< fixed-step RK4 on theta' = y'(t) / R_eff(theta) (the seed's way)
};

struct CwuSettings {
  CwuForm form{CwuForm::kExact};
  CwuIntegrator integrator{CwuIntegrator::kExactInversion};
  double output_period{1e-3};  ///< time between samples [s], > 0 (the last sample is at the end)
  double rk4_step{1e-4};       ///< RK4 step [s], > 0 (rounded down to divide output_period)
  double load_mass{0.0};       ///< hanging load m [kg], >= 0, for force and torque (0: none)
  double gravity{9.81};        ///< g [m/s^2]
};

/// One time-series row.
struct CwuSample {
  double t{0.0};            ///< [s]
  double y{0.0};            ///< load height [m]
  double y_dot{0.0};        ///< [m/s]
  double y_ddot{0.0};       ///< [m/s^2]
  double theta{0.0};        ///< winding angle [rad]
  double theta_dot{0.0};    ///< [rad/s]
  double radius{0.0};       ///< R [m]
  double radius_dot{0.0};   ///< R' [m/s]
  double l_w{0.0};          ///< [m]
  double l_w_dot{0.0};      ///< [m/s]
  double gamma{0.0};        ///< [rad]
  double gamma_dot{0.0};    ///< [rad/s]
  double c_theta{0.0};      ///< axial position (multi-row) [m]
  double c_theta_dot{0.0};  ///< [m/s]
  double force{0.0};        ///< F = m (g + y'') [N] (0 without a load mass)
  double torque{0.0};       ///< M = -F R_eff [N m], winding sense
  WindingPhase phase;
};

/// A stretch of time spent in one phase.
struct CwuPhase {
  WindingPhase phase;
  double t_start{0.0};      ///< [s]
  double t_end{0.0};        ///< [s]
  double theta_start{0.0};  ///< [rad]
  double theta_end{0.0};    ///< [rad]
};

enum class CwuEventKind {
  kJump,           ///< R (and l_w, gamma) jumped
  kAxialReversal,  ///< the multi-row winch's axial motion reversed (a layer change)
};
/// "jump", "axial_reversal".
[[nodiscard]] std::string to_string(CwuEventKind kind);

struct CwuEvent {
  CwuEventKind kind{CwuEventKind::kJump};
  double t{0.0};              ///< [s]
  double theta{0.0};          ///< [rad]
  double radius_before{0.0};  ///< [m]
  double radius_after{0.0};   ///< [m]
};

struct CwuSummary {
  double theta_initial{0.0};     ///< [rad] (0)
  double theta_final{0.0};       ///< [rad]
  double theta_total{0.0};       ///< theta_final - theta_initial [rad]
  double theta_dot_max{0.0};     ///< max |theta'|, refined between samples [rad/s]
  double t_theta_dot_max{0.0};   ///< where it occurs [s]
  double radius_initial{0.0};    ///< [m]
  double radius_final{0.0};      ///< [m]
  double l_w_initial{0.0};       ///< [m]
  double l_w_final{0.0};         ///< [m]
  double torque_max{0.0};        ///< max |M| over the samples [N m]
  std::vector<CwuPhase> phases;  ///< in time order; boundaries located to 1e-9 s
  std::vector<CwuEvent> events;  ///< in time order
};

struct CwuResult {
  CwuForm form{CwuForm::kExact};
  CwuStatus status{CwuStatus::kCompleted};
  std::string message;  ///< why the run stopped early (empty when completed)
  std::vector<CwuSample> samples;
  CwuSummary summary;
};

/// Follows the load trajectory's vertical coordinate (trajectory.sample(t).position.y(), its
/// velocity and acceleration) from start_time() to end_time(), with theta = 0 at the start.
/// Throws InvalidArgument for bad settings; trouble along the way (out of range, singular) is
/// reported in the result with the samples up to it.
[[nodiscard]] CwuResult cwu_kinematics(const WinchGeometry& geometry, const Trajectory& trajectory,
                                       const CwuSettings& settings = {});

/// The seed's CWUSOFT case (sec. 3.6-3.7): two-cylinder winch R_i0 = 0.0136 m, R~_i0 = 0.014 m,
/// rope d = 2 eps = 0.8 mm [I], 8 layers [A]; pulley a = 0.147 m, b = 0.045 m; 0.064 kg lifted
/// from y = -0.815 m to -0.335 m in 8.2 s, trapezoidal speed, max 0.063 m/s, so
/// t_a = 8.2 - 0.48 / 0.063 = 0.581 s [I]; the winding starts in the con sector of layer 1
/// (R = r1 + 1.5 d = 14.8 mm) placed so that the con phase ends at t = 0.48 s [I, from the seed's
/// Fig. 26 phases]. The seed's motor (12 V, 20 W geared DC) is not part of it.
struct CwuCase {
  WinchGeometry geometry;
  Trajectory trajectory;
  double load_mass{0.0};  ///< [kg]
  double gravity{9.81};   ///< [m/s^2]
};
[[nodiscard]] CwuCase cwusoft_seed_case();

/// The CWUSOFT figures the seed reports (sec. 3.6-3.7) [S].
struct CwusoftSeedFigures {
  static constexpr double theta_total = 28.82;        ///< [rad]
  static constexpr double theta_dot_max = 4.235;      ///< [rad/s]
  static constexpr double radius_first_con = 0.0148;  ///< [m]
  static constexpr double con_end = 0.48;             ///< first con phase 0 - 0.48 s
  static constexpr double smvar_end = 1.26;           ///< first smvar phase 0.48 - 1.26 s
  static constexpr double theta_experiment = 27.3;    ///< [rad]
};

}  // namespace cdpr
