#include "cdpr/statics/wrench_workspace.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <span>
#include <string>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "cdpr/error.hpp"
#include "cdpr/parallel.hpp"
#include "cdpr/statics/tension_distribution.hpp"
#include "number_text.hpp"

namespace cdpr {
namespace {

using internal::number_text;

// cable_state() refuses cables shorter than this [m]; checked first so that no point throws.
constexpr double kMinCableLength = 1e-9;
// Points per chunk of parallel_for: large enough to amortise the counter, small enough to
// balance 2..64 cores.
constexpr std::size_t kGrain = 256;

// x, y, z along d, s, v; the box spans [0, d] x [0, s] x [-v, 0].
bool outside_box(const Box& box, const Vec3& p, double eps) {
  return p.x() < -eps || p.x() > box.d + eps || p.y() < -eps || p.y() > box.s + eps ||
         p.z() < -box.v - eps || p.z() > eps;
}

// The run with the largest bound violation of tensions t (the one the exact method could not
// bring inside when it proved infeasibility).
void tension_binding(const CableVector& t, double t_min, double t_max, WrenchWorkspacePoint& out) {
  double worst = -std::numeric_limits<double>::infinity();
  for (Eigen::Index r = 0; r < t.size(); ++r) {
    if (t_min - t(r) > worst) {
      worst = t_min - t(r);
      out.binding = Binding::kMinTension;
      out.index = static_cast<std::int8_t>(r);
    }
    if (t(r) - t_max > worst) {
      worst = t(r) - t_max;
      out.binding = Binding::kMaxTension;
      out.index = static_cast<std::int8_t>(r);
    }
  }
}

const char* axis_name(int axis) {
  static constexpr const char* kNames[6] = {"fx", "fy", "fz", "mx", "my", "mz"};
  return kNames[axis];
}

}  // namespace

WrenchWorkspaceEvaluator::WrenchWorkspaceEvaluator(const CableRobot& robot,
                                                   const WrenchWorkspaceOptions& options)
    : robot_(robot), options_(options), dof_(robot.dof()) {
  const int M = options.resolution;
  if (M < kMinWorkspaceResolution || M > kMaxWorkspaceResolution) {
    throw InvalidArgument(
        "workspace: the resolution must be " + std::to_string(kMinWorkspaceResolution) + ".." +
        std::to_string(kMaxWorkspaceResolution) + " points per axis, got " + std::to_string(M));
  }
  const Vec6& h = options.wrench_half_widths;
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(h(i)) || h(i) < 0.0) {
      throw InvalidArgument(std::string("workspace: the wrench-box half-width ") + axis_name(i) +
                            " must be finite and >= 0, got " + number_text(h(i)));
    }
    if (dof_ == 3 && i >= 3 && h(i) != 0.0) {
      throw InvalidArgument(std::string("workspace: model '") + robot.name() +
                            "' is a point-mass carrier, which takes no moment: the wrench-box "
                            "half-width " +
                            axis_name(i) + " must be 0, got " + number_text(h(i)));
    }
  }
  if (options.orientation && !robot.is_rigid_body()) {
    throw InvalidArgument("workspace: model '" + robot.name() +
                          "' is a point-mass carrier: it has no orientation to give");
  }
  if (options.orientation && !options.orientation->allFinite()) {
    throw InvalidArgument("workspace: the orientation must be finite");
  }
  if (!(options.max_condition >= 1.0) || !std::isfinite(options.max_condition)) {
    throw InvalidArgument("workspace: max_condition must be finite and >= 1, got " +
                          number_text(options.max_condition));
  }
  if (options.threads < 0) {
    throw InvalidArgument("workspace: threads must be >= 0 (0: all cores), got " +
                          std::to_string(options.threads));
  }
  t_min_ = options.min_tension.value_or(robot.min_tension());
  t_max_ = options.max_tension.value_or(robot.max_tension());
  if (!std::isfinite(t_min_) || t_min_ < 0.0 || std::isnan(t_max_) || t_max_ < t_min_) {
    throw InvalidArgument(
        "workspace: the tension bounds must satisfy 0 <= t_min <= t_max "
        "(t_min finite), got [" +
        number_text(t_min_) + ", " + number_text(t_max_) + "] N");
  }

  if (robot.is_rigid_body()) {
    orientation_rpy_ = options.orientation.value_or(robot.spec().reference_orientation);
    Vec6 pose6;
    pose6 << Vec3::Zero(), orientation_rpy_;
    orientation_ = pose_from_xyz_rpy(pose6).orientation;
  }
  rotation_ = orientation_.toRotationMatrix();
  lowest_anchor_ = std::numeric_limits<double>::infinity();
  for (const Anchor& a : robot.anchors()) lowest_anchor_ = std::min(lowest_anchor_, a.p_W.z());
  const Box& box = robot.box();
  box_eps_ = 1e-9 * std::max({box.d, box.s, box.v, 1.0});  // as the model's reference-pose check

  routing_ = robot.run_cables();
  identity_routing_ = routing_.rows() == routing_.cols() &&
                      routing_ == RunCableMatrix::Identity(routing_.rows(), routing_.cols());

  // vertices: every sign pattern over the axes with h_i > 0 (one vertex when there are none)
  std::array<int, 6> axes{};
  int k = 0;
  for (int i = 0; i < 6; ++i) {
    if (h(i) > 0.0) axes.at(static_cast<std::size_t>(k++)) = i;
  }
  num_vertices_ = 1 << k;
  for (int v = 0; v < num_vertices_; ++v) {
    Vec6 w = Vec6::Zero();
    int code = 0;
    for (int j = 0; j < k; ++j) {
      const int axis = axes.at(static_cast<std::size_t>(j));
      const bool plus = ((v >> j) & 1) != 0;
      w(axis) = plus ? h(axis) : -h(axis);
      if (plus) code |= 1 << axis;
    }
    vertices_.at(static_cast<std::size_t>(v)) = w;
    vertex_codes_.at(static_cast<std::size_t>(v)) = code;
  }

  if (options.actuators) {
    const auto& a = *options.actuators;
    if (a.model != nullptr) {
      if (robot.is_rigid_body() || robot.num_winches() != kNumWinches) {
        throw InvalidArgument(
            "workspace: the point-mass actuator path needs a point-mass model "
            "on " +
            std::to_string(kNumWinches) + " winches (the seed's core), and '" + robot.name() +
            "' is not one: give robot_drives instead");
      }
      actuators_.emplace(*a.model, a.drives, a.task);
    } else {
      // the general plant, at the grid's orientation and the static criterion's bounds
      actuators_.emplace(robot, a.robot_drives, a.task, orientation_, t_min_, t_max_);
    }
  }
}

