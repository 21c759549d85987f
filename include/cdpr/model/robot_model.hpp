/// @file
/// The robot model: frame, carrier, rope segments, rope runs and winches (docs/model-format.md).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cdpr/cwu/cwu_kinematics.hpp"
#include "cdpr/cwu/winch_geometry.hpp"
#include "cdpr/error.hpp"
#include "cdpr/model/winding.hpp"
#include "cdpr/types.hpp"

namespace cdpr {

/// How winch load torques follow from the force on the carrier.
enum class MomentMapping {
  kExact,        ///< virtual-work power balance, M = (J^T)^-1 W (seed eqs. 7-14).
  kSeedAdapted,  ///< the seed's adapted map O = (J_xD^T)^-1 with Delta and factor 2 (eqs. 15-19).
};

/// The three winch drives of the seed (Figs. 1-3).
enum class DriveType {
  kSingle,        ///< Fig. 1: a drum winding and unwinding one rope run.
  kDifferential,  ///< Fig. 2: winds one run on one side while unwinding another on the other side.
  kDouble,        ///< Fig. 3: winds two runs at once, in the same sense.
};

/// The d x s x v parallelepiped workspace. Frame origin at top corner k, x along d, y along s,
/// z up; the box spans [0, d] x [0, s] x [-v, 0] (models.md sec. 1).
struct Box {
  double d{0.0};  ///< length along x [m]
  double s{0.0};  ///< width along y [m]
  double v{0.0};  ///< height, downwards from the anchor plane [m]
};

/// A fixed hanging point (pulley exit) of the frame.
struct Anchor {
  std::string name;
  Vec3 p_W{Vec3::Zero()};  ///< position in the world frame [m]
};

/// A straight rope piece from an anchor to a point of the carrier.
struct Segment {
  std::string name;
  int anchor{0};            ///< index into RobotModel::anchors
  Vec3 p_AC{Vec3::Zero()};  ///< attachment point relative to carrier point A [m]
};

/// A continuous piece of rope with one tension: it runs from a drum (or a fixed end) over one or
/// more segments to another drum or fixed end. A segment listed twice is a doubled rope.
struct RopeRun {
  std::string name;
  std::vector<int> segments;  ///< indices into RobotModel::segments, repeats allowed
};

/// One rope run a winch acts on. sign = +1: a positive winch angle pays this run out.
struct RunDrive {
  int run{0};
  int sign{1};
};

/// DC motor data (used by the dynamics; declared here so model files can carry it).
struct Motor {
  std::string name;
  double armature_resistance{0.0};  ///< R_a [ohm]
  double armature_inductance{0.0};  ///< L_a [H], 0 = neglected
  double torque_constant{0.0};      ///< C_M [N m / A]
  double back_emf_constant{0.0};    ///< C_E [V s / rad]
  double rotor_inertia{0.0};        ///< J_r [kg m^2]
  double viscous_friction{0.0};     ///< B [N m s / rad]
  double voltage_max{0.0};          ///< supply (nominal) voltage, the limit of u [V]
  double current_max{0.0};          ///< amplifier current limit [A], 0 = unlimited
  std::string source;               ///< where the figures come from (datasheet, placeholder, ...)

  // Ratings and limits (docs/model-format.md sec. 5). Absent: the source gives none; a limit is
  // never 0 for "none". Checked by every simulation run (torque/current/speed/thermal events).
  std::optional<double> current_nominal;  ///< max. continuous (nominal) current [A]
  std::optional<double> torque_nominal;   ///< max. continuous (nominal) torque [N m]
  std::optional<double> current_peak;     ///< peak current: stall current at U_n, or max. [A]
  std::optional<double> torque_peak;      ///< peak torque: stall torque at U_n, or max. [N m]
  std::optional<double> speed_max;        ///< max. permissible shaft speed [rad/s]

  // Further datasheet figures (catalogue entries); not used by the dynamics yet.
  std::optional<double> no_load_speed;               ///< at U_n [rad/s]
  std::optional<double> no_load_current;             ///< at U_n [A]
  std::optional<double> nominal_speed;               ///< at the nominal torque and U_n [rad/s]
  std::optional<double> friction_torque;             ///< Coulomb estimate C_M I_0 (derived) [N m]
  std::optional<double> thermal_resistance_winding;  ///< winding-housing R_th1 [K/W]
  std::optional<double> thermal_resistance_housing;  ///< housing-ambient R_th2 [K/W]
  std::optional<double> thermal_time_constant_winding;  ///< [s]
  std::optional<double> thermal_time_constant_motor;    ///< [s]
  std::optional<double> winding_temperature_max;        ///< [degC]
  std::optional<double> mass;                           ///< [kg]
};

/// Gearbox between motor and drum.
struct Gearbox {
  std::string name;
  double ratio{1.0};       ///< motor angle / drum angle [-]
  double inertia{0.0};     ///< at the input (motor) side [kg m^2]
  double efficiency{1.0};  ///< (0, 1]
  std::string source;

