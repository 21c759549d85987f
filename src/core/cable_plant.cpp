#include "cdpr/dynamics/cable_plant.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Dense>

#include "cdpr/error.hpp"
#include "winch_coupling.hpp"

namespace cdpr {
namespace {

using WinchMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxWinches, kMaxWinches>;
using TwistWinchMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxWinches>;

// A plant without windings winds every winch on a constant drum: the unit radius leaves the
// tables' angles as they are.
const Winding& winding_of(const CablePlant& plant, int i) {
  static const Winding unit = Winding::constant(1.0);
  return plant.windings.empty() ? unit : plant.windings[static_cast<std::size_t>(i)];
}

std::string_view name_of(const CablePlant& plant, int i) {
  return plant.winch_names.empty()
             ? std::string_view("?")
             : std::string_view(plant.winch_names[static_cast<std::size_t>(i)]);
}

WinchVector reference_radii(const CablePlant& plant) {
  WinchVector r(plant.num_winches());
  for (int i = 0; i < plant.num_winches(); ++i) r(i) = winding_of(plant, i).reference_radius();
  return r;
}

// The kinematics in front of the winch-space solve (winch_coupling.hpp): cable state, winch
// angles, rates and the acceleration bias Theta h, the carrier's mass matrix and wrench.
struct Frame {
  int n{0};
  Vec6 twist{Vec6::Zero()};
  WinchVector bias;             // Theta h = theta'' - J nu'
  Mat6 mass{Mat6::Identity()};  // M_A
  Vec6 wrench{Vec6::Zero()};    // w_ext + w_gravity - b
};

void prepare(const CablePlant& plant, const PlantState& state, const WinchVector& voltage,
             const Vec6& external_wrench, PlantOutput& out, Frame& f) {
  const int n = plant.num_winches();
  const Mat3 R = state.pose.rotation();
  f.n = n;
  f.twist = state.twist;
  if (plant.dof == 3) f.twist.tail<3>().setZero();

  out.cables = cable_state(plant.cables, state.pose);
  WinchKinematics k;
  winch_kinematics(plant, out.cables, f.twist, k);
  out.jacobian = k.jacobian;
  out.winch_angles = k.angles;
  out.winch_rates = k.rates;
  out.winding_radius = k.radius;
  f.bias = k.bias;
  internal::drive_currents(plant.drives, n, voltage, state.current, out.winch_rates, out.current,
                           out.current_rate);
  f.mass = mass_matrix(plant.body, R);
  f.wrench = external_wrench + gravity_wrench(plant.body, R, plant.gravity);
  if (plant.dof == 6) f.wrench -= bias_wrench(plant.body, R, f.twist);
}

// The winch-space solve for the plant's degrees of freedom (the translation of a point mass).
template <int Dof>
void solve(const CablePlant& plant, const Frame& f, PlantOutput& out, const WinchVector* mesh_start,
           const WinchVector* mesh_fixed) {
  internal::WinchSpace<Dof> ws;
  ws.n = f.n;
  ws.jacobian = out.jacobian.leftCols<Dof>();
  ws.theta_rate = out.winch_rates;
  ws.bias = f.bias;
  ws.current = out.current;
  ws.mass = f.mass.topLeftCorner<Dof, Dof>();
  ws.wrench = f.wrench.head<Dof>();
  internal::WinchSolution<Dof> sol;
  internal::solve_winch_space<Dof>(plant.drives, ws, mesh_start, sol, mesh_fixed);
  out.acceleration.setZero();
  out.acceleration.head<Dof>() = sol.acceleration;
  out.winch_accel = ws.jacobian * sol.acceleration + f.bias;
  out.torques = sol.torques;
  out.mesh_factor = sol.mesh_factor;
  out.mesh_power = sol.mesh_power;
  out.mesh_evaluations = sol.evaluations;
}

void forward(const CablePlant& plant, const PlantState& state, const WinchVector& voltage,
             const Vec6& external_wrench, PlantOutput& out, const WinchVector* mesh_start,
             const WinchVector* mesh_fixed) {
  Frame f;
  prepare(plant, state, voltage, external_wrench, out, f);
  if (plant.dof == 6) {
    solve<6>(plant, f, out, mesh_start, mesh_fixed);
  } else {
    solve<3>(plant, f, out, mesh_start, mesh_fixed);
  }
  out.cable_wrench = -out.jacobian.transpose() * out.torques;
  const internal::DrivePower power =
      internal::drive_power(plant.drives, f.n, voltage, out.current, out.winch_rates,
                            out.mesh_power, out.mesh_factor, out.gear_loss_power);
  out.electrical_power = power.electrical;
  out.dissipated_power = power.dissipated;
  out.external_power = external_wrench.dot(f.twist);
}

// The least-squares M of minimum norm for the first `rows` rows of A M = b: M = A^T (A A^T)^+ b,
// the pseudo-inverse of the small Gram matrix by its eigenvalues (fixed size: no heap, unlike
// a decomposition of the 6 x n matrix). Unused rows get an identity block and a zero right side.
WinchVector min_norm_solve(const TwistWinchMatrix& A, const Vec6& b, int rows) {
  TwistWinchMatrix a = A;
  Vec6 rhs = b;
  a.bottomRows(6 - rows).setZero();
  rhs.tail(6 - rows).setZero();
  Mat6 gram = a * a.transpose();
  for (int k = rows; k < 6; ++k) gram(k, k) = 1.0;
  const Eigen::SelfAdjointEigenSolver<Mat6> eig(gram);
  const Vec6& lambda = eig.eigenvalues();
  const double floor = 1e-12 * lambda.cwiseAbs().maxCoeff();
  Vec6 y = eig.eigenvectors().transpose() * rhs;
  for (int k = 0; k < 6; ++k) y(k) = lambda(k) > floor ? y(k) / lambda(k) : 0.0;
  return a.transpose() * (eig.eigenvectors() * y);
}

}  // namespace

void winch_kinematics(const CablePlant& plant, const CableState& cables, const Vec6& twist,
                      WinchKinematics& out) {
  const int n = plant.num_winches();
  const CableRates rates = cable_rates(cables, twist);
  // the tables: theta_lin = Theta (l - l_ref), J_lin = -Theta A, Theta h
  out.angles = plant.angle_map * (cables.lengths - plant.reference_lengths);
  out.jacobian = -plant.angle_map * cables.structure.transpose();
  out.bias = plant.angle_map * rates.acceleration_bias;
  if (plant.dof == 3) out.jacobian.rightCols<3>().setZero();
  out.radius.resize(n);
  out.rates.resize(n);
  for (int i = 0; i < n; ++i) {
    const Winding& w = winding_of(plant, i);
    const double r_ref = w.reference_radius();
    const WindingPoint point = w.at_payout(r_ref * out.angles(i), out.angles(i), name_of(plant, i));
    const double scale = r_ref / point.radius;  // 1 for a constant drum
    out.angles(i) = point.theta;
    out.radius(i) = point.radius;
    out.jacobian.row(i) *= scale;
    out.rates(i) = out.jacobian.row(i).dot(twist);
    out.bias(i) =
        scale * out.bias(i) - w.radius_slope(point) * out.rates(i) * out.rates(i) / point.radius;
  }
}

CableVector cable_forces(const CablePlant& plant, const WinchVector& torques,
                         const WinchVector& radius) {
  const WinchVector scale = reference_radii(plant).cwiseQuotient(radius);
  return plant.angle_map.transpose() * scale.cwiseProduct(torques);
}

void plant_dynamics(const CablePlant& plant, const PlantState& state, const WinchVector& voltage,
                    const Vec6& external_wrench, const WinchVector& mesh_factors,
                    PlantOutput& out) {
  const WinchVector e = mesh_factors.head(plant.num_winches());
  forward(plant, state, voltage, external_wrench, out, nullptr, &e);
}

void plant_forward_dynamics(const CablePlant& plant, const PlantState& state,
                            const WinchVector& voltage, const Vec6& external_wrench,
                            PlantOutput& out, const WinchVector* mesh_start) {
  forward(plant, state, voltage, external_wrench, out, mesh_start, nullptr);
}

CablePlant make_cable_plant(const CableRobot& robot, std::span<const DriveTrain> drives) {
  const int n = robot.num_winches();
  if (static_cast<int>(drives.size()) != n) {
    throw InvalidArgument("make_cable_plant: " + std::to_string(drives.size()) +
                          " drive trains for " + std::to_string(n) + " winches");
  }
  if (n > kMaxWinches) {
    throw InvalidArgument("make_cable_plant: more than " + std::to_string(kMaxWinches) +
                          " winches");
  }
  // Theta = diag(1/R) S^+ B: S diag(R) theta = B (l - l_ref) (cable_robot.hpp)
  const Eigen::MatrixXd S = robot.winch_runs();
  const Eigen::MatrixXd B = robot.run_cables();
  const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(S);
  const Eigen::MatrixXd C = cod.solve(B);
  if (cod.rank() < n || !((B - S * C).cwiseAbs().maxCoeff() <= 1e-9)) {
    throw InvalidArgument("make_cable_plant: the routing of '" + robot.name() +
                          "' defines no winch angle map (rank S < winches, or run lengths no "
                          "winch motion produces)");
  }
  CablePlant p;
  p.dof = robot.dof();
  p.body.mass = robot.mass();
  p.body.center_of_mass = robot.center_of_mass();
  p.body.inertia = robot.inertia();
  p.gravity = robot.gravity();
  p.cables = robot.cables();
  p.angle_map = robot.winch_radii().cwiseInverse().asDiagonal() * C;
  p.reference_lengths = cable_lengths(p.cables, robot.reference_pose());
  for (int i = 0; i < n; ++i) {
    p.drives[static_cast<std::size_t>(i)] = drives[static_cast<std::size_t>(i)];
    p.windings.push_back(robot.winding(i));
  }
  p.winch_names = robot.winch_names();
  return p;
}

PlantInverse plant_inverse_dynamics(const CablePlant& plant, const Pose& pose, const Vec6& twist,
                                    const Vec6& acceleration, const Vec6& external_wrench,
                                    double t_min, double t_max, TensionMethod method,
                                    const WinchVector* current_rate) {
  const int n = plant.num_winches();
  const int m = plant.cables.size();
  const int dof = plant.dof;
  const Mat3 R = pose.rotation();
  Vec6 nu = twist, nu_dot = acceleration;
  if (dof == 3) {
    nu.tail<3>().setZero();
    nu_dot.tail<3>().setZero();
  }
  PlantInverse r;
  const CableState cables = cable_state(plant.cables, pose);
  WinchKinematics wk;
  winch_kinematics(plant, cables, nu, wk);
  const WinchJacobian& J = wk.jacobian;
  r.winch_angles = wk.angles;
  r.winch_rates = wk.rates;
  r.winch_accel = J * nu_dot + wk.bias;

  // M_A nu' + b = w_ext + w_gravity + w_c (sec. 12)
  r.required_wrench = mass_matrix(plant.body, R) * nu_dot -
                      gravity_wrench(plant.body, R, plant.gravity) - external_wrench;
  if (dof == 6) {
    r.required_wrench += bias_wrench(plant.body, R, nu);
  } else {
    r.required_wrench.tail<3>().setZero();
  }

  // the rows the winches control: all of them, or the translation when rank J < dof
  int rank = 3;
  if (dof == 6) {
    Eigen::FullPivLU<WinchJacobian> lu(J);
    lu.setThreshold(1e-9);
    rank = static_cast<int>(lu.rank());
  }
  r.controlled_rows = dof == 6 && rank == 6 ? 6 : 3;
  const int rows = r.controlled_rows;

  // the torques: from bounded tensions where each cable has its winch, else least squares
  bool bounded = true;
  // cable forces t = Theta^T diag(R_ref / R_eff) M
  const WinchVector scale = reference_radii(plant).cwiseQuotient(wk.radius);
  const WinchCableMatrix theta_s = scale.asDiagonal() * plant.angle_map;
  const auto theta_t = theta_s.transpose();
  // each cable on a winch of its own (Theta a scaled permutation): the bounds are on t
  bool own_winch = n == m;
  for (int k = 0; k < n && own_winch; ++k) {
    own_winch = (plant.angle_map.row(k).array() != 0.0).count() == 1 &&
                (plant.angle_map.col(k).array() != 0.0).count() == 1;
  }
  r.bounds_checked = own_winch;
  if (dof == 3 && n == 3) {
    const Mat3 Jt = J.leftCols<3>().transpose();
    r.torques = -Jt.partialPivLu().solve(r.required_wrench.head<3>());
  } else if (own_winch) {
    const TensionDistribution dist =
        distribute_tensions(cables.structure, -r.required_wrench, t_min, t_max, method, rows);
    bounded = dist.feasible;
    const WinchMatrix theta_square = theta_t;
    r.torques = theta_square.partialPivLu().solve(dist.tensions);
  } else {
    r.torques = min_norm_solve(-J.transpose(), r.required_wrench, rows);
  }
  r.tensions = theta_t * r.torques;
  r.cable_wrench = -J.transpose() * r.torques;
  const Vec6 miss = r.cable_wrench - r.required_wrench;
  r.residual = miss.head(rows).norm();
  r.moment_residual = dof == 6 && rows == 3 ? miss.tail<3>().norm() : 0.0;

  // the drives: the motion fixes each mesh power, hence e
  r.current.resize(n);
  r.voltage.resize(n);
  r.mesh_factor.resize(n);
  r.mesh_power.resize(n);
  bool finite = true;
  for (int k = 0; k < n; ++k) {
    const DriveTrain& d = plant.drives[static_cast<std::size_t>(k)];
    const double theta_rate = r.winch_rates(k);
    r.mesh_power(k) = -(r.torques(k) - d.drum_inertia * r.winch_accel(k)) * theta_rate;
    const double e = d.mesh_factor(r.mesh_power(k));
    r.mesh_factor(k) = e;
    const LumpedDrive l = d.lumped(e);
    // k_t i = M - I theta'' - b theta'
    r.current(k) =
        (r.torques(k) - l.inertia * r.winch_accel(k) - l.damping * theta_rate) / l.torque_constant;
    const double di = current_rate != nullptr ? (*current_rate)(k) : 0.0;
    r.voltage(k) = d.resistance * r.current(k) + d.inductance * di - d.back_emf * theta_rate;
    finite = finite && std::isfinite(r.voltage(k)) && std::isfinite(r.torques(k));
  }
  const double tol = 1e-10 * std::max({1.0, std::abs(t_min), std::abs(t_max)});
  const bool in_bounds =
      !own_winch || (r.tensions.minCoeff() >= t_min - tol && r.tensions.maxCoeff() <= t_max + tol);
  r.feasible = finite && bounded && in_bounds &&
               r.residual <= 1e-9 * std::max(1.0, r.required_wrench.head(rows).norm());
  return r;
}

double plant_energy(const CablePlant& plant, const PlantState& state,
                    const WinchVector& winch_rates) {
  const Mat3 R = state.pose.rotation();
  Vec6 twist = state.twist;
  if (plant.dof == 3) twist.tail<3>().setZero();
  const Vec3 com = state.pose.position + R * plant.body.center_of_mass;
  double e = kinetic_energy(plant.body, R, twist) + plant.body.mass * plant.gravity * com.z();
  for (int i = 0; i < plant.num_winches(); ++i) {
    const DriveTrain& d = plant.drives[static_cast<std::size_t>(i)];
    e += 0.5 * d.total_inertia() * winch_rates(i) * winch_rates(i);
    if (d.inductance > 0.0) e += 0.5 * d.inductance * state.current(i) * state.current(i);
  }
  return e;
}

}  // namespace cdpr
