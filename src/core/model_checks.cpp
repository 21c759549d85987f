#include "model_checks.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "number_text.hpp"

namespace cdpr::internal {
namespace {

bool finite(const Vec3& v) { return v.allFinite(); }

}  // namespace

std::string fmt_number(double x) { return number_text(x); }

void IssueList::positive(const std::string& path, double x) {
  if (!std::isfinite(x)) {
    add(path, "must be a finite number, got " + fmt_number(x));
  } else if (!(x > 0.0)) {
    add(path, "must be > 0, got " + fmt_number(x));
  }
}

void IssueList::non_negative(const std::string& path, double x) {
  if (!std::isfinite(x)) {
    add(path, "must be a finite number, got " + fmt_number(x));
  } else if (x < 0.0) {
    add(path, "must be >= 0, got " + fmt_number(x));
  }
}

void IssueList::finite_vec(const std::string& path, const Vec3& v) {
  if (!finite(v)) add(path, "must have finite components");
}

namespace {

void validate_motor(IssueList& issues, const std::string& path, const Motor& motor) {
  issues.positive(path + ".armature_resistance", motor.armature_resistance);
  issues.non_negative(path + ".armature_inductance", motor.armature_inductance);
  issues.positive(path + ".torque_constant", motor.torque_constant);
  issues.positive(path + ".back_emf_constant", motor.back_emf_constant);
  issues.non_negative(path + ".rotor_inertia", motor.rotor_inertia);
  issues.non_negative(path + ".viscous_friction", motor.viscous_friction);
  issues.positive(path + ".voltage_max", motor.voltage_max);
  issues.non_negative(path + ".current_max", motor.current_max);
}

void validate_gearbox(IssueList& issues, const std::string& path, const Gearbox& gearbox) {
  issues.positive(path + ".ratio", gearbox.ratio);
  issues.non_negative(path + ".inertia", gearbox.inertia);
  if (!std::isfinite(gearbox.efficiency) || gearbox.efficiency <= 0.0 || gearbox.efficiency > 1.0) {
    issues.add(path + ".efficiency", "must be in (0, 1], got " + fmt_number(gearbox.efficiency));
  }
}

}  // namespace

// Structural checks: everything that can be checked without building the tables.
void validate_structure(IssueList& issues, const ModelSpec& spec) {
  if (spec.name.empty()) issues.add("name", "must not be empty");
  issues.positive("frame.d", spec.box.d);
  issues.positive("frame.s", spec.box.s);
  issues.positive("frame.v", spec.box.v);
  issues.positive("carrier.mass", spec.carrier_mass);
  issues.positive("gravity", spec.gravity);
  issues.non_negative("min_tension", spec.min_tension);
  issues.positive("max_tension", spec.max_tension);
  if (std::isfinite(spec.max_tension) && std::isfinite(spec.min_tension) &&
      spec.max_tension > 0.0 && spec.max_tension < spec.min_tension) {
    issues.add("max_tension", "must be >= min_tension (" + fmt_number(spec.min_tension) +
                                  " N), got " + fmt_number(spec.max_tension));
  }
  issues.positive("seed_adaptation.delta", spec.seed.delta);
  issues.positive("seed_adaptation.double_drive_factor", spec.seed.double_drive_factor);
  issues.finite_vec("reference_position", spec.reference_position);
  issues.finite_vec("carrier.center_of_mass", spec.center_of_mass);
  issues.finite_vec("reference_orientation", spec.reference_orientation);
  if (!spec.is_rigid_body()) {
    // a point mass sits at A and has no orientation: these keys need an inertia
    if (spec.center_of_mass != Vec3::Zero()) {
      issues.add("carrier.center_of_mass",
                 "a centre of mass away from A needs carrier.inertia (a rigid body); a point-mass "
                 "carrier sits at A: remove the key or give the inertia");
    }
    if (spec.reference_orientation != Vec3::Zero()) {
      issues.add("reference_orientation",
                 "an orientation needs carrier.inertia (a rigid body); a point-mass carrier "
                 "has none");
    }
  }

  const double scale = std::max({spec.box.d, spec.box.s, spec.box.v, 1.0});
  std::set<std::string> names;
  for (std::size_t a = 0; a < spec.anchors.size(); ++a) {
    const auto& anchor = spec.anchors[a];
    const std::string path = "frame.anchors." + anchor.name;
    if (anchor.name.empty()) issues.add("frame.anchors", "anchor names must not be empty");
    if (!names.insert(anchor.name).second) issues.add(path, "duplicate anchor name");
    issues.finite_vec(path, anchor.p_W);
    for (std::size_t b = 0; b < a; ++b) {
      if (finite(anchor.p_W) && (anchor.p_W - spec.anchors[b].p_W).norm() <= 1e-9 * scale) {
        issues.add(path, "coincides with anchor '" + spec.anchors[b].name + "'");
      }
    }
  }

  if (spec.segments.empty()) issues.add("segments", "at least one segment is needed");
  if (spec.segments.size() > static_cast<std::size_t>(kMaxSegments)) {
    issues.add("segments", "at most " + std::to_string(kMaxSegments) +
                               " segments (cables, kMaxCables) are supported, got " +
                               std::to_string(spec.segments.size()));
  }
  names.clear();
  for (const auto& segment : spec.segments) {
    const std::string path = "segments." + segment.name;
    if (segment.name.empty()) issues.add("segments", "segment names must not be empty");
    if (!names.insert(segment.name).second) issues.add(path, "duplicate segment name");
    if (segment.anchor < 0 || index(segment.anchor) >= spec.anchors.size()) {
      issues.add(path + ".anchor", "refers to no anchor");
    }
    issues.finite_vec("carrier.attachments." + segment.name, segment.p_AC);
  }

  if (spec.runs.empty()) issues.add("runs", "at least one rope run is needed");
  if (spec.runs.size() > static_cast<std::size_t>(kMaxRuns)) {
    issues.add("runs", "at most " + std::to_string(kMaxRuns) + " rope runs are supported, got " +
                           std::to_string(spec.runs.size()));
  }
  names.clear();
  for (const auto& run : spec.runs) {
    const std::string path = "runs." + run.name;
    if (run.name.empty()) issues.add("runs", "run names must not be empty");
    if (!names.insert(run.name).second) issues.add(path, "duplicate run name");
    if (run.segments.empty()) issues.add(path, "a run must pass at least one segment");
    for (int s : run.segments) {
      if (s < 0 || index(s) >= spec.segments.size()) issues.add(path, "refers to no segment");
    }
  }

  if (spec.winches.empty() || spec.winches.size() > static_cast<std::size_t>(kMaxWinches)) {
    issues.add("winches", "a model has 1 to " + std::to_string(kMaxWinches) + " winches, got " +
                              std::to_string(spec.winches.size()));
  }
  std::vector<int> drives_per_run(spec.runs.size(), 0);
  names.clear();
  for (std::size_t i = 0; i < spec.winches.size(); ++i) {
    const auto& winch = spec.winches[i];
    const std::string path = "winches[" + std::to_string(i) + "]";
    if (winch.name.empty()) issues.add(path + ".name", "must not be empty");
    if (!names.insert(winch.name).second) issues.add(path + ".name", "duplicate winch name");
    if (!winch.drum) issues.positive(path + ".radius", winch.radius);
    // A capstan winds one run on as it pays the other out, so the rope on it stays the same and
    // cannot climb (or leave) layers: only a constant radius describes it.
    if (winch.drive == DriveType::kDifferential && winch.drum &&
        winch.drum->type() != WinchType::kConstantDrum) {
      issues.add(path + ".drum",
                 "a differential (capstan) drive cannot wind on a variable-radius drum (" +
                     to_string(winch.drum->type()) +
                     "): it winds one run on while paying the other out, so the rope on the drum "
                     "stays constant and cannot climb layers; use `radius:` or a `type: "
                     "constant` drum, or a single or double drive");
    }
    issues.non_negative(path + ".drum_inertia", winch.drum_inertia);
    const std::size_t expected = winch.drive == DriveType::kSingle ? 1 : 2;
    if (winch.runs.size() != expected) {
      issues.add(path + ".runs", std::string("a ") + to_string(winch.drive) + " drive acts on " +
                                     std::to_string(expected) + " run(s), got " +
                                     std::to_string(winch.runs.size()));
    } else if (expected == 2) {
      const bool same_sign = winch.runs[0].sign == winch.runs[1].sign;
      if (winch.drive == DriveType::kDifferential && same_sign) {
        issues.add(path + ".runs",
                   "a differential drive pays one run out and takes the other in: signs must "
                   "differ");
      }
      if (winch.drive == DriveType::kDouble && !same_sign) {
        issues.add(path + ".runs",
                   "a double drive winds both runs in the same sense: signs must match");
      }
      if (winch.runs[0].run == winch.runs[1].run) {
        issues.add(path + ".runs", "the same run is listed twice");
      }
    }
    for (const auto& drive : winch.runs) {
      if (drive.sign != 1 && drive.sign != -1) issues.add(path + ".runs", "signs must be +1 or -1");
      if (drive.run < 0 || index(drive.run) >= spec.runs.size()) {
        issues.add(path + ".runs", "refers to no run");
      } else {
        ++drives_per_run[index(drive.run)];
      }
    }
    if (winch.motor) validate_motor(issues, path + ".motor", *winch.motor);
    if (winch.gearbox) validate_gearbox(issues, path + ".gearbox", *winch.gearbox);
  }
  std::vector<int> runs_per_segment(spec.segments.size(), 0);
  for (const auto& run : spec.runs) {
    for (int s : run.segments) {
      if (s >= 0 && index(s) < spec.segments.size()) ++runs_per_segment[index(s)];
    }
  }
  for (std::size_t j = 0; j < spec.segments.size(); ++j) {
    if (runs_per_segment[j] == 0) {
      issues.add("segments." + spec.segments[j].name, "no rope run passes this segment");
    }
  }
  for (std::size_t r = 0; r < spec.runs.size(); ++r) {
    if (drives_per_run[r] == 0) {
      issues.add("runs." + spec.runs[r].name,
                 "no winch drives this run: a fixed-length run over-constrains the carrier");
    }
  }

  const Vec3& p = spec.reference_position;
  if (finite(p) && spec.box.d > 0 && spec.box.s > 0 && spec.box.v > 0) {
    if (p.x() < 0 || p.x() > spec.box.d || p.y() < 0 || p.y() > spec.box.s || p.z() < -spec.box.v ||
        p.z() > 0) {
      issues.add("reference_position", "must lie inside the box [0,d] x [0,s] x [-v,0]");
    }
  }
}

Mat3 rotation_from_rpy(const Vec3& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
      .toRotationMatrix();
}

double attachment_tolerance(const Box& box) { return 1e-6 * std::max({box.d, box.s, box.v, 1.0}); }

std::optional<Vec3> hanging_point(const ModelSpec& spec) {
  if (!spec.is_rigid_body() || spec.segments.empty()) return std::nullopt;
  const Vec3& first = spec.segments.front().p_AC;
  const double tol = attachment_tolerance(spec.box);
  for (const auto& segment : spec.segments) {
    if (!finite(segment.p_AC) || (segment.p_AC - first).norm() > tol) return std::nullopt;
  }
  return first;
}

namespace {

// One attachment point per cable (segments on the same anchor and point are one cable), and
// the points not all on one line.
void validate_attachment_spread(IssueList& issues, const ModelSpec& spec, double tol) {
  std::vector<Vec3> points;
  for (std::size_t j = 0; j < spec.segments.size(); ++j) {
    const auto& sj = spec.segments[j];
    if (!finite(sj.p_AC)) continue;
    bool known = false;
    for (std::size_t q = 0; q < j; ++q) {
      const auto& sq = spec.segments[q];
      if (!finite(sq.p_AC)) continue;
      const double distance = (sj.p_AC - sq.p_AC).norm();
      if (distance > tol) continue;
      if (sq.anchor == sj.anchor && sq.p_AC == sj.p_AC) {
        known = true;  // the same geometric line
        break;
      }
      issues.add(
          "carrier.attachments." + sj.name,
          "coincides with the attachment point of segment '" + sq.name + "' (" +
              fmt_number(distance) + " m apart, tolerance " + fmt_number(tol) +
              " m): on a rigid body each cable needs its own attachment point" +
              (sj.p_AC == Vec3::Zero() ? " (a segment not listed attaches at A, [0, 0, 0])" : ""));
      known = true;
      break;
    }
    if (!known) points.push_back(sj.p_AC);
  }
  if (!points.empty()) {
    // collinear: the centred points have at most one direction of spread
    Vec3 mean = Vec3::Zero();
    for (const auto& p : points) mean += p;
    mean /= static_cast<double>(points.size());
    // dynamic storage: with fewer than 3 points the singular values are fewer than 3 (a fixed
    // 3-row matrix type would give them a fixed size 3, which Eigen asserts against)
    Eigen::MatrixXd centred(3, static_cast<Eigen::Index>(points.size()));
    for (std::size_t k = 0; k < points.size(); ++k) {
      centred.col(static_cast<Eigen::Index>(k)) = points[k] - mean;
    }
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(centred, Eigen::ComputeThinU);
    const auto s = svd.singularValues();
    const double second = s.size() > 1 ? s(1) : 0.0;
    if (second <= tol) {
      const Vec3 axis = s(0) > tol ? Vec3(svd.matrixU().col(0)) : Vec3::UnitZ();
      issues.add("carrier.attachments",
                 "all " + std::to_string(points.size()) +
                     " attachment points lie on one line (through (" + fmt_number(mean.x()) + ", " +
                     fmt_number(mean.y()) + ", " + fmt_number(mean.z()) + ") m, direction (" +
                     fmt_number(axis.x()) + ", " + fmt_number(axis.y()) + ", " +
                     fmt_number(axis.z()) +
                     ")): no cable has a moment about that line, so the rotation of the rigid "
                     "body about it is uncontrolled; spread the points over a plane or a volume");
    }
  }
}

}  // namespace

void validate_rigid_body(IssueList& issues, const ModelSpec& spec) {
  if (!spec.inertia) return;
  const Mat3& I = *spec.inertia;
  if (!I.allFinite()) {
    issues.add("carrier.inertia", "must have finite entries");
  } else {
    // principal moments: the eigenvalues of the symmetric tensor, ascending
    const Eigen::SelfAdjointEigenSolver<Mat3> eigen(I, Eigen::EigenvaluesOnly);
    const Vec3 m = eigen.eigenvalues();
    const std::string moments = "principal moments " + fmt_number(m(0)) + ", " + fmt_number(m(1)) +
                                ", " + fmt_number(m(2)) + " kg m^2";
    const double scale = std::max(std::abs(m(2)), std::abs(m(0)));
    if (!(m(0) > 1e-12 * scale) || !(m(0) > 0.0)) {
      issues.add("carrier.inertia", "is not positive definite (" + moments +
                                        "): every principal moment of inertia of a body is > 0");
    } else if (m(2) > (m(0) + m(1)) * (1.0 + 1e-9)) {
      // about the principal axes I1 + I2 - I3 = 2 * integral of z^2 dm >= 0, for every axis
      issues.add("carrier.inertia",
                 "is physically impossible: the " + moments +
                     " violate the triangle inequality I_max <= I_1 + I_2 (" + fmt_number(m(2)) +
                     " > " + fmt_number(m(0) + m(1)) +
                     "), which every mass distribution satisfies (check units and the products "
                     "xy, xz, yz)");
    }
  }

  const double tol = attachment_tolerance(spec.box);
  if (const auto point = hanging_point(spec)) {
    // every cable meets at one point: gravity alone sets the tilt, and only through the lever
    // of the centre of mass about that point
    if (finite(spec.center_of_mass) && (spec.center_of_mass - *point).norm() <= tol) {
      issues.add("carrier.center_of_mass",
                 "every cable attaches at one point (" + fmt_number(point->x()) + ", " +
                     fmt_number(point->y()) + ", " + fmt_number(point->z()) +
                     ") m and the centre of mass lies on it: neither the cables nor gravity "
                     "exert a moment about it, so the carrier's orientation is undetermined; "
                     "move the centre of mass off the hanging point, or make the carrier a "
                     "point mass (remove carrier.inertia and carrier.center_of_mass)");
    }
  } else {
    validate_attachment_spread(issues, spec, tol);
  }

  // every attachment point inside the box at the reference pose (A is checked with the
  // structure)
  const Box& box = spec.box;
  if (finite(spec.reference_position) && finite(spec.reference_orientation) && box.d > 0 &&
      box.s > 0 && box.v > 0) {
    const Mat3 R = rotation_from_rpy(spec.reference_orientation);
    const double eps = 1e-9 * std::max({box.d, box.s, box.v, 1.0});
    for (const auto& segment : spec.segments) {
      if (!finite(segment.p_AC)) continue;
      const Vec3 p = spec.reference_position + R * segment.p_AC;
      if (p.x() < -eps || p.x() > box.d + eps || p.y() < -eps || p.y() > box.s + eps ||
          p.z() < -box.v - eps || p.z() > eps) {
        issues.add("reference_position",
                   "at the reference pose the attachment point of segment '" + segment.name +
                       "' lies at (" + fmt_number(p.x()) + ", " + fmt_number(p.y()) + ", " +
                       fmt_number(p.z()) +
                       ") m, outside the box [0,d] x [0,s] x [-v,0]: the whole carrier must be "
                       "inside the frame");
      }
    }
  }
}

}  // namespace cdpr::internal
