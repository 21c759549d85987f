#include "general_ik.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/QR>
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "cdpr/error.hpp"
#include "cdpr/kinematics/cable_geometry.hpp"
#include "cdpr/kinematics/pose_solver.hpp"
#include "exit_codes.hpp"

namespace cdpr::cli {
namespace {

using Json = nlohmann::ordered_json;

template <typename Vector>
Json list(const Vector& v) {
  Json out = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v(i));
  return out;
}

bool inside(const Box& box, const Vec3& p) {
  return p.x() >= 0.0 && p.x() <= box.d && p.y() >= 0.0 && p.y() <= box.s && p.z() >= -box.v &&
         p.z() <= 0.0;
}

// theta = diag(1/R) S^+ B (l - l_ref): each winch's angle from the run lengths it changes
// (docs/model-format.md sec. 4).
WinchVector winch_angles(const CableRobot& robot, const CableVector& lengths,
                         const CableVector& reference) {
  const Eigen::MatrixXd S = robot.winch_runs();
  const Eigen::VectorXd runs = robot.run_cables() * (lengths - reference);
  const Eigen::VectorXd paid = S.completeOrthogonalDecomposition().solve(runs);
  WinchVector theta(robot.num_winches());
  for (int i = 0; i < robot.num_winches(); ++i) theta(i) = paid(i) / robot.winch_radii()(i);
  return theta;
}

// Every point of the carrier inside the box: "" or the reason, naming the point.
std::string outside_box(const CableRobot& robot, const Pose& pose, const Vec6& xyz_rpy,
                        const char* command) {
  const CableSet& cables = robot.cables();
  const Mat3 R = pose.rotation();
  for (int j = -1; j < cables.size(); ++j) {
    const Vec3 p = j < 0 ? pose.position : Vec3(pose.position + R * cables.attachments.col(j));
    if (!inside(robot.box(), p)) {
      return fmt::format(
          "cdprsim {}: at pose ({:g}, {:g}, {:g}) m, ({:g}, {:g}, {:g}) rad the {} lies at "
          "({:.4f}, {:.4f}, {:.4f}) m, outside the frame box [0, {:g}] x [0, {:g}] x [{:g}, 0] m",
          command, xyz_rpy(0), xyz_rpy(1), xyz_rpy(2), xyz_rpy(3), xyz_rpy(4), xyz_rpy(5),
          j < 0 ? std::string("carrier point A")
                : "attachment of cable '" + robot.cable_name(j) + "'",
          p.x(), p.y(), p.z(), robot.box().d, robot.box().s, -robot.box().v);
    }
  }
  return "";
}

// The tensions holding a wrench: distributed over the rope runs (a run has one tension, bounded
// by [t_min, t_max]; B^T maps them to the cables), so a routing whose cables share runs gets
// cable forces its ropes can produce. With one run per cable (B = I) it is the cable problem.
struct Held {
  TensionDistribution runs;
  CableVector tensions;         // cable forces B^T T [N]
  double wrench_residual{0.0};  // |A^T t + w| over all six rows [N, N m]
};

Held hold(const CableRobot& robot, const CableState& state, const Vec6& wrench,
          TensionMethod method, bool hanging) {
  const auto Bt = robot.run_cables().transpose();
  const StructureMatrix run_structure = state.structure * Bt;
  Held held;
  // a hanging carrier: the moment rows are (R b0) x the force rows, balanced with them
  held.runs = distribute_tensions(run_structure, wrench, robot.min_tension(), robot.max_tension(),
                                  method, hanging ? 3 : robot.dof());
  held.tensions = Bt * held.runs.tensions;
  held.wrench_residual = (state.structure * held.tensions + wrench).norm();
  return held;
}

double tilt_of(const Pose& pose) {
  return std::acos(std::clamp(pose.rotation()(2, 2), -1.0, 1.0));  // carrier z from vertical
}

Json hanging_json(const CableRobot& robot, const Vec3& b0, const Pose& pose) {
  return {{"point", list(b0)},
          {"center_of_mass", list(robot.center_of_mass())},
          {"tilt", tilt_of(pose)},
          {"orientation",
           "static hanging equilibrium: every cable meets at the hanging point, the centre of "
           "mass hangs straight below it; the yaw rz about the vertical is neutral and kept"}};
}

}  // namespace