  /// The gearbox's own ratio when `ratio` also holds a belt stage after it (a scenario's
  /// gear_ratio); absent: `ratio` is the gearbox alone. Output torques and input speeds of the
  /// gearbox follow from it.
  std::optional<double> stage_ratio;
  // Ratings and limits at the output (torques) and input (speeds); absent: not given.
  std::optional<double> torque_rated;          ///< rated (max. continuous) output torque [N m]
  std::optional<double> torque_repeated_peak;  ///< repeated-peak (max. intermittent) [N m]
  std::optional<double> torque_momentary;      ///< momentary (emergency-stop) [N m]
  std::optional<double> input_speed_max;       ///< max. (intermittent) input speed [rad/s]
  std::optional<double> input_speed_rated;     ///< max. continuous / nominal input speed [rad/s]
  std::optional<double> mass;                  ///< [kg]
};

/// A winch: a drum driven by one motor, of constant radius or with a CWU winding geometry.
struct Winch {
  std::string name;
  DriveType drive{DriveType::kSingle};
  /// Constant drum winding radius R_i [m]. With a `drum` it is not read (0): the winding law's
  /// reference radius R_eff(0) is RobotModel::radii() (docs/model-format.md, `winches[i].drum`).
  double radius{0.0};
  /// Variable-radius winding (seed sec. 3, models.md sec. 6): the rope paid out is the wound
  /// length L_w (the exact CWU form), theta = 0 at the reference pose is the geometry's initial
  /// state. Empty: a constant drum of `radius`.
  std::optional<WinchGeometry> drum;
  double drum_inertia{0.0};    ///< [kg m^2]
  std::vector<RunDrive> runs;  ///< one run (single) or two (differential, double)
  std::optional<Motor> motor;  ///< optional until the dynamics use it
  std::optional<Gearbox> gearbox;
};

/// Parameters of the seed's adapted virtual work (eqs. 15-19).
struct SeedAdaptation {
  double delta{0.5};                ///< Delta: factor on every direction holding two ropes
  double double_drive_factor{2.0};  ///< factor on the row of a winch winding two ropes at once
};

/// Default rated load of a rope run (ModelSpec::max_tension): the minimum breaking force of a
/// 6 mm 6x7 fibre-core steel wire rope of grade 1770, 21.2 kN (API Spec 9A, Table C.1), over the
/// safety factor 5 of general lifting ropes. The seed does not name its rope
/// (docs/model-format.md, `max_tension`).
inline constexpr double kDefaultRopeBreakingForce = 21.2e3;  ///< [N]
inline constexpr double kDefaultRopeSafetyFactor = 5.0;      ///< [-]
inline constexpr double kDefaultMaxTension =
    kDefaultRopeBreakingForce / kDefaultRopeSafetyFactor;  ///< 4240 N

/// What a user writes: the plain description of a robot, before validation.
struct ModelSpec {
  std::string name;
  std::string description;
  Box box;
  std::vector<Anchor> anchors;  ///< empty: the four top corners k, h, m, n of the box
  double carrier_mass{0.0};     ///< [kg]
  /// Centre of mass c in the carrier frame, relative to A [m]; zero for a point mass.
  Vec3 center_of_mass{Vec3::Zero()};
  /// Inertia tensor about the centre of mass, in the carrier frame [kg m^2]. Present: the carrier
  /// is a rigid body with 6 DOF (segment offsets p_AC are attachment points in the carrier frame);
  /// absent: a point mass at A with 3 DOF (docs/model-format.md, `carrier`).
  std::optional<Mat3> inertia;
  std::vector<Segment> segments;
  std::vector<RopeRun> runs;
  std::vector<Winch> winches;
  Vec3 reference_position{Vec3::Zero()};  ///< carrier position where all winch angles are 0 [m]
  /// Orientation of a rigid carrier at the reference pose: roll-pitch-yaw about the fixed world
  /// axes, R = Rz(rz) Ry(ry) Rx(rx) [rad]; zero for a point mass.
  Vec3 reference_orientation{Vec3::Zero()};
  MomentMapping mapping{MomentMapping::kExact};
  SeedAdaptation seed;
  double min_tension{0.0};  ///< a run below this tension counts as slack [N]
  /// Rated load of every rope run: a reference needing more is refused, a run exceeding it is a
  /// tension_limit event [N]; >= min_tension.
  double max_tension{kDefaultMaxTension};
  /// Tension of each internal loop [N] (RobotModel::loop_basis()); empty: the loop tensions that
  /// maximise the least run tension of the carrier held at the reference position.
  std::vector<double> pretension;
  double gravity{9.81};  ///< [m/s^2], acting along -z

