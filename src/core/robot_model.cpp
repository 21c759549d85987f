#include "cdpr/model/robot_model.hpp"

#include <cmath>
#include <set>
#include <sstream>

#include <Eigen/Dense>

#include "cdpr/kinematics/inverse_kinematics.hpp"
#include "cdpr/kinematics/workspace.hpp"
#include "cdpr/statics/statics.hpp"
#include "kinematics_tables.hpp"
#include "model_checks.hpp"

namespace cdpr {
namespace {

using internal::fmt_number;
using internal::index;
using internal::IssueList;

std::string join_messages(const std::vector<ValidationIssue>& issues) {
  std::ostringstream out;
  out << "invalid model:";
  for (const auto& issue : issues) out << "\n  " << issue.path << ": " << issue.message;
  return out.str();
}

// A basis of ker S^T (runs x loops) in reduced form: loop j is 1 at its pivot run, the first run
// whose row is independent of the earlier pivots' rows, and 0 at the other loops' pivots.
LoopMatrix internal_loops(const Eigen::MatrixXd& S) {
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(S.transpose());
  const auto runs = S.rows();
  const auto loops = runs - lu.rank();
  if (loops == 0) return LoopMatrix(runs, 0);
  const Eigen::MatrixXd K = lu.kernel();
  std::vector<Eigen::Index> pivots;
  for (Eigen::Index r = 0; r < runs && static_cast<Eigen::Index>(pivots.size()) < loops; ++r) {
    Eigen::MatrixXd rows(static_cast<Eigen::Index>(pivots.size()) + 1, loops);
    for (std::size_t k = 0; k < pivots.size(); ++k) {
      rows.row(static_cast<Eigen::Index>(k)) = K.row(pivots[k]);
    }
    rows.row(rows.rows() - 1) = K.row(r);
    if (Eigen::FullPivLU<Eigen::MatrixXd>(rows).rank() == rows.rows()) pivots.push_back(r);
  }
  Eigen::MatrixXd P(loops, loops);
  for (Eigen::Index k = 0; k < loops; ++k) P.row(k) = K.row(pivots[static_cast<std::size_t>(k)]);
  Eigen::MatrixXd N = K * P.inverse();
  N = N.unaryExpr([](double x) { return std::abs(x) < 1e-12 ? 0.0 : x; });
  return N;
}

}  // namespace

ModelError::ModelError(std::vector<ValidationIssue> issues)
    : std::invalid_argument(join_messages(issues)), issues_(std::move(issues)) {}

std::vector<Anchor> box_corner_anchors(const Box& box) {
  return {{"k", Vec3(0, 0, 0)},
          {"h", Vec3(box.d, 0, 0)},
          {"m", Vec3(box.d, box.s, 0)},
          {"n", Vec3(0, box.s, 0)}};
}

std::vector<ValidationIssue> validate(const ModelSpec& spec) {
  try {
    RobotModel model(spec);
  } catch (const ModelError& e) {
    return e.issues();
  }
  return {};
}

std::optional<ValidationIssue> RobotModel::unsupported_reason(const ModelSpec& spec) {
  const auto winches = spec.winches.size();
  if (!spec.is_rigid_body() && winches == static_cast<std::size_t>(kNumWinches)) {
    return std::nullopt;
  }
  const std::string what =
      spec.is_rigid_body() ? "a 6-DOF rigid-body robot" : "a 3-DOF point-mass robot";
  return ValidationIssue{
      spec.is_rigid_body() ? "carrier.inertia" : "winches",
      "model '" + spec.name + "' is " + what + " with " + std::to_string(winches) + " winch" +
          (winches == 1 ? "" : "es") +
          "; the 3-DOF core (the seed's dynamics, compare, report) takes point-mass carriers "
          "with 3 winches: validate, show, ik, fk, simulate and workspace run it as the "
          "general cable robot"};
}

RobotModel::RobotModel(ModelSpec spec) : spec_(std::move(spec)) {
  if (auto reason = unsupported_reason(spec_)) throw ModelError({std::move(*reason)});
  if (spec_.anchors.empty()) spec_.anchors = box_corner_anchors(spec_.box);
  IssueList issues;
  internal::validate_structure(issues, spec_);
  if (!issues.empty()) throw ModelError(issues.take());

  const auto& segments = spec_.segments;
  const int num_runs = static_cast<int>(spec_.runs.size());

  // Group segments into geometric lines (same anchor and attachment point).
  segment_line_.assign(segments.size(), -1);
  std::vector<int> line_anchor;
  line_points_.resize(3, 0);
  for (std::size_t j = 0; j < segments.size(); ++j) {
    const Vec3 point = spec_.anchors[index(segments[j].anchor)].p_W - segments[j].p_AC;
    for (std::size_t q = 0; q < j; ++q) {
      if (segments[q].anchor == segments[j].anchor && segments[q].p_AC == segments[j].p_AC) {
        segment_line_[j] = segment_line_[q];
        break;
      }
    }
    if (segment_line_[j] < 0) {
      segment_line_[j] = num_lines_++;
      line_anchor.push_back(segments[j].anchor);
      line_first_segment_.push_back(static_cast<int>(j));
      line_points_.conservativeResize(3, num_lines_);
      line_points_.col(num_lines_ - 1) = point;
    }
  }

  // B: run-line incidence with multiplicity; S: run-winch signs; D = diag(R).
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(num_runs, num_lines_);
  for (int r = 0; r < num_runs; ++r) {
    for (int s : spec_.runs[index(r)].segments) B(r, segment_line_[index(s)]) += 1.0;
  }
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(num_runs, kNumWinches);
  for (int i = 0; i < kNumWinches; ++i) {
    const auto& winch = spec_.winches[index(i)];
    try {
      windings_[index(i)] =
          winch.drum ? Winding::drum(*winch.drum) : Winding::constant(winch.radius);
    } catch (const InvalidArgument& e) {
      issues.add("winches[" + std::to_string(i) + (winch.drum ? "].drum" : "].radius"), e.what());
      throw ModelError(issues.take());
    }
    radii_(i) = windings_[index(i)].reference_radius();
    for (const auto& drive : spec_.winches[index(i)].runs) S(drive.run, i) += drive.sign;
  }

  ropes_per_anchor_.assign(spec_.anchors.size(), 0);
  for (const auto& run : spec_.runs) {
    for (int s : run.segments) ++ropes_per_anchor_[index(segments[index(s)].anchor)];
  }
  anchor_plane_z_ = spec_.anchors.front().p_W.z();
  for (const auto& anchor : spec_.anchors)
    anchor_plane_z_ = std::min(anchor_plane_z_, anchor.p_W.z());

  const Eigen::FullPivLU<Eigen::MatrixXd> s_lu(S);
  if (s_lu.rank() < kNumWinches) {
    issues.add("winches",
               "the routing is singular everywhere: the winches' rope runs are linearly "
               "dependent (rank " +
                   std::to_string(s_lu.rank()) +
                   " < 3), so some winch "
                   "motion changes no rope length");
    throw ModelError(issues.take());
  }
  const Eigen::Matrix3d StS = S.transpose() * S;
  const Eigen::MatrixXd S_pinv = StS.inverse() * S.transpose();
  const Eigen::MatrixXd C = S_pinv * B;  // c_il: R_i theta_i = sum_l c_il (l_l - l_l,ref)

  // The winches can only keep every run taut if each run length change is one they can produce:
  // (I - S S^+) B must vanish.
  const Eigen::MatrixXd incompatible = B - S * C;
  if (incompatible.cwiseAbs().maxCoeff() > 1e-9) {
    issues.add("runs",
               "the routing over-constrains the carrier: some run lengths change in a way "
               "no winch motion reproduces (check the run-winch assignment)");
    throw ModelError(issues.take());
  }

  angle_map_.resize(3, num_lines_);
  seed_angle_map_.resize(3, num_lines_);
  for (int i = 0; i < kNumWinches; ++i) {
    const auto& winch = spec_.winches[index(i)];
    const double row_factor =
        winch.drive == DriveType::kDouble ? spec_.seed.double_drive_factor : 1.0;
    for (int l = 0; l < num_lines_; ++l) {
      angle_map_(i, l) = C(i, l) / radii_(i);
      const bool doubled = ropes_per_anchor_[index(line_anchor[index(l)])] >= 2;
      seed_angle_map_(i, l) = row_factor * (doubled ? spec_.seed.delta : 1.0) * angle_map_(i, l);
    }
  }
  tension_map_ = S * StS.inverse() * radii_.cwiseInverse().asDiagonal();
  run_lines_ = B;
  loop_basis_ = internal_loops(S);

  // Reference pose: strictly below the anchors, with a nonsingular Jacobian.
  const Vec3& p_ref = spec_.reference_position;
  if (p_ref.z() >= anchor_plane_z_) {
    issues.add("reference_position", "must lie strictly below the lowest anchor");
    throw ModelError(issues.take());
  }
  angle_offset_.setZero();
  angle_offset_ = internal::table_kinematics(*this, p_ref).winch_angles;

  // A routing whose Jacobian is singular on a grid over the box is singular everywhere in
  // practice; report that rather than a singular reference pose.
  const auto is_singular = [](const Mat3& J) {
    return !(conditioning(J).condition_number <= kMaxJacobianCondition);
  };
  int singular_samples = 0;
  int samples = 0;
  const Box& box = spec_.box;
  for (double fx : {0.2, 0.5, 0.8}) {
    for (double fy : {0.2, 0.5, 0.8}) {
      for (double fz : {0.2, 0.5, 0.8}) {
        const Vec3 p(fx * box.d, fy * box.s, std::min(-fz * box.v, anchor_plane_z_ - 1e-3));
        ++samples;
        if (is_singular(internal::table_kinematics(*this, p).jacobian)) ++singular_samples;
      }
    }
  }
  if (singular_samples == samples) {
    issues.add("runs",
               "the routing's Jacobian is singular everywhere in the box: the winch rows "
               "are linearly dependent combinations of the rope directions");
  } else if (is_singular(internal::table_kinematics(*this, p_ref).jacobian)) {
    issues.add("reference_position", "the Jacobian is singular at the reference position");
  }
  if (!issues.empty()) throw ModelError(issues.take());

  resolve_pretension();
}

void RobotModel::resolve_pretension() {
  const int loops = num_loops();
  if (!spec_.pretension.empty()) {
    if (static_cast<int>(spec_.pretension.size()) != loops) {
      IssueList issues;
      issues.add("pretension", "gives " + std::to_string(spec_.pretension.size()) +
                                   " loop tension(s), but the routing has " +
                                   std::to_string(loops) +
                                   " internal loop(s) (runs minus independent winch rows)");
      throw ModelError(issues.take());
    }
    pretension_ = Eigen::Map<const Eigen::VectorXd>(spec_.pretension.data(), loops);
    loop_tensions_ = loop_basis_ * pretension_;
    return;
  }
  pretension_ = LoopVector::Zero(loops);
  loop_tensions_ = RunVector::Zero(loop_basis_.rows());
  if (loops == 0) return;
  // default: the loop tensions with the largest least-tension margin, carrier at rest at p_ref
  const StaticsResult hold =
      statics(*this, spec_.reference_position, Vec3::Zero(), MomentMapping::kExact);
  const TensionFeasibility f = tension_feasibility(*this, hold.minimum_norm_tensions);
  if (!std::isfinite(f.margin)) {
    IssueList issues;
    issues.add("pretension",
               "is required: a loop of this routing can tighten every run it holds, so no "
               "finite loop tension is best; give the rig's pretension [N]");
    throw ModelError(issues.take());
  }
  pretension_ = f.best;
  loop_tensions_ = loop_basis_ * pretension_;
}

const char* to_string(MomentMapping mapping) noexcept {
  return mapping == MomentMapping::kExact ? "exact" : "seed_adapted";
}

const char* to_string(DriveType drive) noexcept {
  switch (drive) {
    case DriveType::kSingle:
      return "single";
    case DriveType::kDifferential:
      return "differential";
    case DriveType::kDouble:
      return "double";
  }
  return "unknown";
}

std::optional<MomentMapping> moment_mapping_from_string(std::string_view text) noexcept {
  if (text == "exact") return MomentMapping::kExact;
  if (text == "seed_adapted") return MomentMapping::kSeedAdapted;
  return std::nullopt;
}

std::optional<DriveType> drive_type_from_string(std::string_view text) noexcept {
  if (text == "single") return DriveType::kSingle;
  if (text == "differential") return DriveType::kDifferential;
  if (text == "double") return DriveType::kDouble;
  return std::nullopt;
}

}  // namespace cdpr