std::optional<Vec3> hanging_point(const CableRobot& robot) {
  if (!robot.is_rigid_body() || robot.num_cables() == 0) return std::nullopt;
  const auto& b = robot.cables().attachments;
  const Box& box = robot.box();
  const double tol = 1e-6 * std::max({box.d, box.s, box.v, 1.0});
  for (Eigen::Index j = 1; j < b.cols(); ++j) {
    if ((b.col(j) - b.col(0)).norm() > tol) return std::nullopt;
  }
  return Vec3(b.col(0));
}

Quat hanging_orientation(const Vec3& lever, double yaw) {
  // Rx turns (ly, lz) onto (0, -rho), then Ry turns (lx, 0, -rho) onto (0, 0, -|l|); Rz leaves
  // a vertical vector vertical, so the yaw is free
  const double rho = std::hypot(lever.y(), lever.z());
  double rx = rho > 0.0 ? -std::numbers::pi / 2.0 - std::atan2(lever.z(), lever.y()) : 0.0;
  if (rx <= -std::numbers::pi) rx += 2.0 * std::numbers::pi;
  const double ry = std::atan2(lever.x(), rho);
  Vec6 rpy;
  rpy << 0.0, 0.0, 0.0, rx, ry, yaw;
  return pose_from_xyz_rpy(rpy).orientation;
}

