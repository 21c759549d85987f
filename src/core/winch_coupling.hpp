/// @file
/// The core every plant shares (docs/dynamics.md secs. 6 and 12): n drive trains coupled to a
/// carrier of Dof degrees of freedom through winch space, theta' = J nu and
/// theta'' = J nu' + bias. With each drive's lumped equation at mesh factor e_k,
///   M_k = e_k a_k + c_k + (e_k I_m,k + I_d,k) s_k,  s = J nu',
///   a = k_t i + b_m theta' + I_m bias,  c = I_d bias,
/// the carrier's M_A nu' = w - J^T M gives the symmetric positive definite system
///   (M_A + J^T diag(e I_m + I_d) J) nu' = w - J^T (e a + c),
/// and each mesh factor must agree with the mesh power it produces, P_k = -e_k theta'_k q_k,
/// q = a + I_m s. The seed models (3-DOF, three winches, dynamics.cpp) and the general plant
/// (cable_plant.cpp) are this one solve with different kinematics in front of it.
#pragma once

#include <span>

#include "cdpr/dynamics/drive_train.hpp"
#include "cdpr/types.hpp"

namespace cdpr::internal {

/// Storage for N winches, or kMaxWinches for Eigen::Dynamic (a variable template: GCC 12 emits
/// no explicit instantiation for a signature spelled with the conditional expression itself).
template <int N>
inline constexpr int kWinchCapacity = N == Eigen::Dynamic ? kMaxWinches : N;

/// Winch-space vectors: N winches, or Eigen::Dynamic (at most kMaxWinches).
template <int N>
using WinchVec = Eigen::Matrix<double, N, 1, 0, kWinchCapacity<N>, 1>;

/// The plant at one state, reduced to winch space. Dof 3: a point mass (nu = v_A); Dof 6: a
/// rigid body (nu = [v_A; w]). N: the winch count when fixed at compile time (the seed models'
/// 3, which keeps their hot path in fixed-size arithmetic), else Eigen::Dynamic.
template <int Dof, int N = Eigen::Dynamic>
struct WinchSpace {
  using Vector = WinchVec<N>;
  using Jacobian = Eigen::Matrix<double, N, Dof, 0, kWinchCapacity<N>, Dof>;
  int n{0};
  Jacobian jacobian;                     ///< J: theta' = J nu [rad/m, rad/rad]
  Vector theta_rate;                     ///< theta' [rad/s]
  Vector bias;                           ///< theta'' - J nu' [rad/s^2]
  Vector current;                        ///< armature currents [A]
  Eigen::Matrix<double, Dof, Dof> mass;  ///< M_A (carrier only) [kg, kg m^2]
  Eigen::Matrix<double, Dof, 1> wrench;  ///< w_ext + w_gravity - b [N, N m]
};

template <int Dof, int N = Eigen::Dynamic>
struct WinchSolution {
  Eigen::Matrix<double, Dof, 1> acceleration;  ///< nu'
  WinchVec<N> torques;      ///< M, rope torque on each drum (pay-out sense) [N m]
  WinchVec<N> mesh_factor;  ///< e
  WinchVec<N> mesh_power;   ///< P [W]
  int evaluations{1};       ///< linear solves the mesh factors took
};

/// Solves the coupled system with each passive mesh at the factor its own mesh power implies:
/// a coupled Newton on e (dP_k/de_j = -theta'_k (delta_kj q_k - e_k I_m,k W_kj q_j),
/// W = J mass^-1 J^T), the plain pass e <- mesh_factor(P(e)), which contracts, where a step does
/// not shrink the residual, e kept in [eta, 1/eta], stop at max |mesh_factor(P(e)) - e| < 1e-14.
/// The root is unique, so the path changes e only below that test. Allocation-free.
/// @param[in] drives the first ws.n are used
/// @param[in] mesh_start passive meshes start there (a nearby state's solution); null: at rest
/// @param[in] mesh_fixed solve at these factors, without the mesh-power consistency
template <int Dof, int N = Eigen::Dynamic>
void solve_winch_space(std::span<const DriveTrain> drives, const WinchSpace<Dof, N>& ws,
                       const WinchVec<N>* mesh_start, WinchSolution<Dof, N>& out,
                       const WinchVec<N>* mesh_fixed = nullptr);

/// ln(eta), remembered per drive slot k < kMaxWinches for the last eta seen there (the same
/// drives come back on every call of a run).
[[nodiscard]] double log_efficiency(double efficiency, int k);

/// The armature currents: states where a drive has inductance (di/dt from the voltage), the
/// algebraic (u - k_e q') / R elsewhere. q' = -theta'. Vec: a winch-space vector type.
template <typename Vec>
void drive_currents(std::span<const DriveTrain> drives, int n, const Vec& voltage,
                    const Vec& state_current, const Vec& theta_rate, Vec& current,
                    Vec& current_rate) {
  current.resize(n);
  current_rate.resize(n);
  for (int i = 0; i < n; ++i) {
    const DriveTrain& d = drives[static_cast<std::size_t>(i)];
    const double q_rate = -theta_rate(i);
    if (d.inductance > 0.0) {
      current(i) = state_current(i);
      current_rate(i) =
          (voltage(i) - d.resistance * state_current(i) - d.back_emf * q_rate) / d.inductance;
    } else {
      current(i) = (voltage(i) - d.back_emf * q_rate) / d.resistance;
      current_rate(i) = 0.0;
    }
  }
}

/// The drives' part of the power ledger (docs/dynamics.md sec. 6.2).
struct DrivePower {
  double electrical{0.0};  ///< sum u i [W]
  /// sum R i^2 + b_m theta'^2 + gear losses + (k_e - k_t) i q': the datasheet k_e and k_t
  /// differ by a few %, and that product leaves the ledger there [W]
  double dissipated{0.0};
};
template <typename Vec>
[[nodiscard]] DrivePower drive_power(std::span<const DriveTrain> drives, int n, const Vec& voltage,
                                     const Vec& current, const Vec& theta_rate,
                                     const Vec& mesh_power, const Vec& mesh_factor,
                                     Vec& gear_loss) {
  DrivePower p;
  gear_loss.resize(n);
  for (int i = 0; i < n; ++i) {
    const DriveTrain& d = drives[static_cast<std::size_t>(i)];
    gear_loss(i) = DriveTrain::gear_loss(mesh_power(i), mesh_factor(i));
    p.electrical += voltage(i) * current(i);
    p.dissipated += d.resistance * current(i) * current(i) +
                    d.motor_damping * theta_rate(i) * theta_rate(i) + gear_loss(i) -
                    (d.back_emf - d.torque_constant) * current(i) * theta_rate(i);
  }
  return p;
}

}  // namespace cdpr::internal
