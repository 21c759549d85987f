#include "winch_coupling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/LU>

namespace cdpr::internal {
namespace {

template <int N>
using WinchMat = Eigen::Matrix<double, N, N, 0, kWinchCapacity<N>, kWinchCapacity<N>>;

bool is_passive(const DriveTrain& d) { return d.gear_model == GearEfficiencyModel::kPassive; }

template <int N>
struct Terms {
  WinchVec<N> a, c, im, id;
};

// The plant at mesh factors e: nu', s = J nu', q = a + I_m s and P = -e theta' q.
// A 3 x 3 mass matrix is inverted in closed form (Eigen's cofactors: half the cost of a
// Cholesky solve at this size, and the Newton's W reuses it); a 6 x 6 one is factorised.
template <int Dof, int N>
struct Evaluation {
  Eigen::LLT<Eigen::Matrix<double, Dof, Dof>> llt;
  Eigen::Matrix<double, Dof, Dof> inverse;
  WinchVec<N> s, q;

  template <typename Rhs>
  [[nodiscard]] auto solve(const Rhs& rhs) const {
    if constexpr (Dof == 3) {
      return (inverse * rhs).eval();
    } else {
      return llt.solve(rhs).eval();
    }
  }
};

template <int Dof, int N>
void evaluate(const WinchSpace<Dof, N>& ws, const Terms<N>& t, const WinchVec<N>& e,
              Evaluation<Dof, N>& ev, WinchSolution<Dof, N>& out) {
  const WinchVec<N> inertia = e.cwiseProduct(t.im) + t.id;
  const Eigen::Matrix<double, Dof, Dof> mass =
      ws.mass + ws.jacobian.transpose() * inertia.asDiagonal() * ws.jacobian;
  const Eigen::Matrix<double, Dof, 1> rhs =
      ws.wrench - ws.jacobian.transpose() * (e.cwiseProduct(t.a) + t.c);
  if constexpr (Dof == 3) {
    ev.inverse = mass.inverse();
  } else {
    ev.llt.compute(mass);
  }
  out.acceleration = ev.solve(rhs);
  ev.s = ws.jacobian * out.acceleration;
  ev.q = t.a + t.im.cwiseProduct(ev.s);
  out.mesh_power = -e.cwiseProduct(ws.theta_rate).cwiseProduct(ev.q);
}

}  // namespace

// ln(eta) of drive slot k, remembered for the last eta seen there: the same drives come back on
// every call of a run, and the logarithms were a tenth of a seed-model mesh solve.
double log_efficiency(double efficiency, int k) {
  thread_local std::array<double, kMaxWinches> last_eta{};
  thread_local std::array<double, kMaxWinches> last_log{};
  const auto uk = static_cast<std::size_t>(k);
  if (efficiency != last_eta[uk]) {
    last_eta[uk] = efficiency;
    last_log[uk] = std::log(efficiency);
  }
  return last_log[uk];
}

template <int Dof, int N>
void solve_winch_space(std::span<const DriveTrain> drives, const WinchSpace<Dof, N>& ws,
                       const WinchVec<N>* mesh_start, WinchSolution<Dof, N>& out,
                       const WinchVec<N>* mesh_fixed) {
  const int n = ws.n;
  Terms<N> t;
  t.a.resize(n);
  t.c.resize(n);
  t.im.resize(n);
  t.id.resize(n);
  WinchVec<N> e(n), log_eta(n);
  bool passive = false;
  for (int k = 0; k < n; ++k) {
    const DriveTrain& d = drives[static_cast<std::size_t>(k)];
    t.a(k) = d.torque_constant * ws.current(k) + d.motor_damping * ws.theta_rate(k) +
             d.motor_inertia * ws.bias(k);
    t.c(k) = d.drum_inertia * ws.bias(k);
    t.im(k) = d.motor_inertia;
    t.id(k) = d.drum_inertia;
    if (mesh_fixed != nullptr) {
      e(k) = (*mesh_fixed)(k);
      continue;
    }
    const bool p = is_passive(d);
    passive = passive || p;
    e(k) = p && mesh_start != nullptr
               ? std::clamp((*mesh_start)(k), d.efficiency, 1.0 / d.efficiency)
               : d.mesh_factor(0.0);
    log_eta(k) = p ? log_efficiency(d.efficiency, k) : 0.0;
  }
  Evaluation<Dof, N> ev;
  evaluate(ws, t, e, ev, out);
  int evaluations = 1;
  if (passive) {
    constexpr int kMaxPasses = 60;
    double last_residual = std::numeric_limits<double>::infinity();
    WinchVec<N> last_e = e;
    WinchVec<N> r(n), slope(n);
    for (int pass = 1; pass < kMaxPasses; ++pass) {
      double residual = 0.0;
      for (int k = 0; k < n; ++k) {
        const DriveTrain& d = drives[static_cast<std::size_t>(k)];
        const DriveTrain::FactorAndSlope fs =
            d.mesh_factor_and_slope(out.mesh_power(k), log_eta(k));
        r(k) = fs.value - e(k);
        slope(k) = fs.slope;
        residual = std::max(residual, std::abs(r(k)));
      }
      if (residual < 1e-14) break;
      if (!(residual < last_residual)) {
        // the Newton step overshot: the plain pass from the last point, which contracts
        e = last_e;
        evaluate(ws, t, e, ev, out);
        for (int k = 0; k < n; ++k) {
          const DriveTrain& d = drives[static_cast<std::size_t>(k)];
          if (is_passive(d)) e(k) = d.mesh_factor(out.mesh_power(k), log_eta(k));
        }
        evaluate(ws, t, e, ev, out);
        evaluations += 2;
        last_residual = std::numeric_limits<double>::infinity();
        continue;
      }
      last_residual = residual;
      last_e = e;
      WinchVec<N> step = r;
      if (slope.cwiseAbs().maxCoeff() > 0.0) {
        const auto minv_jt = ev.solve(ws.jacobian.transpose());
        const WinchMat<N> W = ws.jacobian * minv_jt;
        WinchMat<N> newton = WinchMat<N>::Identity(n, n);
        for (int k = 0; k < n; ++k) {
          for (int j = 0; j < n; ++j) {
            const double dp =
                -ws.theta_rate(k) * ((k == j ? ev.q(k) : 0.0) - e(k) * t.im(k) * W(k, j) * ev.q(j));
            newton(k, j) -= slope(k) * dp;
          }
        }
        // 1 minus the slope of a contraction: regular; 3 x 3 in closed form (the seed models)
        if constexpr (N == 3) {
          step = newton.inverse() * r;
        } else {
          step = newton.partialPivLu().solve(r);
        }
      }
      for (int k = 0; k < n; ++k) {
        const DriveTrain& d = drives[static_cast<std::size_t>(k)];
        // the root lies in [eta, 1/eta]
        if (is_passive(d)) e(k) = std::clamp(e(k) + step(k), d.efficiency, 1.0 / d.efficiency);
      }
      evaluate(ws, t, e, ev, out);
      ++evaluations;
    }
  }
  out.torques = e.cwiseProduct(t.a) + t.c + (e.cwiseProduct(t.im) + t.id).cwiseProduct(ev.s);
  out.mesh_factor = e;
  out.evaluations = evaluations;
}

template void solve_winch_space<3>(std::span<const DriveTrain>, const WinchSpace<3>&,
                                   const WinchVec<Eigen::Dynamic>*, WinchSolution<3>&,
                                   const WinchVec<Eigen::Dynamic>*);
template void solve_winch_space<6>(std::span<const DriveTrain>, const WinchSpace<6>&,
                                   const WinchVec<Eigen::Dynamic>*, WinchSolution<6>&,
                                   const WinchVec<Eigen::Dynamic>*);
template void solve_winch_space<3, 3>(std::span<const DriveTrain>, const WinchSpace<3, 3>&,
                                      const WinchVec<3>*, WinchSolution<3, 3>&, const WinchVec<3>*);

}  // namespace cdpr::internal
