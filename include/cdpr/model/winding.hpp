/// @file
/// The winding law of a winch: how its pay-out angle theta turns into rope, in metres. A winch is
/// a drive train (drive_train.hpp) plus one of these; a constant drum is the kind u = R theta,
/// a CWU drum (models.md sec. 6, docs/dynamics.md sec. 11) the kind u = -G(-theta) with G the
/// exact-form wound length (the rope drawn past the pulley per radian is the moment arm R_eff).
///
/// theta is the pay-out angle (rope leaves the drum for theta > 0, theta = -q with q the
/// winding angle of the CWU files); u the rope paid out since theta = 0 [m]; du/dtheta = R_eff.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "cdpr/cwu/cwu_kinematics.hpp"
#include "cdpr/cwu/winch_geometry.hpp"

namespace cdpr {

/// Where a winding is at one pay-out.
struct WindingPoint {
  double theta{0.0};   ///< pay-out angle [rad]
  double radius{0.0};  ///< R_eff = du/dtheta [m]
  WinchState state;    ///< the drum's geometry state at q = -theta (unused for a constant drum)
};

class Winding {
 public:
  /// Unset (radius 0) until assigned one of the kinds below.
  Winding() = default;
  /// A constant drum of radius R > 0 [m].
  [[nodiscard]] static Winding constant(double radius);
  /// A CWU drum in the exact form. Throws InvalidArgument when R_eff(0) is not > 0.
  [[nodiscard]] static Winding drum(const WinchGeometry& geometry);

  [[nodiscard]] bool is_constant() const noexcept { return !drum_.has_value(); }
  /// R_eff at theta = 0, the radius the routing's tables are linearised with [m].
  [[nodiscard]] double reference_radius() const noexcept { return reference_radius_; }
  /// The drum's kinematics, or nullptr for a constant drum.
  [[nodiscard]] const CwuKinematics* drum_kinematics() const noexcept {
    return drum_ ? &*drum_ : nullptr;
  }

  /// The pay-out angle that pays out u metres [m], with R_eff there. theta_guess starts a drum's
  /// Newton solve. Throws InvalidArgument naming `winch` when the drum would have to wind beyond
  /// its range (empty or full).
  [[nodiscard]] WindingPoint at_payout(double payout, double theta_guess,
                                       std::string_view winch) const {
    if (drum_) return drum_at_payout(payout, theta_guess, winch);
    WindingPoint out;
    out.theta = payout / reference_radius_;
    out.radius = reference_radius_;
    return out;
  }
  /// u(theta) [m]; nothing when theta is beyond a drum's range.
  [[nodiscard]] std::optional<double> payout(double theta) const;
  /// R_eff(theta) [m].
  [[nodiscard]] double radius(double theta) const;
  /// dR_eff/dtheta at a point [m/rad]: 0 for a constant drum; for a drum central differences of
  /// the closed-form R_eff, one-sided where theta +- h lies in another phase (R jumps or kinks at
  /// sector and layer changes), so the slope is that of the phase the drum is in.
  [[nodiscard]] double radius_slope(const WindingPoint& point) const {
    return drum_ ? drum_radius_slope(point) : 0.0;
  }

 private:
  [[nodiscard]] WindingPoint drum_at_payout(double payout, double theta_guess,
                                            std::string_view winch) const;
  [[nodiscard]] double drum_radius_slope(const WindingPoint& point) const;

  double reference_radius_{0.0};
  std::optional<CwuKinematics> drum_;
};

}  // namespace cdpr
