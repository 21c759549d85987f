#include "cdpr/model/cable_robot.hpp"

#include <algorithm>

#include <Eigen/Dense>

#include "cdpr/cwu/cwu_kinematics.hpp"
#include "model_checks.hpp"

namespace cdpr {
namespace {

using internal::fmt_number;
using internal::index;
using internal::IssueList;

std::string count_text(std::size_t n, const char* what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

}  // namespace

CableRobot::CableRobot(ModelSpec spec) : spec_(std::move(spec)) {
  if (spec_.anchors.empty()) spec_.anchors = box_corner_anchors(spec_.box);
  IssueList issues;
  internal::validate_structure(issues, spec_);
  internal::validate_rigid_body(issues, spec_);
  if (!issues.empty()) throw ModelError(issues.take());
  if (spec_.inertia) inertia_ = *spec_.inertia;
  // a hanging carrier (all cables at one point) has 3 DOF held by the cables; gravity sets its
  // tilt and its yaw is neutral
  hanging_ = internal::hanging_point(spec_);
  const bool hanging = hanging_.has_value();
  const int dofs = hanging ? 3 : dof();
  const char* body = hanging                 ? "a rigid body hanging from one point (3 DOF held)"
                     : spec_.is_rigid_body() ? "a 6-DOF rigid body"
                                             : "a 3-DOF point mass";

  // cables: segments with the same anchor and attachment point are one geometric line
  const auto& segments = spec_.segments;
  segment_cable_.assign(segments.size(), -1);
  std::vector<Vec3> anchor_points, attachment_points;
  for (std::size_t j = 0; j < segments.size(); ++j) {
    for (std::size_t q = 0; q < j; ++q) {
      if (segments[q].anchor == segments[j].anchor && segments[q].p_AC == segments[j].p_AC) {
        segment_cable_[j] = segment_cable_[q];
        break;
      }
    }
    if (segment_cable_[j] < 0) {
      segment_cable_[j] = static_cast<int>(cable_first_segment_.size());
      cable_first_segment_.push_back(static_cast<int>(j));
      anchor_points.push_back(spec_.anchors[index(segments[j].anchor)].p_W);
      attachment_points.push_back(segments[j].p_AC);
    }
  }
  const auto num_lines = static_cast<Eigen::Index>(cable_first_segment_.size());
  cables_.anchors.resize(3, num_lines);
  cables_.attachments.resize(3, num_lines);
  for (Eigen::Index l = 0; l < num_lines; ++l) {
    cables_.anchors.col(l) = anchor_points[static_cast<std::size_t>(l)];
    cables_.attachments.col(l) = attachment_points[static_cast<std::size_t>(l)];
  }

  // counts the degrees of freedom ask for
  const std::size_t winches = spec_.winches.size();
  if (num_lines < dofs) {
    issues.add("segments", std::string(body) + " needs at least " + std::to_string(dofs) +
                               " cables (segments on distinct anchor-attachment lines), got " +
                               std::to_string(num_lines));
  }
  if (winches < static_cast<std::size_t>(dofs)) {
    issues.add("winches", std::string(body) + " needs at least " + std::to_string(dofs) +
                              " winches to control its pose, got " + std::to_string(winches));
  }
  if (!issues.empty()) throw ModelError(issues.take());

  // B: run-cable incidence; S: run-winch signs; radii
  const auto runs = static_cast<Eigen::Index>(spec_.runs.size());
  const auto num_w = static_cast<Eigen::Index>(winches);
  run_cables_ = RunCableMatrix::Zero(runs, num_lines);
  for (Eigen::Index r = 0; r < runs; ++r) {
    for (int s : spec_.runs[static_cast<std::size_t>(r)].segments) {
      run_cables_(r, segment_cable_[index(s)]) += 1.0;
    }
  }
  winch_runs_ = RunWinchMatrix::Zero(runs, num_w);
  winch_radii_.resize(num_w);
  for (Eigen::Index i = 0; i < num_w; ++i) {
    const auto& winch = spec_.winches[static_cast<std::size_t>(i)];
    try {
      windings_.push_back(winch.drum ? Winding::drum(*winch.drum)
                                     : Winding::constant(winch.radius));
      winch_radii_(i) = windings_.back().reference_radius();
    } catch (const InvalidArgument& e) {
      issues.add("winches[" + std::to_string(i) + (winch.drum ? "].drum" : "].radius"), e.what());
      windings_.emplace_back();
      winch_radii_(i) = 0.0;
    }
    winch_names_.push_back(winch.name);
    for (const auto& drive : winch.runs) winch_runs_(drive.run, i) += drive.sign;
  }
  if (!issues.empty()) throw ModelError(issues.take());

  // routing: every winch changes some run independently (rank S = winches), and every
  // run-length change the cables make is one the winches can produce (B in the span of S)
  const Eigen::MatrixXd S = winch_runs_;
  const Eigen::MatrixXd B = run_cables_;
  const Eigen::FullPivLU<Eigen::MatrixXd> s_lu(S);
  if (s_lu.rank() < num_w) {
    issues.add("winches",
               "the routing is singular everywhere: the winches' rope runs are "
               "linearly dependent (rank " +
                   std::to_string(s_lu.rank()) + " < " + count_text(winches, "winch") +
                   "), so some winch motion changes no rope length");
    throw ModelError(issues.take());
  }
  const Eigen::MatrixXd C = S.completeOrthogonalDecomposition().solve(B);
  if ((B - S * C).cwiseAbs().maxCoeff() > 1e-9) {
    issues.add("runs",
               "the routing over-constrains the carrier: some run lengths change in a way "
               "no winch motion reproduces (check the run-winch assignment)");
    throw ModelError(issues.take());
  }

  // the reference pose
  reference_pose_.position = spec_.reference_position;
  reference_pose_.orientation =
      Quat(internal::rotation_from_rpy(spec_.reference_orientation)).normalized();
  if (!spec_.is_rigid_body()) {
    double lowest = spec_.anchors.front().p_W.z();
    for (const auto& anchor : spec_.anchors) lowest = std::min(lowest, anchor.p_W.z());
    if (spec_.reference_position.z() >= lowest) {
      issues.add("reference_position", "must lie strictly below the lowest anchor");
      throw ModelError(issues.take());
    }
  }

  // the cables must be able to push back in every direction of motion there: the structure
  // matrix [u_j; (R b_j) x u_j] (only its force rows for a point mass) has full row rank
  const Mat3 R = reference_pose_.rotation();
  Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxCables> A_T(6, num_lines);
  for (Eigen::Index l = 0; l < num_lines; ++l) {
    const Vec3 b_W = R * cables_.attachments.col(l);
    const Vec3 d = cables_.anchors.col(l) - reference_pose_.position - b_W;
    const double length = d.norm();
    if (!(length > internal::attachment_tolerance(spec_.box))) {
      issues.add("segments." + cable_name(static_cast<int>(l)),
                 "the cable has zero length at the reference pose: its attachment point lies on "
                 "its anchor");
      continue;
    }
    const Vec3 u = d / length;
    A_T.col(l) << u, b_W.cross(u);
  }
  if (!issues.empty()) throw ModelError(issues.take());
  const Eigen::MatrixXd rows = A_T.topRows(dofs);
  Eigen::FullPivLU<Eigen::MatrixXd> a_lu(rows);
  a_lu.setThreshold(1e-9);
  if (a_lu.rank() < dofs) {
    issues.add("reference_position",
               "the cables cannot act in every direction at the reference pose: their structure "
               "matrix has rank " +
                   std::to_string(a_lu.rank()) + " < " + std::to_string(dofs) +
                   " (check the anchors and attachment points)");
    throw ModelError(issues.take());
  }
}

const std::string& CableRobot::cable_name(int cable) const {
  return spec_.segments.at(index(cable_first_segment_.at(index(cable)))).name;
}

int CableRobot::cable_anchor(int cable) const {
  return spec_.segments.at(index(cable_first_segment_.at(index(cable)))).anchor;
}

int CableRobot::cable_of_segment(int segment) const { return segment_cable_.at(index(segment)); }

CableRobot CableRobot::point_mass_twin() const {
  if (!hanging_) {
    throw InvalidArgument("model '" + spec_.name +
                          "': only a carrier hanging from one point has a point-mass twin");
  }
  ModelSpec twin = spec_;
  twin.inertia.reset();
  twin.center_of_mass = Vec3::Zero();
  twin.reference_orientation = Vec3::Zero();
  return CableRobot(std::move(twin));
}

Vec6 CableRobot::gravity_wrench(const Pose& pose) const {
  const Vec3 f = spec_.carrier_mass * Vec3(0.0, 0.0, -spec_.gravity);
  Vec6 w;
  w << f, (pose.rotation() * spec_.center_of_mass).cross(f);
  return w;
}

}  // namespace cdpr
