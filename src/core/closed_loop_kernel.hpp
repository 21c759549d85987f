/// @file
/// The one closed-loop kernel (issue 11): the time grid of control ticks, integration steps
/// and recorded samples, RK4 or adaptive Dormand-Prince integration, the zero-order hold of
/// the controller between ticks, the interrupt poll, the blow-up test and the stop on a state
/// the plant refuses. Every run of cdprsim goes through it: the 3-DOF CPR loop (simulator.cpp),
/// the single-winch CWU loop (cwu/cwu_dynamics.cpp) and the general cable robot.
///
/// What a run computes lives in its Loop: the plant's right-hand side, the controller and
/// amplifier, the checks of every step point and the samples. The Loop provides
///
///   using State = std::array<double, N>;
///   void rhs(const State& x, State& dxdt, double t);       // the controller held or continuous
///   void control_tick(double t, const State& x, bool last); // ZOH: hold u over [t, t + tick)
///   void step_start(double t, const State& x);  // after the first RK4 stage, which evaluated x
///   bool step_end(double t, double h, const State& before, const State& x); // false: stop
///   void accepted(const State& x, double t);    // an accepted Dormand-Prince step
///   void sample(double t, const State& x);      // a recorded instant
///   void stopped(KernelStop why, double t, const State& x);  // interrupt or blow-up at t
///   bool refuses(const InvalidArgument& e);     // true: a plant's out-of-range stop, not a bug
///
/// control_tick is called only for sampled control (period > 0); with continuous control the
/// loop evaluates its controller inside rhs. Allocation-free after construction.
#pragma once

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>

#include <boost/numeric/odeint.hpp>

#include "cdpr/error.hpp"
#include "cdpr/sim/simulator.hpp"

namespace cdpr::internal {

/// Why a run stopped before its duration.
enum class KernelStop {
  kNone,         ///< ran to the end
  kInterrupted,  ///< the stop flag was set (SIGINT/SIGTERM)
  kBlowUp,       ///< a state not finite or beyond the blow-up limit at the end of a tick
  kRefused,      ///< the loop refused a state (step_end false, or refuses() an exception)
};

/// The run's time grid.
struct KernelGrid {
  double t0{0.0};
  double duration{0.0};        ///< [s] from t0
  double control_period{0.0};  ///< [s]; 0: continuous control (ticks are the output period)
  double output_period{1e-3};  ///< [s]; a whole multiple of a positive control period
  IntegratorSettings integrator;
  double blow_up_limit{1e6};  ///< |x_k| beyond it is a blow-up
};

struct KernelOutcome {
  KernelStop stop{KernelStop::kNone};
  double stop_time{0.0};   ///< [s] the instant the last state belongs to, when stopped
  std::string reason;      ///< the refusal's message (kRefused by an exception)
  long steps{0};           ///< integration steps taken
  bool last_finite{true};  ///< false after a blow-up: the state was reset to the tick's start
};

template <typename State>
bool finite_and_bounded(const State& x, double limit) {
  for (double v : x) {
    if (!std::isfinite(v) || std::abs(v) > limit) return false;
  }
  return true;
}

/// The newest recorded sample, held back until the next arrives: a stop at its very instant (an
/// interrupt or a blow-up found at the start of a tick) adds its event bits to it instead of
/// writing a second row with the same time. `release` receives each sample once, in order.
template <typename Sample>
class HeldSample {
 public:
  template <typename Release>
  void push(const Sample& s, Release&& release) {
    if (holding_ && s.t <= held_.t) {
      held_.events |= s.events;  // the same instant again: keep the first row, add its flags
      return;
    }
    flush(release);
    held_ = s;
    holding_ = true;
  }
  /// Adds event bits to the sample held back (none held: nothing).
  void add_events(unsigned bits) {
    if (holding_) held_.events |= bits;
  }
  template <typename Release>
  void flush(Release&& release) {
    if (!holding_) return;
    holding_ = false;
    release(held_);
  }

