/// @file
/// Wrench-feasible and wrench-closure workspace of any cable robot on a grid (issues 11, 12;
/// docs/workspace.md). Every grid point is the carrier point A at a fixed orientation, classified
/// by three criteria:
///
/// - kinematic: the whole carrier inside the frame box (a point mass strictly below the lowest
///   anchor), every cable longer than 1e-9 m, and the run structure matrix M = A^T B^T (its `dof`
///   rows) with condition number <= max_condition;
/// - wrench-feasible: kinematic, and for gravity plus EVERY vertex of the external wrench box some
///   run tensions T in [t_min, t_max] give M T + w = 0 (exact: distribute_tensions, kExact);
/// - wrench-closure: kinematic, runs > dof, and some T >= 1 N lies in ker M (exact: an LP);
/// - actuator (with drives, any robot): wrench-feasible, and the drives can hold the carrier
///   there and move it through the point with the task's speed and acceleration along every
///   direction, under every vertex of the wrench box (ActuatorEvaluator, drive_envelope.hpp).
///
/// M is A^T B^T because the bounds hold per rope run and a run over several cables pulls on each
/// of them (f = B^T T); with one cable per run B = I and M = A^T.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cdpr/dynamics/drive_envelope.hpp"
#include "cdpr/kinematics/cable_geometry.hpp"
#include "cdpr/kinematics/pose.hpp"
#include "cdpr/kinematics/workspace.hpp"
#include "cdpr/model/cable_robot.hpp"
#include "cdpr/types.hpp"