  /// True if the carrier is a rigid body (an inertia is given): 6 DOF.
  [[nodiscard]] bool is_rigid_body() const noexcept { return inertia.has_value(); }
};

/// The four top corners of a box, named as in models.md sec. 1: k=(0,0,0), h=(d,0,0),
/// m=(d,s,0), n=(0,s,0).
[[nodiscard]] std::vector<Anchor> box_corner_anchors(const Box& box);

/// Every problem with a spec, each with the key path of its field (empty: the spec is valid).
[[nodiscard]] std::vector<ValidationIssue> validate(const ModelSpec& spec);

/// A validated, immutable model with the tables the kinematics need precomputed.
///
/// Kinematics (models.md sec. 1, the KinCPR general form): run r has length
/// L_r(p) = sum_j B_rj l_j(p); winches change it by sum_i S_ri R_i theta_i. Hence
/// R_i theta_i = sum_j c_ij (l_j(p) - l_j(p_ref)) with C = S^+ B, and J_i = (1/R_i) sum_j c_ij grad
/// l_j. Segments with the same anchor and attachment are one geometric line; the tables work on
/// lines.
class RobotModel {
 public:
  /// Validates the spec and builds the tables. Throws ModelError listing every issue; a spec the
  /// 3-DOF point-mass core cannot take (unsupported_reason()) is refused with that one issue.
  explicit RobotModel(ModelSpec spec);

  /// Why the 3-DOF point-mass core (kinematics, statics, simulate) cannot take a spec: a rigid-body
  /// carrier, or a winch count other than 3. Empty when it can. Such a model is still a valid
  /// CableRobot (cable_robot.hpp) when its general checks pass.
  [[nodiscard]] static std::optional<ValidationIssue> unsupported_reason(const ModelSpec& spec);

  [[nodiscard]] const ModelSpec& spec() const noexcept { return spec_; }
  [[nodiscard]] const std::string& name() const noexcept { return spec_.name; }
  [[nodiscard]] const Box& box() const noexcept { return spec_.box; }
  [[nodiscard]] const std::vector<Anchor>& anchors() const noexcept { return spec_.anchors; }
  [[nodiscard]] double mass() const noexcept { return spec_.carrier_mass; }
  [[nodiscard]] double gravity() const noexcept { return spec_.gravity; }
  [[nodiscard]] int num_segments() const noexcept {
    return static_cast<int>(spec_.segments.size());
  }
  [[nodiscard]] int num_runs() const noexcept { return static_cast<int>(spec_.runs.size()); }
  [[nodiscard]] int num_lines() const noexcept { return num_lines_; }
  [[nodiscard]] const Vec3& reference_position() const noexcept { return spec_.reference_position; }
  /// The reference radius R_eff,i(0) of each winch's winding law (R_i for a constant drum), the
  /// radius the tables below are linearised with [m].
  [[nodiscard]] Vec3 radii() const noexcept { return radii_; }
  /// The winding law of winch i (winding.hpp): the kinematics pay the tables' rope u_i =
  /// R_ref,i theta_lin,i out through it (docs/dynamics.md sec. 11).
  [[nodiscard]] const Winding& winding(int i) const noexcept {
    return windings_[static_cast<std::size_t>(i)];
  }
  /// How many winches wind on a CWU drum (a finite rope: the kinematics refuse a pose that
  /// needs more than it holds).
  [[nodiscard]] int drum_count() const noexcept {
    int n = 0;
    for (const Winding& w : windings_) n += w.is_constant() ? 0 : 1;
    return n;
  }
  /// Lowest anchor height: the carrier must stay strictly below it [m].
  [[nodiscard]] double anchor_plane_z() const noexcept { return anchor_plane_z_; }