StructureMatrix WrenchWorkspaceEvaluator::run_structure(const CableState& state) const {
  if (identity_routing_) return state.structure;
  // column r of A^T B^T: the run pulls on every cable it passes, B_rl times
  const Eigen::Index runs = routing_.rows();
  StructureMatrix M = StructureMatrix::Zero(6, runs);
  for (Eigen::Index r = 0; r < runs; ++r) {
    for (Eigen::Index l = 0; l < routing_.cols(); ++l) {
      if (routing_(r, l) != 0.0) M.col(r) += routing_(r, l) * state.structure.col(l);
    }
  }
  return M;
}

double WrenchWorkspaceEvaluator::condition_number(const StructureMatrix& M) const {
  // sigma_max / sigma_min of the dof rows. The eigenvalues of the Gram matrix G = M M^T
  // (sigma^2) are cheap but carry an absolute error of about eps lambda_max, so they are used
  // only while lambda_min >= 1e-8 lambda_max (cond <= 1e4, relative error <= ~1e-8); above that
  // the SVD of M^T decides, exactly as far as round-off allows.
  constexpr double kGramCondition = 1e4;
  double cond = std::numeric_limits<double>::infinity();
  if (dof_ == 3) {
    const Mat3 G = M.topRows(3).lazyProduct(M.topRows(3).transpose());
    Eigen::SelfAdjointEigenSolver<Mat3> es;
    es.computeDirect(G, Eigen::EigenvaluesOnly);
    const Vec3& l = es.eigenvalues();  // ascending
    if (l(0) > 0.0) cond = std::sqrt(l(2) / l(0));
  } else {
    const Mat6 G = M.lazyProduct(M.transpose());
    const Eigen::SelfAdjointEigenSolver<Mat6> es(G, Eigen::EigenvaluesOnly);
    const Vec6& l = es.eigenvalues();
    if (l(0) > 0.0) cond = std::sqrt(l(5) / l(0));
  }
  if (cond <= kGramCondition) return cond;
  using Tall = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxRuns, 6>;
  const Tall Mt = M.topRows(dof_).transpose();
  const Eigen::JacobiSVD<Tall> svd(Mt);
  const auto& sv = svd.singularValues();
  return sv(0) / sv(dof_ - 1);
}

