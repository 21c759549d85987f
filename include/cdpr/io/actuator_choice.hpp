/// @file
/// CPR-ACM (issue 12, docs/choose.md): actuator choice for a cable robot task. A task names the
/// model, the payload range, the required workspace, the carrier's v_max and a_max, the
/// disturbance and the supply voltage; the candidates are motor x gearhead x drum radius from
/// the catalogue (only combinations it lists as compatible, plus direct drive). Each candidate is
/// judged by a pure function: the feasible-workspace fraction of the required volume (the
/// workspace grid's actuator criterion), a closed-loop run of a duty trajectory on simulate()
/// (peak and RMS motor torque, peak current and voltage, limit events), the winding temperature
/// rise from the catalogue's thermal data, mass and price. Candidates are enumerated in a
/// deterministic order, so a run can be sharded by index and results are identical for any
/// thread count.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cdpr/io/catalogue.hpp"
#include "cdpr/io/run_estimate.hpp"
#include "cdpr/io/scenario.hpp"
#include "cdpr/model/robot_model.hpp"
#include "cdpr/sim/simulator.hpp"
#include "cdpr/statics/wrench_workspace.hpp"

namespace cdpr::io {

inline constexpr int kChooseTaskSchemaVersion = 1;

/// A drum of the task: the same on every winch.
struct DrumOption {
  double radius{0.0};   ///< winding radius [m]
  double inertia{0.0};  ///< drum and what turns with it after the gearbox [kg m^2]
};

/// The closed loop every candidate runs: the seed's PD law (eq. 22) with gains placed per
/// candidate so that each drive, carrying the carrier's mass on its drum, has the same natural
/// frequency and damping (docs/choose.md sec. 3). A fair comparison needs the same closed-loop
/// specification, not the same gains: V/rad means different things on different drives.
struct ControlDesign {
  double bandwidth{5.0};  ///< natural frequency f_n [Hz]
  double damping{0.7};    ///< zeta [-]
  double period{1e-3};    ///< control period [s]
  double step{5e-4};      ///< RK4 step [s]
};

/// The task (a TASK.yaml, docs/choose.md sec. 2), resolved.
struct ChooseTask {
  std::string name;
  std::string description;
  std::string file;  ///< where it was read from ("builtin:NAME" for the shipped ones)
  std::string text;  ///< the file's text
  std::string model_text;
  ModelSpec model;  ///< frame and routing (its carrier mass is replaced)
  /// Not a 3-winch point mass (a rigid body, or another winch count): judged on the general
  /// plant (CableRobot, make_cable_plant) with computed-torque control; else on the 3-DOF core.
  bool general{false};
  double payload_min{0.0};  ///< suspended mass, carrier + payload, lightest [kg]
  double payload_max{0.0};  ///< heaviest [kg]
  /// The required workspace, lower and upper corners [m]; empty: as much as possible (the frame
  /// box). The fraction counts the grid points inside it.
  std::optional<std::pair<Vec3, Vec3>> required_box;
  double min_fraction{1.0};                  ///< of the required box that must be feasible [-]
  double v_max{0.0};                         ///< carrier speed [m/s]
  double a_max{0.0};                         ///< carrier acceleration [m/s^2]
  Vec3 disturbance_amplitude{Vec3::Zero()};  ///< [N]: the wrench box and the duty's sinusoid
  Vec3 disturbance_frequency{Vec3::Zero()};  ///< [Hz] of the duty run's sinusoid
  double supply_voltage{0.0};                ///< [V], the amplifier's limit on every candidate
  std::optional<double> budget;              ///< for the three drives [EUR]
  std::optional<double> max_motor_mass;      ///< per motor [kg]
  double ambient_temperature{25.0};          ///< [degC]
  std::vector<DrumOption> drums;
  std::vector<std::string> motors;     ///< candidate motor ids (all of the actuator catalogue)
  std::vector<std::string> gearboxes;  ///< candidate gearbox ids
  bool direct_drive{true};
  std::vector<Vec3> duty_waypoints;  ///< the representative duty trajectory [m]
  double duty_dwell{0.0};            ///< at each intermediate waypoint [s]
  ControlDesign control;
  int resolution{9};  ///< workspace grid points per axis (over the frame box)
};

/// Parses a task file. Paths inside (the model) are relative to base_dir. Throws FileError
/// (file:line:col: key.path: message for every problem).
[[nodiscard]] ChooseTask parse_choose_task(std::string_view text, const std::string& file_name,
                                           const std::string& base_dir, const Catalogue& catalogue);
/// parse_choose_task() with the model read from `model` instead of the `model:` reference (which
/// must still be there): a sweep's variant of it. Throws FileError.
[[nodiscard]] ChooseTask parse_choose_task(std::string_view text, const std::string& file_name,
                                           const std::string& base_dir, const Catalogue& catalogue,
                                           const ModelText& model);
/// A built-in task name (`nominal-power-study`) or a path.
[[nodiscard]] ChooseTask load_choose_task(const std::string& name_or_path);
[[nodiscard]] std::vector<std::string> builtin_choose_task_names();
[[nodiscard]] std::string_view builtin_choose_task_text(std::string_view name);

/// One candidate drive (the same on every winch).
struct DriveCandidate {
  int index{0};  ///< position in the enumeration
  std::string motor_id;
  Motor motor;
  std::string gearbox_id;  ///< empty: direct drive
  std::optional<Gearbox> gearbox;
  DrumOption drum;
  std::optional<double> motor_price, gearbox_price;  ///< [EUR]; empty: not in the catalogue
  std::optional<double> motor_power;                 ///< assigned power class [W]
};

/// Every candidate of a task in a fixed order: motors by id (the task's list order), each first
/// direct (when allowed) then with each compatible gearbox by id (compatible: either entry lists
/// the other), each with every drum in the task's order. Index k is the same on every machine,
/// so shards are ranges of k.
// kAlphaCopper and kResistanceReferenceTemperature: cdpr/dynamics/drive_train.hpp

/// A winding's loss at its temperature T for an RMS current: R_25 (1 + alpha_Cu (T - 25)) i^2 [W].
struct WindingLoss {
  double at_reference;  ///< R_25 i_rms^2 [W]
  [[nodiscard]] double at(double temperature) const {
    return at_reference * (1.0 + kAlphaCopper * (temperature - kResistanceReferenceTemperature));
  }
};

/// The steady rise of the winding above ambient [K], the loss growing with its own temperature:
/// dT = P(T_amb + dT) r_total, linear in dT. None when alpha_Cu P_25 r_total >= 1: the loss then
/// outgrows what the network sheds (thermal runaway, no steady state). r_total = R_th1 + R_th2.
[[nodiscard]] std::optional<double> steady_winding_rise(const WindingLoss& loss, double ambient,
                                                        double r_total);

/// The winding's rise above ambient after `time` [s] from ambient [K], in the two-node network
/// winding -(r1)- housing -(r2)- ambient with C_w = tau_w / r1, C_h = tau_m / r2 (maxon's two
/// thermal time constants), driven by the loss at the winding's present temperature. Explicit
/// Euler at 1/1000 of the time or 1/100 of tau_w, whichever is smaller (error < 1 % of the rise).
[[nodiscard]] double winding_rise_after(const WindingLoss& loss, double ambient, double r1,
                                        double r2, double tau_w, double tau_m, double time);

[[nodiscard]] std::vector<DriveCandidate> enumerate_candidates(const ChooseTask& task,
                                                               const Catalogue& catalogue);

/// What one candidate achieves.
struct ChoiceResult {
  int index{0};
  bool feasible{false};
  std::string rejected_by;          ///< the first failing check (docs/choose.md sec. 4); "" if none
  std::vector<std::string> failed;  ///< every failing check
  double feasible_fraction{0.0};    ///< of the required box: actuator criterion at both payloads
  double static_fraction{0.0};      ///< of the required box: wrench-feasible at both payloads
  std::string workspace_binding;    ///< the most frequent reason inside the box ("" if none)
  double gear_ratio{1.0};           ///< motor angle / drum angle [-]
  Vec3 kp{Vec3::Zero()}, kv{Vec3::Zero()};  ///< the placed gains [V/rad], [V s/rad] (3-DOF)
  double pose_kp{0.0}, pose_kv{0.0};        ///< computed torque [1/s^2], [1/s] (general)
  // the duty run (heavier payload, the task's disturbance)
  std::string duty_status;                        ///< SimulationStatus, or why it could not run
  unsigned duty_events{0};                        ///< Event bits that held at some step point
  double carrier_error_max{0.0};                  ///< [m]
  double carrier_error_rms{0.0};                  ///< [m]
  double motor_torque_peak{0.0};                  ///< C_M |i| of the worst winch [N m]
  double motor_torque_rms{0.0};                   ///< C_M i_rms of the worst winch [N m]
  double current_peak{0.0};                       ///< [A]
  double current_rms{0.0};                        ///< worst winch [A]
  double voltage_peak{0.0};                       ///< [V]
  std::optional<double> winding_rise_run;         ///< after one duty run from ambient [K]
  std::optional<double> winding_rise_continuous;  ///< the duty repeated forever [K]
  bool thermal_runaway{false};  ///< the loss outgrows the cooling: no steady temperature
  std::optional<double> winding_temperature_max;  ///< the catalogue's [degC]
  std::optional<double> drive_mass;   ///< three motors + gearboxes [kg]; empty: not in catalogue
  std::optional<double> drive_price;  ///< three motors + gearboxes [EUR]; empty: not in catalogue
  std::optional<double> motor_mass;   ///< one motor [kg]
  // what explains the result (docs/choose.md sec. 5): each at the rope
  double rope_force_per_ampere{0.0};  ///< eta N k_t / R [N/A]
  double rope_force_continuous{0.0};  ///< eta N k_t i_nominal / R [N] (0 without a rating)
  double rope_speed_no_load{0.0};     ///< U k_n R / N, k_n = 1 / k_e of the motor [m/s]
  double reflected_mass{0.0};         ///< N^2 (J_rotor + J_gear) / R^2 [kg]
};

/// The model of a candidate: the task's spec with every winch on the candidate's drum and the
/// suspended mass `payload` (carrier + payload) [kg]. Throws ModelError.
[[nodiscard]] RobotModel candidate_model(const ChooseTask& task, const DriveCandidate& c,
                                         double payload);
/// The drive trains (the task's supply voltage, inductance kept).
[[nodiscard]] DriveTrains candidate_drives(const ChooseTask& task, const DriveCandidate& c);
/// A general task's robot: the spec of candidate_model() as a CableRobot; a rigid body's
/// inertia scales with the mass (the same mass distribution). Throws ModelError.
[[nodiscard]] CableRobot candidate_robot(const ChooseTask& task, const DriveCandidate& c,
                                         double payload);
/// A general task's drive trains, one per winch (as candidate_drives()).
[[nodiscard]] std::vector<DriveTrain> candidate_robot_drives(const ChooseTask& task,
                                                             const DriveCandidate& c);
/// The duty run of a candidate as a scenario (heavier payload): model, drives, placed gains,
/// trajectory, disturbance and the loop tension chosen for the reference. Its `text` is a
/// scenario file that reproduces the run next to a model.yaml of `model_text`.
[[nodiscard]] Scenario candidate_scenario(const ChooseTask& task, const DriveCandidate& c);

/// What one candidate's duty run will cost (run_estimate.hpp): its RK4 steps, and the rows and
/// an upper bound of the bytes of the chosen candidate's timeseries.csv (60 number cells a row on
/// the 3-DOF core, 120 on the general plant). From the task alone, before any candidate is made.
[[nodiscard]] RunEstimate estimate_choose_run(const ChooseTask& task);
/// The workspace options of a candidate at one payload (actuator criterion on its drives).
[[nodiscard]] WrenchWorkspaceOptions candidate_workspace_options(const ChooseTask& task,
                                                                 const RobotModel& model,
                                                                 const DriveTrains& drives);

/// A candidate's workspace at one payload: its robot and the options of the workspace grid with
/// the actuator criterion on its drives (a 3-DOF task's options point at `model`: the object
/// stays where it is built).
struct CandidateWorkspace {
  CandidateWorkspace(const ChooseTask& task, const DriveCandidate& c, double payload, int threads);
  CandidateWorkspace(const CandidateWorkspace&) = delete;
  CandidateWorkspace& operator=(const CandidateWorkspace&) = delete;

  std::optional<RobotModel> model;  ///< the 3-DOF core (empty for a general task)
  CableRobot robot;
  WrenchWorkspaceOptions options;
};

/// Evaluates one candidate (pure: the same result on any thread, in any order). `threads` is
/// passed to the workspace grid (1 inside a parallel loop over candidates).
[[nodiscard]] ChoiceResult evaluate_candidate(const ChooseTask& task, const DriveCandidate& c,
                                              int threads = 1);

/// Ranking, best first: feasible before infeasible; then larger feasible fraction, lower drive
/// mass, lower price (unknown last), smaller carrier error, lower index.
[[nodiscard]] std::vector<int> rank_choices(const std::vector<ChoiceResult>& results);
/// The feasible candidates no other feasible one dominates in (fraction up, mass down, price
/// down; an unknown mass or price counts as +inf), by index.
[[nodiscard]] std::vector<int> pareto_front(const std::vector<ChoiceResult>& results);

}  // namespace cdpr::io
