#include "cdpr/dynamics/cable_plant.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Dense>

#include "cdpr/error.hpp"

namespace cdpr {
namespace {

using WinchMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxWinches, kMaxWinches>;
using TwistWinchMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxWinches>;

// What the mesh factors leave unchanged at one state. Each drum's equation splits as
// M_k = e_k a_k + c_k + (e_k I_m,k + I_d,k) s_k with s = J nu' (sec. 12, exact_mesh_solve's
// notation): a = k_t i + b_m theta' + I_m Theta h, c = I_d Theta h.
struct Frame {
  int n{0};
  Vec6 twist{Vec6::Zero()};
  WinchJacobian jd;  // J, with the rotation columns zeroed for a point mass
  WinchVector bias;  // Theta h = theta'' - J nu'
  WinchVector a, c, im, id;
  Mat6 mass0{Mat6::Identity()};  // M_A (a point mass: m 1 and an inert identity block)
  Vec6 wrench0{Vec6::Zero()};    // w_ext + w_gravity - b
};

void prepare(const CablePlant& plant, const PlantState& state, const WinchVector& voltage,
             const Vec6& external_wrench, PlantOutput& out, Frame& f) {
  const int n = plant.num_winches();
  const int dof = plant.dof;
  const Mat3 R = state.pose.rotation();
  f.n = n;
  f.twist = state.twist;
  if (dof == 3) f.twist.tail<3>().setZero();

  out.cables = cable_state(plant.cables, state.pose);
  const CableRates rates = cable_rates(out.cables, f.twist);
  // theta' = Theta l' = -Theta A nu
  out.jacobian = -plant.angle_map * out.cables.structure.transpose();
  out.winch_angles = plant.angle_map * (out.cables.lengths - plant.reference_lengths);
  out.winch_rates = out.jacobian * f.twist;
  f.bias = plant.angle_map * rates.acceleration_bias;
  f.jd = out.jacobian;
  if (dof == 3) f.jd.rightCols<3>().setZero();

  out.current.resize(n);
  out.current_rate.resize(n);
  f.a.resize(n);
  f.c.resize(n);
  f.im.resize(n);
  f.id.resize(n);
  for (int i = 0; i < n; ++i) {
    const DriveTrain& d = plant.drives[static_cast<std::size_t>(i)];
    const double q_rate = -out.winch_rates(i);
    if (d.inductance > 0.0) {
      out.current(i) = state.current(i);
      out.current_rate(i) =
          (voltage(i) - d.resistance * state.current(i) - d.back_emf * q_rate) / d.inductance;
    } else {
      out.current(i) = (voltage(i) - d.back_emf * q_rate) / d.resistance;
      out.current_rate(i) = 0.0;
    }
    f.a(i) = d.torque_constant * out.current(i) + d.motor_damping * out.winch_rates(i) +
             d.motor_inertia * f.bias(i);
    f.c(i) = d.drum_inertia * f.bias(i);
    f.im(i) = d.motor_inertia;
    f.id(i) = d.drum_inertia;
  }

  const Mat6 mass = mass_matrix(plant.body, R);
  f.wrench0 = external_wrench + gravity_wrench(plant.body, R, plant.gravity);
  if (dof == 6) {
    f.mass0 = mass;
    f.wrench0 -= bias_wrench(plant.body, R, f.twist);
  } else {
    f.mass0.setIdentity();
    f.mass0.topLeftCorner<3, 3>() = mass.topLeftCorner<3, 3>();
    f.wrench0.tail<3>().setZero();
  }
}

// The plant at mesh factors e: nu', s = J nu', q = a + I_m s and the mesh powers
// P = -(M - I_d theta'') theta' = -e theta' q.
struct Evaluation {
  Eigen::LLT<Mat6> llt;
  Vec6 acceleration{Vec6::Zero()};
  WinchVector s, q, power;
};

void evaluate(const Frame& f, const WinchVector& theta_rate, const WinchVector& e, Evaluation& ev) {
  const WinchVector inertia = e.cwiseProduct(f.im) + f.id;
  const Mat6 mass = f.mass0 + f.jd.transpose() * inertia.asDiagonal() * f.jd;
  const Vec6 rhs = f.wrench0 - f.jd.transpose() * (e.cwiseProduct(f.a) + f.c);
  ev.llt.compute(mass);
  ev.acceleration = ev.llt.solve(rhs);
  ev.s = f.jd * ev.acceleration;
  ev.q = f.a + f.im.cwiseProduct(ev.s);
  ev.power = -e.cwiseProduct(theta_rate).cwiseProduct(ev.q);
}

// Torques, accelerations and the power ledger at the factors e that `ev` was evaluated at.
void finish(const CablePlant& plant, const Frame& f, const WinchVector& voltage,
            const Vec6& external_wrench, const WinchVector& e, const Evaluation& ev,
            PlantOutput& out) {
  const int n = f.n;
  out.acceleration = ev.acceleration;
  out.winch_accel = ev.s + f.bias;
  out.torques = e.cwiseProduct(f.a) + f.c + (e.cwiseProduct(f.im) + f.id).cwiseProduct(ev.s);
  out.cable_wrench = -out.jacobian.transpose() * out.torques;
  out.mesh_factor = e;
  out.mesh_power = ev.power;
  out.gear_loss_power.resize(n);
  double dissipated = 0.0;
  for (int i = 0; i < n; ++i) {
    const DriveTrain& d = plant.drives[static_cast<std::size_t>(i)];
    const double theta_rate = out.winch_rates(i);
    out.gear_loss_power(i) = DriveTrain::gear_loss(ev.power(i), e(i));
    // sec. 6.2: datasheet k_e and k_t differ by a few %, (k_e - k_t) i q' leaves the ledger
    dissipated += d.resistance * out.current(i) * out.current(i) +
                  d.motor_damping * theta_rate * theta_rate + out.gear_loss_power(i) -
                  (d.back_emf - d.torque_constant) * out.current(i) * theta_rate;
  }
  out.electrical_power = voltage.head(n).dot(out.current);
  out.dissipated_power = dissipated;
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

bool is_passive(const DriveTrain& d) { return d.gear_model == GearEfficiencyModel::kPassive; }

}  // namespace

void plant_dynamics(const CablePlant& plant, const PlantState& state, const WinchVector& voltage,
                    const Vec6& external_wrench, const WinchVector& mesh_factors,
                    PlantOutput& out) {
  Frame f;
  prepare(plant, state, voltage, external_wrench, out, f);
  Evaluation ev;
  const WinchVector e = mesh_factors.head(f.n);
  evaluate(f, out.winch_rates, e, ev);
  finish(plant, f, voltage, external_wrench, e, ev, out);
  out.mesh_evaluations = 1;
}

// exact_mesh_solve (dynamics.cpp) for n winches. With W = J mass^-1 J^T, dnu'/de_j =
// -mass^-1 J_j^T q_j, so dP_k/de_j = -theta'_k (delta_kj q_k - e_k I_m,k W_kj q_j), and the
// residual r = mesh_factor(P(e)) - e takes Newton steps (1 - diag(de/dP) dP/de) de = r. The map
// e -> mesh_factor(P(e)) contracts (solve_mesh_factors), so a step that does not shrink |r|
// gives way to the plain pass. The root is unique: the path changes e only below 1e-14.
void plant_forward_dynamics(const CablePlant& plant, const PlantState& state,
                            const WinchVector& voltage, const Vec6& external_wrench,
                            PlantOutput& out, const WinchVector* mesh_start) {
  Frame f;
  prepare(plant, state, voltage, external_wrench, out, f);
  const int n = f.n;
  WinchVector e(n), log_eta(n);
  bool passive = false;
  for (int k = 0; k < n; ++k) {
    const DriveTrain& d = plant.drives[static_cast<std::size_t>(k)];
    const bool p = is_passive(d);
    passive = passive || p;
    e(k) = p && mesh_start != nullptr ? (*mesh_start)(k) : d.mesh_factor(0.0);
    if (p) e(k) = std::clamp(e(k), d.efficiency, 1.0 / d.efficiency);
    log_eta(k) = std::log(d.efficiency);
  }
  const WinchVector& theta_rate = out.winch_rates;
  Evaluation ev;
  evaluate(f, theta_rate, e, ev);
  int evaluations = 1;
  if (passive) {
    constexpr int kMaxPasses = 60;
    double last_residual = std::numeric_limits<double>::infinity();
    WinchVector last_e = e;
    WinchVector r(n), slope(n);
    for (int pass = 1; pass < kMaxPasses; ++pass) {
      double residual = 0.0;
      for (int k = 0; k < n; ++k) {
        const DriveTrain::FactorAndSlope fs =
            plant.drives[static_cast<std::size_t>(k)].mesh_factor_and_slope(ev.power(k),
                                                                            log_eta(k));
        r(k) = fs.value - e(k);
        slope(k) = fs.slope;
        residual = std::max(residual, std::abs(r(k)));
      }
      if (residual < 1e-14) break;
      if (!(residual < last_residual)) {
        // the Newton step overshot: the plain pass from the last point, which contracts
        e = last_e;
        evaluate(f, theta_rate, e, ev);
        for (int k = 0; k < n; ++k) {
          const DriveTrain& d = plant.drives[static_cast<std::size_t>(k)];
          if (is_passive(d)) e(k) = d.mesh_factor(ev.power(k), log_eta(k));
        }
        evaluate(f, theta_rate, e, ev);
        evaluations += 2;
        last_residual = std::numeric_limits<double>::infinity();
        continue;
      }
      last_residual = residual;
      last_e = e;
      WinchVector step = r;
      if (slope.cwiseAbs().maxCoeff() > 0.0) {
        const TwistWinchMatrix minv_jt = ev.llt.solve(f.jd.transpose());
        const WinchMatrix W = f.jd * minv_jt;
        WinchMatrix newton = WinchMatrix::Identity(n, n);
        for (int k = 0; k < n; ++k) {
          for (int j = 0; j < n; ++j) {
            const double dp =
                -theta_rate(k) * ((k == j ? ev.q(k) : 0.0) - e(k) * f.im(k) * W(k, j) * ev.q(j));
            newton(k, j) -= slope(k) * dp;
          }
        }
        // I minus the slope of a contraction: regular
        step = newton.partialPivLu().solve(r);
      }
      for (int k = 0; k < n; ++k) {
        const DriveTrain& d = plant.drives[static_cast<std::size_t>(k)];
        // the root lies in [eta, 1/eta]
        if (is_passive(d)) e(k) = std::clamp(e(k) + step(k), d.efficiency, 1.0 / d.efficiency);
      }
      evaluate(f, theta_rate, e, ev);
      ++evaluations;
    }
  }
  finish(plant, f, voltage, external_wrench, e, ev, out);
  out.mesh_evaluations = evaluations;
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
  for (int i = 0; i < n; ++i)
    p.drives[static_cast<std::size_t>(i)] = drives[static_cast<std::size_t>(i)];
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
  const CableRates rates = cable_rates(cables, nu);
  WinchJacobian J = -plant.angle_map * cables.structure.transpose();
  if (dof == 3) J.rightCols<3>().setZero();
  r.winch_angles = plant.angle_map * (cables.lengths - plant.reference_lengths);
  r.winch_rates = J * nu;
  r.winch_accel = J * nu_dot + plant.angle_map * rates.acceleration_bias;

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
  const auto theta_t = plant.angle_map.transpose();  // cable forces t = Theta^T M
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