namespace cdpr {

/// Grid points per axis accepted (the grid has resolution^3 points).
inline constexpr int kMinWorkspaceResolution = 2;
inline constexpr int kMaxWorkspaceResolution = 201;
/// The closure LP asks for every run tension >= this in ker M [N] (any positive value gives the
/// same answer: the kernel is a cone).
inline constexpr double kClosureTension = 1.0;

struct WrenchWorkspaceOptions {
  int resolution{21};  ///< points per axis, in [kMinWorkspaceResolution, kMaxWorkspaceResolution]
  /// Carrier orientation, roll-pitch-yaw about fixed axes (R = Rz Ry Rx) [rad]; empty: the model's
  /// reference orientation. Rigid bodies only.
  std::optional<Vec3> orientation;
  /// Half-widths h of the external wrench box |w_i| <= h_i about A in W [N, N m] (>= 0, finite);
  /// a point mass takes forces only (moment half-widths must be 0).
  Vec6 wrench_half_widths{Vec6::Zero()};
  /// Run tension bounds [N]; empty: the model's min_tension / max_tension. max_tension may be
  /// +infinity (no upper bound): feasibility is then decided by the LP of the closure test.
  std::optional<double> min_tension;
  std::optional<double> max_tension;
  double max_condition{kMaxJacobianCondition};  ///< bound on cond(M) [-]
  /// The actuator criterion: the drives and the task. Empty: not evaluated.
  struct Actuators {
    /// The 3-winch point-mass path: the robot's 3-DOF core (the same geometry; it must outlive
    /// the evaluation) and its `drives`, in the task's moment map. Null: the general plant of
    /// the robot (any carrier and winch count) on `robot_drives`.
    const RobotModel* model{nullptr};
    DriveTrains drives{};
    std::vector<DriveTrain> robot_drives;  ///< one per winch, in winch order (general plant)
    ActuatorTask task;
  };
  std::optional<Actuators> actuators;
  int threads{0};  ///< worker threads; 0: all cores
  /// Polled per block of points; once set the remaining points are skipped and the result is
  /// marked interrupted (nullptr: never).
  const std::atomic<bool>* stop{nullptr};
};

/// Why a point is not kinematic or not wrench-feasible (the first failing test, in this order).
enum class Binding : std::uint8_t {
  kNone,          ///< kinematic and wrench-feasible
  kAboveAnchors,  ///< a point mass not strictly below the lowest anchor
  kOutsideBox,    ///< `index`: a cable whose attachment point leaves the frame box
  kZeroLength,    ///< `index`: a cable of zero length (attachment on its anchor)
  kSingular,      ///< cond(M) > max_condition (or fewer runs than dof)
  kMinTension,    ///< `index` (run, or -1 with no upper bound) below t_min at `vertex`
  kMaxTension,    ///< `index` (run) above t_max at `vertex`
};

/// One classified grid point (16 bytes, no padding: points compare bytewise).
struct WrenchWorkspacePoint {
  bool kinematic{false};
  bool wrench_feasible{false};
  bool wrench_closure{false};
  Binding binding{Binding::kNone};
  std::int8_t index{-1};  ///< cable or run of the binding; -1: none
  /// Wrench-box vertex of a tension binding: bit i set = +h_i, clear = -h_i (axes with h_i = 0
  /// have their bit clear); -1: none.
  std::int8_t vertex{-1};
  // The actuator criterion (evaluated at wrench-feasible points when options.actuators is set):
  // the drives' worst instant (ActuatorCheck), also where it passes.
  bool actuator_feasible{false};
  ActuatorLimit actuator_limit{ActuatorLimit::kNone};
  std::int8_t actuator_winch{-1};
  ActuatorMode actuator_mode{ActuatorMode::kHold};
  std::int8_t actuator_direction{-1};  ///< ActuatorEvaluator::directions() index; -1: hold
  std::int8_t actuator_vertex{-1};     ///< wrench-box vertex code as `vertex`; -1: not evaluated
  float actuator_ratio{0.0F};          ///< worst value / limit [-] (> 1: infeasible)
};

/// Count, volume (count x cell volume) and fraction of the frame box of one criterion.
struct WorkspaceMeasure {
  std::size_t points{0};
  double volume_m3{0.0};
  double fraction{0.0};
};

/// The largest axis-aligned box of grid points that are all wrench-feasible (most points).
struct InscribedBox {
  bool found{false};
  std::array<int, 3> first{0, 0, 0};  ///< grid indices of its lowest corner point
  std::array<int, 3> count{0, 0, 0};  ///< points along x, y, z
  Vec3 min_point{Vec3::Zero()};       ///< centre of the first grid point [m]
  Vec3 max_point{Vec3::Zero()};       ///< centre of the last grid point [m]
  /// The cells of those points: count_x count_y count_z x cell volume [m^3]
  double volume_m3{0.0};
};

struct WrenchWorkspaceResult {
  int resolution{0};
  int dof{0};
  Vec3 lower{Vec3::Zero()};        ///< frame box corner (0, 0, -v) [m]
  Vec3 cell{Vec3::Zero()};         ///< cell size (d, s, v) / resolution [m]
  Vec3 orientation{Vec3::Zero()};  ///< the roll-pitch-yaw used [rad] (zero for a point mass)
  double min_tension{0.0};         ///< [N]
  double max_tension{0.0};         ///< [N] (may be +inf)
  int wrench_vertices{1};          ///< vertices of the wrench box checked per point
  /// Index (iz * M + iy) * M + ix, x fastest; point = lower + (i + 1/2) cell.
  std::vector<WrenchWorkspacePoint> points;
  WorkspaceMeasure kinematic, wrench_feasible, wrench_closure;
  bool actuator_evaluated{false};   ///< options.actuators was set
  WorkspaceMeasure actuator;        ///< points feasible for the actuator criterion
  InscribedBox inscribed;           ///< of the wrench-feasible points
  InscribedBox inscribed_actuator;  ///< of the actuator-feasible points (when evaluated)
  int threads{0};                   ///< threads used
  bool interrupted{false};          ///< options.stop was set: the points and figures are incomplete
  double wall_time_s{0.0};

  /// The point at grid indices (ix, iy, iz).
  [[nodiscard]] const WrenchWorkspacePoint& at(int ix, int iy, int iz) const {
    const auto u = [](int i) { return static_cast<std::size_t>(i); };
    return points[(u(iz) * u(resolution) + u(iy)) * u(resolution) + u(ix)];
  }
  [[nodiscard]] Vec3 position(int ix, int iy, int iz) const {
    return lower + Vec3((ix + 0.5) * cell.x(), (iy + 0.5) * cell.y(), (iz + 0.5) * cell.z());
  }
};

/// The per-point classification, prepared once for a robot and options. classify() is const,
/// thread-safe and allocation-free. Keeps a reference: the robot must outlive the evaluator.
class WrenchWorkspaceEvaluator {
 public:
  /// Throws InvalidArgument on bad options (resolution out of bounds, non-finite or negative
  /// half-widths, moments on a point mass, an orientation for a point mass, bad bounds or
  /// max_condition, threads < 0; actuators: a RobotModel for a robot that is not a 3-winch
  /// point mass, drives not one per winch, an unbounded t_max on the general plant).
  WrenchWorkspaceEvaluator(const CableRobot& robot, const WrenchWorkspaceOptions& options);