int run_general_ik(const CableRobot& robot, const GeneralIkOptions& options) {
  const std::optional<Vec3> b0 = hanging_point(robot);
  Pose pose = options.pose ? pose_from_xyz_rpy(*options.pose) : robot.reference_pose();
  if (options.position) pose.position = *options.position;
  if (b0) {
    // a force at A = H has no moment about H; any other load would turn the pendulum
    if (options.external_wrench.tail<3>() != Vec3::Zero() ||
        (*b0 != Vec3::Zero() && options.external_wrench.head<3>() != Vec3::Zero())) {
      fmt::print(stderr,
                 "cdprsim ik: '{}' hangs from one point: an external load must be a force at "
                 "that point (--force, or --wrench with MX MY MZ = 0), not a moment about it\n",
                 robot.name());
      return kExitUsage;
    }
    const double yaw =
        options.pose ? (*options.pose)(5) : xyz_rpy_from_pose(robot.reference_pose())(5);
    pose.orientation = hanging_orientation(robot.center_of_mass() - *b0, yaw);
  }
  const Vec6 xyz_rpy = xyz_rpy_from_pose(pose).array() + 0.0;  // + 0: no -0 printed
  const CableSet& cables = robot.cables();
  if (const std::string error = outside_box(robot, pose, xyz_rpy, "ik"); !error.empty()) {
    fmt::print(stderr, "{}\n", error);
    return kExitInfeasible;
  }
  const CableState state = cable_state(cables, pose);
  const CableVector reference = cable_lengths(cables, robot.reference_pose());
  const WinchVector theta = winch_angles(robot, state.lengths, reference);
  const Vec6 wrench = robot.gravity_wrench(pose) + options.external_wrench;
  const Held held = hold(robot, state, wrench, options.method, b0.has_value());
  const TensionDistribution& td = held.runs;
  const char* method = options.method == TensionMethod::kExact ? "exact" : "closed_form";

  Json out;
  out["model"] = robot.name();
  out["dof"] = robot.dof();
  out["pose"] = list(xyz_rpy);
  out["pose_convention"] =
      "x y z of point A [m], then roll-pitch-yaw rx ry rz about the fixed world axes, "
      "R = Rz(rz) Ry(ry) Rx(rx) [rad]";
  Json names = Json::array();
  for (int j = 0; j < cables.size(); ++j) names.push_back(robot.cable_name(j));
  out["cable_names"] = names;
  out["lengths"] = list(state.lengths);
  out["winch_names"] = robot.winch_names();
  out["winch_angles"] = list(theta);
  Json rows = Json::array();
  for (int r = 0; r < 6; ++r) rows.push_back(list(state.structure.row(r)));
  out["structure_matrix"] = rows;
  out["wrench"] = list(wrench);
  out["external_wrench"] = list(options.external_wrench);
  out["tension_method"] = method;
  out["tensions"] = list(held.tensions);
  out["tension_bounds"] = Json::array({robot.min_tension(), robot.max_tension()});
  out["feasible"] = td.feasible;
  out["wrench_residual"] = held.wrench_residual;
  out["bound_violation"] = td.bound_violation;
  Json run_names = Json::array();
  for (const auto& run : robot.spec().runs) run_names.push_back(run.name);
  out["run_names"] = run_names;
  out["run_tensions"] = list(td.tensions);
  if (b0) out["hanging"] = hanging_json(robot, *b0, pose);
  if (options.json) {
    fmt::print("{}\n", out.dump(2));
    return kExitOk;
  }
  fmt::print(
      "model {} ({}-DOF) at x y z = ({:.6f}, {:.6f}, {:.6f}) m, rx ry rz = ({:.6f}, "
      "{:.6f}, {:.6f}) rad\n",
      robot.name(), robot.dof(), xyz_rpy(0), xyz_rpy(1), xyz_rpy(2), xyz_rpy(3), xyz_rpy(4),
      xyz_rpy(5));
  if (b0) {
    fmt::print(
        "hanging carrier: every cable meets at ({:g}, {:g}, {:g}) m (carrier frame); the pose "
        "is the static equilibrium, centre of mass straight below, tilt {:.6f} rad ({:.3f} deg), "
        "yaw rz neutral (kept)\n",
        b0->x(), b0->y(), b0->z(), tilt_of(pose), tilt_of(pose) * 180.0 / std::numbers::pi);
  }
  fmt::print(
      "wrench held (gravity + external) [N, N m]: {:.4f} {:.4f} {:.4f} {:.4f} {:.4f} "
      "{:.4f}\n",
      wrench(0), wrench(1), wrench(2), wrench(3), wrench(4), wrench(5));
  fmt::print("{:<10} {:>12} {:>12}\n", "cable", "length [m]", "T [N]");
  for (int j = 0; j < cables.size(); ++j) {
    fmt::print("{:<10} {:>12.6f} {:>12.3f}\n", robot.cable_name(j), state.lengths(j),
               held.tensions(j));
  }
  fmt::print("winch angles [rad]:");
  for (int i = 0; i < theta.size(); ++i) {
    fmt::print(" {}={:.6f}", robot.winch_names()[static_cast<std::size_t>(i)], theta(i));
  }
  fmt::print("\n");
  fmt::print("tensions ({}, bounds [{:g}, {:g}] N): {}\n", method, robot.min_tension(),
             robot.max_tension(),
             td.feasible ? "feasible"
                         : fmt::format("INFEASIBLE (bound violation {:.3f} N, wrench residual "
                                       "{:.3g})",
                                       td.bound_violation, td.wrench_residual));
  return kExitOk;
}

