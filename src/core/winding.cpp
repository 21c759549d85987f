#include "cdpr/model/winding.hpp"

#include "cdpr/error.hpp"
#include "number_text.hpp"

namespace cdpr {

Winding Winding::constant(double radius) {
  if (!(radius > 0.0)) {
    throw InvalidArgument("a constant drum needs a radius > 0, got " +
                          internal::number_text(radius) + " m");
  }
  Winding w;
  w.reference_radius_ = radius;
  return w;
}

Winding Winding::drum(const WinchGeometry& geometry) {
  Winding w;
  w.drum_.emplace(geometry, CwuForm::kExact);
  // the rope paid out per radian at theta = 0 (the exact form, R_eff = R, models.md sec. 6
  // note 2), so tables linearised with it are exact at the reference
  w.reference_radius_ = w.drum_->effective_radius(0.0);
  if (!(w.reference_radius_ > 0.0)) {
    throw InvalidArgument("the rope paid out per radian at the reference, R = " +
                          internal::number_text(w.reference_radius_) + " m, must be > 0");
  }
  return w;
}

// The drum's relation u = -G(-theta) (G the wound length, models.md sec. 6 note 2), so
// theta = -G^-1(-u).
WindingPoint Winding::drum_at_payout(double payout, double theta_guess,
                                     std::string_view winch) const {
  WindingPoint out;
  const CwuSolution q = drum_->theta_for_rise(-payout, -theta_guess, out.state);
  if (q.status != CwuStatus::kCompleted) {
    const WinchGeometry& g = drum_->geometry();
    throw InvalidArgument(
        "winch '" + std::string(winch) + "': the position needs " + internal::number_text(payout) +
        " m of rope paid out since the reference, beyond what the " + to_string(g.type()) +
        " holds (winding angle range [" + internal::number_text(g.theta_min()) + ", " +
        internal::number_text(g.theta_max()) + "] rad)");
  }
  out.theta = -q.theta;
  out.radius = drum_->effective_radius(out.state);
  return out;
}

std::optional<double> Winding::payout(double theta) const {
  if (!drum_) return reference_radius_ * theta;
  const double q = -theta;
  const WinchGeometry& g = drum_->geometry();
  if (!(q >= g.theta_min() && q <= g.theta_max())) return std::nullopt;
  return -drum_->load_rise(q);
}

double Winding::radius(double theta) const {
  return drum_ ? drum_->effective_radius(-theta) : reference_radius_;
}

double Winding::drum_radius_slope(const WindingPoint& point) const {
  constexpr double kStep = 1e-6;  // [rad]: truncation ~1e-12 R''', rounding ~1e-11 m/rad
  const WinchGeometry& g = drum_->geometry();
  const double q = -point.theta;
  const auto same_phase = [&](double x, WinchState& s) {
    if (!(x >= g.theta_min() && x <= g.theta_max())) return false;
    s = g.evaluate(x, &point.state);  // 1e-6 rad away: the psi solve starts next to its root
    return s.phase == point.state.phase;
  };
  WinchState hi;
  WinchState lo;
  const bool has_hi = same_phase(q + kStep, hi);
  const bool has_lo = same_phase(q - kStep, lo);
  double dq = 0.0;
  if (has_hi && has_lo) {
    dq = (drum_->effective_radius(hi) - drum_->effective_radius(lo)) / (2.0 * kStep);
  } else if (has_hi) {
    dq = (drum_->effective_radius(hi) - point.radius) / kStep;
  } else if (has_lo) {
    dq = (point.radius - drum_->effective_radius(lo)) / kStep;
  }
  return -dq;  // d/dtheta = -d/dq
}

}  // namespace cdpr