  // Tables (see class comment). Lines are indexed 0..num_lines()-1.
  /// Anchor minus attachment of each line: segment vector = line_offset - p [m] (3 x lines).
  [[nodiscard]] const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxSegments>& line_points()
      const noexcept {
    return line_points_;
  }
  /// A_il = c_il / R_ref,i [1/m]: theta_lin = A (l(p) - l(p_ref)) = u / R_ref with u the rope
  /// each winch has paid out since p_ref, and J_lin = A grad l (3 x lines); the winding law maps
  /// u to the angle.
  [[nodiscard]] const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxSegments>& angle_map()
      const noexcept {
    return angle_map_;
  }
  /// The seed's adapted coefficients f_i Delta_l A_il, giving J_xDelta (eq. 18).
  [[nodiscard]] const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxSegments>& seed_angle_map()
      const noexcept {
    return seed_angle_map_;
  }
  /// A l(p_ref) [rad], subtracted so the reference pose has zero angles.
  [[nodiscard]] const Vec3& angle_offset() const noexcept { return angle_offset_; }
  /// Line of each segment.
  [[nodiscard]] int line_of_segment(int segment) const {
    return segment_line_.at(static_cast<std::size_t>(segment));
  }
  /// Tension distribution T = tension_map * M: the minimum-norm run tensions that produce the
  /// winch torques M (runs x 3) [1/m].
  [[nodiscard]] const Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kMaxRuns, 3>& tension_map()
      const noexcept {
    return tension_map_;
  }
  /// Internal rope loops: a basis N of ker S^T (runs x loops). T_mn + N alpha gives the same
  /// winch torques and the same force on the carrier for every alpha, so with rigid ropes the
  /// loop tensions alpha are set by the rig (its pretension), not by the dynamics. Each column
  /// is 1 at its loop's pivot run (the first run it holds) and 0 at the other loops' pivots.
  [[nodiscard]] const LoopMatrix& loop_basis() const noexcept { return loop_basis_; }
  [[nodiscard]] int num_loops() const noexcept { return static_cast<int>(loop_basis_.cols()); }
  /// The loop tensions alpha of the rig [N]: the model's `pretension`, or its default.
  [[nodiscard]] const LoopVector& pretension() const noexcept { return pretension_; }
  /// N alpha: what the loop tensions add to every run [N] (empty without loops).
  [[nodiscard]] const RunVector& loop_tensions() const noexcept { return loop_tensions_; }
  /// Run-line incidence B with multiplicity (runs x lines): line force = B^T T [N].
  [[nodiscard]] const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxRuns,
                                    kMaxSegments>&
  run_lines() const noexcept {
    return run_lines_;
  }
  /// Name of a geometric line: the name of its first segment.
  [[nodiscard]] const std::string& line_name(int line) const {
    return spec_.segments
        .at(static_cast<std::size_t>(line_first_segment_.at(static_cast<std::size_t>(line))))
        .name;
  }
  /// Number of ropes in the direction of each anchor (counting doubled ropes twice).
  [[nodiscard]] const std::vector<int>& ropes_per_anchor() const noexcept {
    return ropes_per_anchor_;
  }

 private:
  void resolve_pretension();

  ModelSpec spec_;
  int num_lines_{0};
  Vec3 radii_{Vec3::Zero()};
  double anchor_plane_z_{0.0};
  Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxSegments> line_points_;
  Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxSegments> angle_map_;
  Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxSegments> seed_angle_map_;
  Vec3 angle_offset_{Vec3::Zero()};
  std::vector<int> segment_line_;
  Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kMaxRuns, 3> tension_map_;
  std::vector<int> ropes_per_anchor_;
  LoopMatrix loop_basis_;
  LoopVector pretension_;
  RunVector loop_tensions_;  // loop_basis_ * pretension_, added to the runs at every evaluation
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxRuns, kMaxSegments> run_lines_;
  std::vector<int> line_first_segment_;
  std::array<Winding, kNumWinches> windings_;
};

[[nodiscard]] const char* to_string(MomentMapping mapping) noexcept;
[[nodiscard]] const char* to_string(DriveType drive) noexcept;
[[nodiscard]] std::optional<MomentMapping> moment_mapping_from_string(
    std::string_view text) noexcept;
[[nodiscard]] std::optional<DriveType> drive_type_from_string(std::string_view text) noexcept;

}  // namespace cdpr