namespace {

// The cable lengths the winch angles give: B (l - l_ref) = S diag(R) theta, solvable for l when
// every cable's length shows in some run (B of full column rank). Empty with a message if not.
std::optional<CableVector> lengths_from_angles(const CableRobot& robot, const WinchVector& theta,
                                               std::string& error) {
  const Eigen::MatrixXd B = robot.run_cables();
  const Eigen::VectorXd runs = robot.winch_runs() * robot.winch_radii().cwiseProduct(theta);
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(B);
  if (qr.rank() < B.cols()) {
    error = fmt::format(
        "cdprsim fk: the winch angles of '{}' fix its {} rope-run lengths but not its {} cable "
        "lengths (the runs pass the cables with rank {}): give --lengths",
        robot.name(), B.rows(), B.cols(), qr.rank());
    return std::nullopt;
  }
  const Eigen::VectorXd change = qr.solve(runs);
  if ((B * change - runs).norm() > 1e-9 * std::max(1.0, runs.norm())) {
    error = "cdprsim fk: these winch angles change the rope runs in a way no cable lengths do";
    return std::nullopt;
  }
  return CableVector(cable_lengths(robot.cables(), robot.reference_pose()) + change);
}

// Lengths no pose meets, because some cables are too long: the carrier hangs on a subset of
// min_taut..max_taut cables, the others slack (no longer than their length at that pose). Of
// the subsets whose pose converges with tensions in [0, t_max] (physics, not the control
// floor t_min) the one with the lowest centre of mass is taken: the least potential energy.
// Tensions of slack cables are 0.
struct SlackHang {
  PoseSolveResult result;
  std::vector<int> slack;
};

std::optional<SlackHang> hang_on_fewer(const CableSet& cables, const CableVector& lengths,
                                       const Pose& start, const PoseSolveOptions& solve,
                                       double tolerance, int min_taut, int max_taut,
                                       const CableRobot* rigid) {
  const int m = cables.size();
  std::optional<SlackHang> best;
  double best_height = 0.0;
  for (unsigned mask = 1; mask < (1U << static_cast<unsigned>(m)); ++mask) {
    const int k = std::popcount(mask);
    if (k < min_taut || k > max_taut || k >= m) continue;
    CableSet subset;
    subset.anchors.resize(3, k);
    subset.attachments.resize(3, k);
    CableVector sub_lengths(k);
    int t = 0;
    for (int j = 0; j < m; ++j) {
      if ((mask >> static_cast<unsigned>(j)) & 1U) {
        subset.anchors.col(t) = cables.anchors.col(j);
        subset.attachments.col(t) = cables.attachments.col(j);
        sub_lengths(t++) = lengths(j);
      }
    }
    PoseSolveResult r;
    try {
      r = pose_from_lengths(subset, sub_lengths, start, Vec6::Zero(), solve);
    } catch (const InvalidArgument&) {
      continue;  // the start lies on an anchor of the subset
    }
    if (r.status != PoseSolveStatus::kConverged) continue;
    if (r.tensions.size() == 0) {
      // geometric (a rigid body on >= 6 cables): the tensions that hold its weight there
      const TensionDistribution td =
          distribute_tensions(cable_state(subset, r.pose).structure, rigid->gravity_wrench(r.pose),
                              0.0, rigid->max_tension(), TensionMethod::kExact);
      if (!td.feasible) continue;
      r.tensions = td.tensions;
    }
    const CableVector at_pose = cable_lengths(cables, r.pose);
    SlackHang hang{r, {}};
    hang.result.tensions = CableVector::Zero(m);
    bool slack_ok = true;
    for (int j = 0, q = 0; j < m; ++j) {
      if ((mask >> static_cast<unsigned>(j)) & 1U) {
        hang.result.tensions(j) = r.tensions(q++);
      } else if (at_pose(j) > lengths(j) + tolerance) {
        slack_ok = false;  // this cable would be stretched beyond its length
      } else {
        hang.slack.push_back(j);  // dropped: shorter than its length, or just meeting it
      }
    }
    if (!slack_ok) continue;
    // at equal height the larger taut set (a dropped cable at exactly its length is taut)
    const double height = (r.pose.position + r.pose.rotation() * solve.weight.com_offset).z();
    if (!best || height < best_height - tolerance ||
        (height <= best_height + tolerance && k > m - static_cast<int>(best->slack.size()))) {
      best = hang;
      best_height = height;
    }
  }
  if (best) best->result.status = PoseSolveStatus::kSlackCable;
  return best;
}

}  // namespace