  [[nodiscard]] WrenchWorkspacePoint classify(const Vec3& position) const;

  [[nodiscard]] const CableRobot& robot() const noexcept { return robot_; }
  [[nodiscard]] const Quat& orientation() const noexcept { return orientation_; }
  [[nodiscard]] const Vec3& orientation_rpy() const noexcept { return orientation_rpy_; }
  [[nodiscard]] double min_tension() const noexcept { return t_min_; }
  [[nodiscard]] double max_tension() const noexcept { return t_max_; }
  [[nodiscard]] int num_vertices() const noexcept { return num_vertices_; }
  /// The external wrench of vertex k of num_vertices() (without gravity) and its bit code.
  [[nodiscard]] const Vec6& vertex_wrench(int k) const {
    return vertices_.at(static_cast<std::size_t>(k));
  }
  [[nodiscard]] int vertex_code(int k) const {
    return vertex_codes_.at(static_cast<std::size_t>(k));
  }
  /// The actuator criterion, when the options set one.
  [[nodiscard]] const std::optional<ActuatorEvaluator>& actuators() const noexcept {
    return actuators_;
  }
  /// cond(M) of the `dof` rows of M (6 x runs, runs >= dof): +inf when rank-deficient.
  [[nodiscard]] double condition_number(const StructureMatrix& M) const;
  /// M = A^T B^T at a pose (6 x runs) from a cable state.
  [[nodiscard]] StructureMatrix run_structure(const CableState& state) const;

 private:
  const CableRobot& robot_;
  WrenchWorkspaceOptions options_;
  int dof_{3};
  bool identity_routing_{true};
  RunCableMatrix routing_;  // B (runs x cables)
  Quat orientation_{Quat::Identity()};
  Mat3 rotation_{Mat3::Identity()};
  Vec3 orientation_rpy_{Vec3::Zero()};
  double lowest_anchor_{0.0};
  double t_min_{0.0};
  double t_max_{0.0};
  double box_eps_{0.0};
  int num_vertices_{1};
  std::array<Vec6, 64> vertices_{};
  std::array<int, 64> vertex_codes_{};
  std::optional<ActuatorEvaluator> actuators_;
};

/// Classifies every grid point in parallel (cdpr::parallel_for) and summarises; the points and
/// figures are bit-identical for any thread count. Throws InvalidArgument as the evaluator does.
[[nodiscard]] WrenchWorkspaceResult evaluate_wrench_workspace(
    const CableRobot& robot, const WrenchWorkspaceOptions& options);

/// The largest axis-aligned box of true cells in a resolution^3 mask indexed as the points
/// (x fastest): the most cells, the first found in a fixed scan order. Exact, O(M^4).
[[nodiscard]] InscribedBox largest_inscribed_box(const std::vector<bool>& mask, int resolution);

/// Decides exactly (up to round-off, finite simplex) whether some s >= 0 solves M s = b, with
/// the `dof` rows of M (6 x n). Allocation-free. The closure test and the unbounded feasibility
/// use it.
[[nodiscard]] bool nonnegative_solution_exists(const StructureMatrix& M, const Vec6& b, int dof);

/// The actuator binding of a point as text: "none" (not evaluated, or no rating applies), else
/// "LIMIT:WINCH@MODE" (e.g. "gear_torque:M3@brake"); the mode is followed by the direction
/// (e.g. "brake(+x-z)") and, with a wrench box, "/VERTEX" (e.g. "/+fy").
[[nodiscard]] std::string actuator_binding_text(const CableRobot& robot,
                                                const WrenchWorkspacePoint& point,
                                                const WrenchWorkspaceEvaluator& evaluator,
                                                const Vec6& half_widths);

/// The binding as text: "none", "above_anchors", "outside_box:CABLE", "zero_length:CABLE",
/// "singular", "t_min:RUN", "t_max:RUN@+fx-mz" (the vertex signs of the axes with h_i > 0).
[[nodiscard]] std::string binding_text(const CableRobot& robot, const WrenchWorkspacePoint& point,
                                       const Vec6& half_widths);

}  // namespace cdpr