WrenchWorkspacePoint WrenchWorkspaceEvaluator::classify(const Vec3& position) const {
  WrenchWorkspacePoint out;
  const CableSet& cables = robot_.cables();
  const int m = cables.size();
  if (robot_.is_rigid_body()) {
    for (int j = 0; j < m; ++j) {
      if (outside_box(robot_.box(), position + rotation_ * cables.attachments.col(j), box_eps_)) {
        out.binding = Binding::kOutsideBox;
        out.index = static_cast<std::int8_t>(j);
        return out;
      }
    }
  } else if (!(position.z() < lowest_anchor_)) {
    out.binding = Binding::kAboveAnchors;
    return out;
  }
  for (int j = 0; j < m; ++j) {
    const Vec3 d = cables.anchors.col(j) - position - rotation_ * cables.attachments.col(j);
    if (!(d.norm() >= kMinCableLength)) {
      out.binding = Binding::kZeroLength;
      out.index = static_cast<std::int8_t>(j);
      return out;
    }
  }
  const Pose pose{position, orientation_};
  const CableState state = cable_state(cables, pose);
  const StructureMatrix M = run_structure(state);
  const Eigen::Index runs = M.cols();

  if (runs < dof_) {
    out.binding = Binding::kSingular;
    return out;
  }
  if (!(condition_number(M) <= options_.max_condition)) {
    out.binding = Binding::kSingular;
    return out;
  }
  out.kinematic = true;

  // closure: T = kClosureTension 1 + s, s >= 0, with M T = 0
  if (runs > dof_) {
    const Vec6 b = -kClosureTension * M.rowwise().sum();
    out.wrench_closure = nonnegative_solution_exists(M, b, dof_);
  }

  const Vec6 gravity = robot_.gravity_wrench(pose);
  const bool bounded = std::isfinite(t_max_);
  for (int v = 0; v < num_vertices_; ++v) {
    const Vec6 w = gravity + vertices_[static_cast<std::size_t>(v)];
    bool held = false;
    if (bounded) {
      const TensionDistribution dist =
          distribute_tensions(M, w, t_min_, t_max_, TensionMethod::kExact, dof_);
      held = dist.feasible;
      if (!held) tension_binding(dist.tensions, t_min_, t_max_, out);
    } else {
      // T = t_min 1 + s, s >= 0, with M T + w = 0
      const Vec6 b = -(w + t_min_ * M.rowwise().sum());
      held = nonnegative_solution_exists(M, b, dof_);
      if (!held) {
        out.binding = Binding::kMinTension;
        out.index = -1;
      }
    }
    if (!held) {
      out.vertex = static_cast<std::int8_t>(vertex_codes_[static_cast<std::size_t>(v)]);
      return out;
    }
  }
  out.wrench_feasible = true;
  if (actuators_) {
    const ActuatorCheck c = actuators_->check(
        position, std::span<const Vec6>(vertices_.data(), static_cast<std::size_t>(num_vertices_)));
    out.actuator_feasible = c.feasible;
    out.actuator_limit = c.limit;
    out.actuator_winch = static_cast<std::int8_t>(c.winch);
    out.actuator_mode = c.mode;
    out.actuator_direction = static_cast<std::int8_t>(c.direction);
    out.actuator_vertex = static_cast<std::int8_t>(
        c.force < 0 ? -1 : vertex_codes_[static_cast<std::size_t>(c.force)]);
    out.actuator_ratio = static_cast<float>(c.ratio);
  }
  return out;
}