int run_general_fk(const CableRobot& robot, const GeneralFkOptions& options) {
  const int m = robot.num_cables();
  const auto usage = [](const std::string& message) {
    fmt::print(stderr, "{}\n", message);
    return kExitUsage;
  };
  if (options.lengths.empty() == options.winch_angles.empty()) {
    return usage(fmt::format(
        "cdprsim fk: '{}' is a {}-DOF {}: give either --lengths L1 .. L{} [m] (one per cable) or "
        "--angles with one angle per winch ({}) [rad]",
        robot.name(), robot.dof(), robot.is_rigid_body() ? "rigid body" : "point mass", m,
        robot.num_winches()));
  }
  CableVector lengths(m);
  if (!options.lengths.empty()) {
    if (static_cast<int>(options.lengths.size()) != m) {
      std::string names;
      for (int j = 0; j < m; ++j) names += (j ? " " : "") + robot.cable_name(j);
      return usage(
          fmt::format("cdprsim fk: '{}' has {} cables ({}): --lengths takes {} numbers, "
                      "got {}",
                      robot.name(), m, names, m, options.lengths.size()));
    }
    for (int j = 0; j < m; ++j) lengths(j) = options.lengths[static_cast<std::size_t>(j)];
  } else {
    if (static_cast<int>(options.winch_angles.size()) != robot.num_winches()) {
      return usage(fmt::format("cdprsim fk: '{}' has {} winches: --angles takes {} numbers, got {}",
                               robot.name(), robot.num_winches(), robot.num_winches(),
                               options.winch_angles.size()));
    }
    WinchVector theta(robot.num_winches());
    for (int i = 0; i < theta.size(); ++i)
      theta(i) = options.winch_angles[static_cast<std::size_t>(i)];
    std::string error;
    const auto from_angles = lengths_from_angles(robot, theta, error);
    if (!from_angles) return usage(error);
    lengths = *from_angles;
  }
  for (int j = 0; j < m; ++j) {
    if (!(lengths(j) > 0.0)) {
      return usage(fmt::format("cdprsim fk: the length of cable '{}' must be > 0, got {:g} m",
                               robot.cable_name(j), lengths(j)));
    }
  }
  Pose guess = robot.reference_pose();
  if (options.guess.size() == 3) {
    guess.position = Vec3(options.guess[0], options.guess[1], options.guess[2]);
  } else if (options.guess.size() == 6) {
    guess = pose_from_xyz_rpy(Eigen::Map<const Vec6>(options.guess.data()));
  } else if (!options.guess.empty()) {
    return usage("cdprsim fk: --guess takes X Y Z [m] or X Y Z RX RY RZ [m, rad]");
  }

  // Solve. A hanging carrier: the point H where the cables meet is a point mass on the lengths
  // (with the weight at H for an equilibrium of 3 cables); the orientation then follows from
  // gravity, the yaw kept from the guess.
  const std::optional<Vec3> b0 = hanging_point(robot);
  PoseSolveOptions solve;
  solve.weight.force = Vec3(0.0, 0.0, -robot.mass() * robot.gravity());
  PoseSolveResult result;
  std::vector<int> slack;  // hanging on fewer cables: the slack ones
  const char* problem = "";
  try {
    if (b0) {
      CableSet at_point = robot.cables();
      at_point.attachments.setZero();
      Pose start = guess;
      start.position += guess.rotation() * *b0;
      result = pose_from_lengths(at_point, lengths, start, Vec6::Zero(), solve);
      const bool met =
          result.status == PoseSolveStatus::kConverged ||
          (result.status == PoseSolveStatus::kStalled && result.residual <= options.fit_tolerance);
      if (!met) {
        if (auto hang = hang_on_fewer(at_point, lengths, start, solve, options.fit_tolerance, 1, 3,
                                      nullptr)) {
          result = hang->result;
          slack = hang->slack;
        }
      }
      const Quat q = hanging_orientation(robot.center_of_mass() - *b0, xyz_rpy_from_pose(guess)(5));
      result.pose.position -= q.toRotationMatrix() * *b0;
      result.pose.orientation = q;
      problem = "hanging";
    } else {
      solve.weight.com_offset = robot.center_of_mass();
      result = pose_from_lengths(robot.cables(), lengths, guess, Vec6::Zero(), solve);
      const bool met =
          result.status == PoseSolveStatus::kConverged ||
          (result.status == PoseSolveStatus::kStalled && result.residual <= options.fit_tolerance);
      if (!met && robot.is_rigid_body()) {
        // up to three cables slack, the body held by the others
        if (auto hang = hang_on_fewer(robot.cables(), lengths, guess, solve, options.fit_tolerance,
                                      std::max(1, m - 3), m - 1, &robot)) {
          result = hang->result;
          slack = hang->slack;
        }
      }
      // as pose_from_lengths chooses: the lengths alone fix the pose, or with the weight
      problem = m >= (robot.is_rigid_body() ? 6 : 4) ? "geometric" : "equilibrium";
    }
  } catch (const InvalidArgument& e) {
    fmt::print(stderr, "cdprsim fk: {}\n", e.what());
    return kExitNumerical;
  }
  const Pose& pose = result.pose;
  const Vec6 xyz_rpy = xyz_rpy_from_pose(pose).array() + 0.0;  // + 0: no -0 printed
  // a least-squares pose (the solver stalls at full rank) that meets every length to within the
  // tolerance: redundant lengths rounded in print
  const bool fitted =
      result.status == PoseSolveStatus::kStalled && result.residual <= options.fit_tolerance;
  const bool solved = result.status == PoseSolveStatus::kConverged || fitted;
  std::string outside;
  if (solved || result.status == PoseSolveStatus::kSlackCable) {
    outside = outside_box(robot, pose, xyz_rpy, "fk");
  }
  // the tensions that hold the carrier there, in the model's bounds (ik's distribution)
  std::optional<Held> held;
  if (solved && outside.empty()) {
    held = hold(robot, cable_state(robot.cables(), pose), robot.gravity_wrench(pose),
                TensionMethod::kExact, b0.has_value());
  }

  Json out;
  out["model"] = robot.name();
  out["dof"] = robot.dof();
  out["problem"] = problem;
  Json names = Json::array();
  for (int j = 0; j < m; ++j) names.push_back(robot.cable_name(j));
  out["cable_names"] = names;
  out["lengths"] = list(lengths);
  if (!options.winch_angles.empty()) out["winch_angles"] = options.winch_angles;
  out["pose"] = list(xyz_rpy);
  out["pose_convention"] =
      "x y z of point A [m], then roll-pitch-yaw rx ry rz about the fixed world axes, "
      "R = Rz(rz) Ry(ry) Rx(rx) [rad]";
  out["status"] = to_string(result.status);
  out["iterations"] = result.iterations;
  out["residual"] = std::isfinite(result.residual) ? Json(result.residual) : Json(nullptr);
  out["fit_tolerance"] = options.fit_tolerance;
  if (b0) out["hanging"] = hanging_json(robot, *b0, pose);
  if (!slack.empty()) {
    Json slack_names = Json::array();
    for (const int j : slack) slack_names.push_back(robot.cable_name(j));
    out["slack_cables"] = slack_names;
    out["tensions"] = list(result.tensions);
  }
  if (held) {
    out["tensions"] = list(held->tensions);
    out["tension_bounds"] = Json::array({robot.min_tension(), robot.max_tension()});
    out["feasible"] = held->runs.feasible;
    out["wrench_residual"] = held->wrench_residual;
  }
  if (options.json) {
    fmt::print("{}\n", out.dump(2));
  } else {
    fmt::print(
        "model {} ({}-DOF), {} problem: status {} after {} iterations, length residual "
        "{:.3g} m\n",
        robot.name(), robot.dof(), problem, to_string(result.status), result.iterations,
        result.residual);
    if (fitted) {
      fmt::print("least-squares pose: the lengths agree with it to {:.3g} m (--tolerance {:g} m)\n",
                 result.residual, options.fit_tolerance);
    }
    fmt::print(
        "pose: x y z = ({:.12f}, {:.12f}, {:.12f}) m, rx ry rz = ({:.12f}, {:.12f}, "
        "{:.12f}) rad\n",
        xyz_rpy(0), xyz_rpy(1), xyz_rpy(2), xyz_rpy(3), xyz_rpy(4), xyz_rpy(5));
    if (b0) {
      fmt::print(
          "hanging carrier: static equilibrium pose (the lengths fix the hanging point, "
          "gravity the tilt {:.6f} rad; the yaw rz is neutral, kept from the guess)\n",
          tilt_of(pose));
    }
    if (!slack.empty()) {
      fmt::print("tensions [N] (hanging on fewer cables, the slack ones at 0):");
      for (int j = 0; j < m; ++j) fmt::print(" {}={:.3f}", robot.cable_name(j), result.tensions(j));
      fmt::print("\n");
    }
    if (held) {
      fmt::print("tensions [N]:");
      for (int j = 0; j < m; ++j) fmt::print(" {}={:.3f}", robot.cable_name(j), held->tensions(j));
      fmt::print(" ({} in [{:g}, {:g}] N)\n", held->runs.feasible ? "feasible" : "INFEASIBLE",
                 robot.min_tension(), robot.max_tension());
    }
  }
  if (!outside.empty()) {
    fmt::print(stderr, "{}\n", outside);
    return kExitInfeasible;
  }
  switch (result.status) {
    case PoseSolveStatus::kConverged:
      break;
    case PoseSolveStatus::kSlackCable:
      if (!slack.empty()) {
        std::string slack_names;
        for (const int j : slack)
          slack_names += (slack_names.empty() ? "'" : ", '") + robot.cable_name(j) + "'";
        fmt::print(stderr,
                   "cdprsim fk: slack cable: no pose meets every length; the carrier hangs on "
                   "the other cables, with cable(s) {} slack (longer than their anchor "
                   "distance); pose printed\n",
                   slack_names);
        return kExitInfeasible;
      }
      fmt::print(stderr,
                 "cdprsim fk: slack cable: the equilibrium at these lengths needs a negative "
                 "tension (min {:.3g} N); the carrier would hang on fewer cables\n",
                 result.tensions.size() > 0 ? result.tensions.minCoeff() : 0.0);
      return kExitInfeasible;
    case PoseSolveStatus::kMaxIterations:
    case PoseSolveStatus::kSingular:
    case PoseSolveStatus::kStalled:
      if (fitted) break;
      fmt::print(stderr,
                 "cdprsim fk: no pose has these cable lengths ({} after {} iterations, best "
                 "length residual {:.3g} m, --tolerance {:g} m): the lengths are unreachable or "
                 "inconsistent\n",
                 to_string(result.status), result.iterations, result.residual,
                 options.fit_tolerance);
      return kExitNumerical;
  }
  if (held && !held->runs.feasible) {
    fmt::print(stderr,
               "cdprsim fk: the cables cannot hold the carrier at this pose with tensions in "
               "[{:g}, {:g}] N (bound violation {:.3g} N): a cable would be slack or "
               "overloaded\n",
               robot.min_tension(), robot.max_tension(), held->runs.bound_violation);
    return kExitInfeasible;
  }
  return kExitOk;
}

}  // namespace cdpr::cli
