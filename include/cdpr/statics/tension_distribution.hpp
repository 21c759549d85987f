/// @file
/// Tension distribution for redundant cable robots (issue 11): cable tensions t in
/// [t_min, t_max] with A^T t + w = 0 (cable_geometry.hpp). Never clamps: a wrench no bounded
/// tension set can hold is reported infeasible, with the residual and bound violation of the
/// tensions computed. Allocation-free (fixed-capacity Eigen storage, m <= kMaxCables).
///
/// Both methods start from the same split t = t_p + N lambda: t_p the tensions nearest the middle
/// t_mean = (t_min + t_max) / 2 that hold the wrench (the closed form), N an orthonormal basis of
/// ker A^T (redundancy r = m - rank A^T), from one rank-revealing QR of A. A point mass (dof 3)
/// on three or four cables takes a closed form of the same split where it is feasible at full
/// rank (the seed's models; workspace grids); elsewhere the QR path decides.
#pragma once

#include "cdpr/kinematics/cable_geometry.hpp"

namespace cdpr {

/// Which distribution.
enum class TensionMethod {
  /// Closed-form method (Pott, Bruckmann, Mikelsons 2009, "Closed-form force distribution for
  /// parallel wire robots"): t = t_mean - A^T+ (w + A^T t_mean); infeasible when a component
  /// leaves the bounds (no iteration, no clamp).
  kClosedForm,
  /// Exact: the tensions nearest t_mean in the 2-norm among all that hold the wrench within the
  /// bounds, min |lambda| subject to the bounds on t_p + N lambda, solved exactly by the dual
  /// active-set method of Goldfarb and Idnani (1983); equal to the closed form (0 iterations)
  /// when that is feasible. Infeasible when the method proves no lambda meets the bounds.
  kExact,
};

struct TensionDistribution {
  /// bounds met to 1e-10 max(1 N, |t_min|, |t_max|) and |A^T t + w| <= 1e-9 max(1, |w|)
  bool feasible{false};
  /// [N]; when infeasible the tensions computed (closed form: t_p; exact: the iterate at which
  /// infeasibility was proven), not clipped
  CableVector tensions;
  double wrench_residual{
      0.0};  ///< |A^T t + w| over the `dof` rows [N, N m mixed]; > 0 only when A^T has lost rank
  double bound_violation{0.0};  ///< max over j of how far t_j lies outside [t_min, t_max] [N]
  int iterations{0};            ///< active-set steps (exact method; 0 for the closed form)
};

/// @param[in] structure A^T (6 x m, finite); `dof` rows used: 6 for a rigid body, 3 for a point
///            mass (the force rows only)
/// @param[in] wrench w, external wrench on the carrier incl. gravity (first `dof` entries used;
///            all six must be finite)
/// @param[in] t_min, t_max finite bounds with t_min <= t_max [N]
/// Throws InvalidArgument on bad input (dof not 3 or 6, no cables, non-finite values,
/// t_min > t_max).
[[nodiscard]] TensionDistribution distribute_tensions(const StructureMatrix& structure,
                                                      const Vec6& wrench, double t_min,
                                                      double t_max, TensionMethod method,
                                                      int dof = 6);

}  // namespace cdpr