 private:
  Sample held_{};
  bool holding_{false};
};

/// Runs `loop` from state x over the grid; x ends as the last state the run reached (on a
/// blow-up: the start of the tick that blew up).
template <typename Loop>
KernelOutcome run_closed_loop(Loop& loop, typename Loop::State& x, const KernelGrid& grid,
                              const std::atomic<bool>* stop) {
  using State = typename Loop::State;
  namespace odeint = boost::numeric::odeint;
  KernelOutcome outcome;
  const bool continuous = grid.control_period == 0.0;
  const double tick = continuous ? grid.output_period : grid.control_period;
  const long ticks = static_cast<long>(std::ceil(grid.duration / tick - 1e-9));
  const long stride = continuous ? 1 : std::lround(grid.output_period / grid.control_period);
  const double t0 = grid.t0;

  auto dopri = odeint::make_controlled(grid.integrator.abs_tol, grid.integrator.rel_tol,
                                       odeint::runge_kutta_dopri5<State>());
  auto system = [&loop](const State& s, State& dxdt, double t) { loop.rhs(s, dxdt, t); };
  auto observer = [&loop](const State& s, double t) { loop.accepted(s, t); };

  // One RK4 step; false when the loop refuses the state it reached.
  State k1, k2, k3, k4, tmp;
  const auto rk4_step = [&](double t, double h) {
    const State xa = x;
    loop.rhs(x, k1, t);
    loop.step_start(t, x);
    for (std::size_t j = 0; j < x.size(); ++j) tmp[j] = x[j] + 0.5 * h * k1[j];
    loop.rhs(tmp, k2, t + 0.5 * h);
    for (std::size_t j = 0; j < x.size(); ++j) tmp[j] = x[j] + 0.5 * h * k2[j];
    loop.rhs(tmp, k3, t + 0.5 * h);
    for (std::size_t j = 0; j < x.size(); ++j) tmp[j] = x[j] + h * k3[j];
    loop.rhs(tmp, k4, t + h);
    for (std::size_t j = 0; j < x.size(); ++j) {
      x[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
    }
    ++outcome.steps;
    return loop.step_end(t, h, xa, x);
  };

  if (!continuous) loop.control_tick(t0, x, ticks == 0);
  loop.sample(t0, x);
  for (long k = 0; k < ticks; ++k) {
    const double ta = t0 + static_cast<double>(k) * tick;
    const double tb = t0 + std::min(static_cast<double>(k + 1) * tick, grid.duration);
    const State before = x;
    if (stop != nullptr && stop->load(std::memory_order_relaxed)) {
      outcome.stop = KernelStop::kInterrupted;
      outcome.stop_time = ta;
      loop.stopped(KernelStop::kInterrupted, ta, x);
      break;
    }
    bool integrated = false;  // the tick's integration is done (the rest evaluates at tb)
    try {
      if (grid.integrator.kind == IntegratorKind::kRk4) {
        const long sub =
            std::max(1L, static_cast<long>(std::ceil((tb - ta) / grid.integrator.step - 1e-9)));
        const double h = (tb - ta) / static_cast<double>(sub);
        for (long j = 0; j < sub; ++j) {
          if (!rk4_step(ta + static_cast<double>(j) * h, h)) {
            outcome.stop = KernelStop::kRefused;
            outcome.stop_time = ta + static_cast<double>(j + 1) * h;
            return outcome;
          }
        }
      } else {
        // the observer sees every accepted step: every check is made there
        outcome.steps += static_cast<long>(odeint::integrate_adaptive(
            dopri, system, x, ta, tb, std::min(grid.integrator.step, tb - ta), observer));
      }
      if (!finite_and_bounded(x, grid.blow_up_limit)) {
        outcome.stop = KernelStop::kBlowUp;
        outcome.stop_time = ta;
        outcome.last_finite = false;
        x = before;
        loop.stopped(KernelStop::kBlowUp, ta, x);
        break;
      }
      integrated = true;
      // The controller's output at tb holds over the next tick. It is the voltage of the step
      // point tb, of the sample there and of the next step's start alike, so what is seen at tb
      // does not depend on whether tb is recorded.
      if (!continuous) loop.control_tick(tb, x, k + 1 == ticks);
      if ((k + 1) % stride == 0 || k + 1 == ticks) loop.sample(tb, x);
    } catch (const InvalidArgument& e) {
      if (!loop.refuses(e)) throw;
      outcome.stop = KernelStop::kRefused;
      outcome.stop_time = integrated ? tb : ta;
      outcome.reason = e.what();
      if (!integrated) x = before;
      break;
    }
  }
  return outcome;
}

}  // namespace cdpr::internal