bool nonnegative_solution_exists(const StructureMatrix& M, const Vec6& b, int dof) {
  // Phase 1 of the simplex method with Bland's rule (Bland 1977, "New finite pivoting rules for
  // the simplex method", Math. Oper. Res. 2(2)): minimise the sum of artificials a in
  // [M I] [s; a] = b (rows signed so that b >= 0), starting from the basis a = b. Bland's rule
  // never cycles, so the method ends after finitely many pivots with the exact optimum; a
  // solution s >= 0 exists iff that optimum is 0. Tableau in fixed storage: dof <= 6 rows,
  // runs + dof + 1 <= 23 columns.
  const int n = static_cast<int>(M.cols());
  const int d = dof;
  const int rhs = n + d;
  constexpr int kRows = 7;
  constexpr int kCols = kMaxRuns + 6 + 1;
  double T[kRows][kCols] = {};
  int basis[6] = {};
  double scale = 1.0;
  double b_norm = 0.0;
  for (int i = 0; i < d; ++i) {
    const double sign = b(i) < 0.0 ? -1.0 : 1.0;
    for (int j = 0; j < n; ++j) {
      T[i][j] = sign * M(i, j);
      scale = std::max(scale, std::abs(M(i, j)));
    }
    T[i][n + i] = 1.0;
    T[i][rhs] = sign * b(i);
    b_norm += std::abs(b(i));
    basis[i] = n + i;
  }
  // reduced costs of the phase-1 objective sum(a) = sum(b) - sum_i (M s)_i; T[d][rhs] = -sum(a)
  for (int j = 0; j <= rhs; ++j) {
    if (j >= n && j < rhs) continue;
    double sum = 0.0;
    for (int i = 0; i < d; ++i) sum += T[i][j];
    T[d][j] = -sum;
  }
  const double pivot_tol = 1e-12 * scale;
  const int max_pivots = 50 * (n + d) + 50;  // a guard only: Bland's rule terminates
  for (int it = 0; it < max_pivots; ++it) {
    int enter = -1;
    for (int j = 0; j < rhs; ++j) {
      if (T[d][j] < -pivot_tol) {
        enter = j;
        break;
      }
    }
    if (enter < 0) break;
    int leave = -1;
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < d; ++i) {
      if (T[i][enter] > pivot_tol) {
        const double ratio = T[i][rhs] / T[i][enter];
        if (ratio < best || (ratio == best && basis[i] < basis[leave])) {
          best = ratio;
          leave = i;
        }
      }
    }
    if (leave < 0) break;  // unbounded below: impossible for a sum of nonnegative artificials
    const double p = T[leave][enter];
    for (int j = 0; j <= rhs; ++j) T[leave][j] /= p;
    for (int i = 0; i <= d; ++i) {
      if (i == leave || T[i][enter] == 0.0) continue;
      const double f = T[i][enter];
      for (int j = 0; j <= rhs; ++j) T[i][j] -= f * T[leave][j];
    }
    basis[leave] = enter;
  }
  const double artificial_sum = -T[d][rhs];
  return artificial_sum <= 1e-9 * std::max(1.0, b_norm);
}

InscribedBox largest_inscribed_box(const std::vector<bool>& mask, int resolution) {
  // For every z-range [z0, z1] the AND of its layers is a 2-D mask; its largest all-true
  // rectangle comes from the histogram-and-stack method row by row (O(M^2) per mask). The box
  // with the most cells is the best rectangle area times the range depth over all ranges:
  // O(M^4) in all. A range stops growing once its rectangle times the depth still to come
  // cannot beat the best (the AND only shrinks as z1 grows).
  const int M = resolution;
  const auto u = [](int i) { return static_cast<std::size_t>(i); };
  const std::size_t Ms = u(M);
  const auto at = [&](int x, int y, int z) { return (u(z) * Ms + u(y)) * Ms + u(x); };
  InscribedBox box;
  long best = 0;
  std::vector<char> layer(Ms * Ms);
  std::vector<int> height(Ms + 1);
  std::vector<int> stack;
  stack.reserve(Ms + 1);
  for (int z0 = 0; z0 < M; ++z0) {
    if (static_cast<long>(M - z0) * M * M <= best) break;
    for (int y = 0; y < M; ++y) {
      for (int x = 0; x < M; ++x) layer[u(y) * Ms + u(x)] = mask[at(x, y, z0)];
    }
    for (int z1 = z0; z1 < M; ++z1) {
      if (z1 > z0) {
        for (int y = 0; y < M; ++y) {
          for (int x = 0; x < M; ++x) {
            char& c = layer[u(y) * Ms + u(x)];
            c = static_cast<char>(c && mask[at(x, y, z1)]);
          }
        }
      }
      long area = 0;
      int rx = 0, ry = 0, rw = 0, rh = 0;
      std::fill(height.begin(), height.end(), 0);
      for (int y = 0; y < M; ++y) {
        for (int x = 0; x < M; ++x) {
          height[u(x)] = layer[u(y) * Ms + u(x)] ? height[u(x)] + 1 : 0;
        }
        stack.clear();
        for (int x = 0; x <= M; ++x) {
          const int hx = x < M ? height[u(x)] : 0;
          while (!stack.empty() && height[u(stack.back())] >= hx) {
            const int h = height[u(stack.back())];
            stack.pop_back();
            const int left = stack.empty() ? 0 : stack.back() + 1;
            const long a = static_cast<long>(h) * (x - left);
            if (a > area) {
              area = a;
              rx = left;
              rw = x - left;
              ry = y - h + 1;
              rh = h;
            }
          }
          stack.push_back(x);
        }
      }
      if (area == 0) break;
      const int depth = z1 - z0 + 1;
      if (area * depth > best) {
        best = area * depth;
        box.found = true;
        box.first = {rx, ry, z0};
        box.count = {rw, rh, depth};
      }
      if (area * (M - z0) <= best) break;
    }
  }
  return box;
}

WrenchWorkspaceResult evaluate_wrench_workspace(const CableRobot& robot,
                                                const WrenchWorkspaceOptions& options) {
  const WrenchWorkspaceEvaluator evaluator(robot, options);
  WrenchWorkspaceResult result;
  const int M = options.resolution;
  const Box& box = robot.box();
  result.resolution = M;
  result.dof = robot.dof();
  result.lower = Vec3(0.0, 0.0, -box.v);
  result.cell = Vec3(box.d, box.s, box.v) / M;
  result.orientation = evaluator.orientation_rpy();
  result.min_tension = evaluator.min_tension();
  result.max_tension = evaluator.max_tension();
  result.wrench_vertices = evaluator.num_vertices();
  result.actuator_evaluated = evaluator.actuators().has_value();
  const std::size_t Ms = static_cast<std::size_t>(M);
  const std::size_t n = Ms * Ms * Ms;
  result.points.resize(n);
  result.threads = cdpr::thread_count(options.threads);

  // each point depends on its indices only, so the split over threads cannot change a bit
  const auto start = std::chrono::steady_clock::now();
  std::atomic<bool> stopped{false};
  cdpr::parallel_for(n, result.threads, kGrain, [&](std::size_t begin, std::size_t end) {
    if (options.stop != nullptr && options.stop->load()) {
      stopped.store(true);
      return;
    }
    for (std::size_t i = begin; i != end; ++i) {
      const int ix = static_cast<int>(i % Ms);
      const int iy = static_cast<int>((i / Ms) % Ms);
      const int iz = static_cast<int>(i / (Ms * Ms));
      result.points[i] = evaluator.classify(result.position(ix, iy, iz));
    }
  });
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.interrupted = stopped.load();

  const double cell_volume = result.cell.prod();
  std::vector<bool> feasible(n), actuator(n);
  for (std::size_t i = 0; i < n; ++i) {
    const WrenchWorkspacePoint& p = result.points[i];
    result.kinematic.points += p.kinematic ? 1 : 0;
    result.wrench_feasible.points += p.wrench_feasible ? 1 : 0;
    result.wrench_closure.points += p.wrench_closure ? 1 : 0;
    result.actuator.points += p.actuator_feasible ? 1 : 0;
    feasible[i] = p.wrench_feasible;
    actuator[i] = p.actuator_feasible;
  }
  for (WorkspaceMeasure* c :
       {&result.kinematic, &result.wrench_feasible, &result.wrench_closure, &result.actuator}) {
    c->volume_m3 = static_cast<double>(c->points) * cell_volume;
    c->fraction = static_cast<double>(c->points) / static_cast<double>(n);
  }
  const auto inscribed = [&](const std::vector<bool>& mask) {
    InscribedBox b = largest_inscribed_box(mask, M);
    if (b.found) {
      b.min_point = result.position(b.first[0], b.first[1], b.first[2]);
      b.max_point = result.position(b.first[0] + b.count[0] - 1, b.first[1] + b.count[1] - 1,
                                    b.first[2] + b.count[2] - 1);
      b.volume_m3 = static_cast<double>(b.count[0]) * static_cast<double>(b.count[1]) *
                    static_cast<double>(b.count[2]) * cell_volume;
    }
    return b;
  };
  result.inscribed = inscribed(feasible);
  if (result.actuator_evaluated) result.inscribed_actuator = inscribed(actuator);
  return result;
}

std::string actuator_binding_text(const CableRobot& robot, const WrenchWorkspacePoint& point,
                                  const WrenchWorkspaceEvaluator& evaluator,
                                  const Vec6& half_widths) {
  if (point.actuator_limit == ActuatorLimit::kNone || point.actuator_winch < 0 ||
      !evaluator.actuators()) {
    return "none";
  }
  std::string text = std::string(to_string(point.actuator_limit)) + ":" +
                     robot.winch_names().at(static_cast<std::size_t>(point.actuator_winch)) + "@" +
                     to_string(point.actuator_mode);
  if (point.actuator_direction >= 0) {
    // the signs of the direction's components (the grid directions' names)
    const Vec3& d =
        evaluator.actuators()->directions().at(static_cast<std::size_t>(point.actuator_direction));
    text += "(";
    for (int i = 0; i < 3; ++i) {
      if (std::abs(d(i)) > 1e-12) text += std::string(d(i) > 0 ? "+" : "-") + "xyz"[i];
    }
    text += ")";
  }
  bool any = false;
  for (int i = 0; i < 6; ++i) {
    if (half_widths(i) > 0.0) {
      text += any ? "" : "/";
      any = true;
      text += ((point.actuator_vertex >> i) & 1) != 0 ? "+" : "-";
      text += axis_name(i);
    }
  }
  return text;
}

std::string binding_text(const CableRobot& robot, const WrenchWorkspacePoint& point,
                         const Vec6& half_widths) {
  const auto run = [&](int r) {
    return r < 0 ? std::string() : ":" + robot.spec().runs.at(static_cast<std::size_t>(r)).name;
  };
  std::string text;
  switch (point.binding) {
    case Binding::kNone:
      return "none";
    case Binding::kAboveAnchors:
      return "above_anchors";
    case Binding::kOutsideBox:
      return "outside_box:" + robot.cable_name(point.index);
    case Binding::kZeroLength:
      return "zero_length:" + robot.cable_name(point.index);
    case Binding::kSingular:
      return "singular";
    case Binding::kMinTension:
      text = "t_min" + run(point.index);
      break;
    case Binding::kMaxTension:
      text = "t_max" + run(point.index);
      break;
  }
  bool any = false;
  for (int i = 0; i < 6; ++i) {
    if (half_widths(i) > 0.0) {
      text += any ? "" : "@";
      any = true;
      text += ((point.vertex >> i) & 1) != 0 ? "+" : "-";
      text += axis_name(i);
    }
  }
  return text;
}

}  // namespace cdpr
