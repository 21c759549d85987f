#!/usr/bin/python3
"""Plain NumPy/SciPy reference implementation of the cdprsim closed-loop simulation.

Same model as the C++ library (docs/dynamics.md, docs/conventions.md), written the way a
SciPy user would write it: the robot tables are rebuilt from the resolved model JSON
(`cdprsim show MODEL --json`), the carrier + drive-train dynamics use the exact moment map,
the seed's PD law acts on the winding-positive angles q = -theta with a zero-order hold over
each control period, and every control interval is integrated by scipy.integrate.solve_ivp
(or, on request, by a fixed-step NumPy RK4 like the C++ default).

Output: a CSV `t[s],x[m],y[m],z[m]` with one row per control tick (t = 0 included) and one
JSON line on stdout with the wall time of the simulation loop alone.

Usage: cpr_sim.py --model MODEL.json [--case CASE.json] [--out traj.csv] [overrides...]
"""

import argparse
import bisect
import json
import math
import os
import subprocess
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_CASE = os.path.join(HERE, "paper_case.json")

# The seed's CPR-A case with the placeholder drives (tests/test_support/paper_case.hpp). Used
# for every entry the case file does not give.
BUILTIN_CASE = {
    "trajectory": {"start": [1.6, 1.3, -0.5], "end": [1.0, 0.7, -0.2],
                   "v_max": 0.417, "accel_time": 0.54},
    "disturbance": {"amplitude": [0.0, 110.0, 0.0], "frequency": [0.0, 2.0, 0.0],
                    "phase": [0.0, 0.0, 0.0], "offset": [0.0, 0.0, 0.0]},
    "motor": {"armature_resistance": 0.6, "armature_inductance": 0.0,
              "torque_constant": 0.055, "back_emf_constant": 0.055,
              "rotor_inertia": 1e-4, "viscous_friction": 1e-5,
              "voltage_max": 24.0, "current_max": 0.0},
    "gearbox": {"ratio": 50.0, "inertia": 0.033e-4, "efficiency": 0.7},
    "gear_efficiency": {"model": "passive", "power_band": 1.0},
    "drum_inertia": 2e-3,
    "controller": {"kp": 400.0, "kv": 2.0, "period": 1e-3, "feedforward": False},
    "integrator": {"method": "RK45", "rtol": 1e-10, "atol": 1e-12, "rk4_step": 5.0e-4},
    "duration": 3.5,
}


def merged(base, override):
    """Recursive dict merge: entries of override win."""
    out = dict(base)
    for key, value in override.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = merged(out[key], value)
        else:
            out[key] = value
    return out


# --------------------------------------------------------------------------------------------
# Robot model: lines, incidence tables and the kinematic map theta = A l(p) - A l(p_ref)
# --------------------------------------------------------------------------------------------

class Robot:
    def __init__(self, spec):
        anchors = {name: np.asarray(p, float) for name, p in spec["frame"]["anchors"].items()}
        attachments = spec["carrier"].get("attachments", {})
        self.mass = float(spec["carrier"]["mass"])
        self.gravity = float(spec.get("gravity", 9.81))
        if spec.get("moment_mapping", "exact") != "exact":
            print("cpr_sim.py: note: the model asks for moment_mapping %r; this baseline "
                  "implements the exact map only" % spec["moment_mapping"], file=sys.stderr)

        # segments with the same anchor and the same carrier offset form one geometric line;
        # the line is l = |p - (anchor - p_AC)|
        line_keys, points, line_of = [], [], {}
        for name, seg in spec["segments"].items():
            offset = tuple(float(c) for c in attachments.get(name, (0.0, 0.0, 0.0)))
            key = (seg["anchor"], offset)
            if key not in line_keys:
                line_keys.append(key)
                points.append(anchors[seg["anchor"]] - np.asarray(offset))
            line_of[name] = line_keys.index(key)
        self.points = np.array(points)  # (lines, 3)

        run_names = list(spec["runs"])
        run_index = {name: r for r, name in enumerate(run_names)}
        n_runs, n_lines = len(run_names), len(points)
        B = np.zeros((n_runs, n_lines))  # run-line incidence, with multiplicity
        for r, name in enumerate(run_names):
            for seg in spec["runs"][name]:
                B[r, line_of[seg]] += 1.0
        winches = spec["winches"]
        if len(winches) != 3:
            raise ValueError("expected 3 winches, got %d" % len(winches))
        S = np.zeros((n_runs, 3))  # run-winch signs
        for i, w in enumerate(winches):
            for run, sign in w["runs"].items():
                S[run_index[run], i] += float(sign)
        self.radius = np.array([float(w["radius"]) for w in winches])
        if np.linalg.matrix_rank(S) < 3:
            raise ValueError("the run-winch sign matrix has rank < 3")
        C = np.linalg.pinv(S) @ B  # R_i theta_i = sum_l c_il (l_l - l_l,ref)
        if np.abs(B - S @ C).max() > 1e-9:
            raise ValueError("routing is over-constrained (B != S C)")
        self.A = C / self.radius[:, None]  # (3, lines), rad/m
        self.p_ref = np.asarray(spec["reference_position"], float)
        self.angle_offset = self.A @ self.lengths(self.p_ref)

    def lengths(self, p):
        return np.linalg.norm(p - self.points, axis=1)

    def kinematics(self, p):
        """theta (pay-out positive, 0 at p_ref) and J = A grad l."""
        d = p - self.points
        l = np.linalg.norm(d, axis=1)
        J = self.A @ (d / l[:, None])
        return self.A @ l - self.angle_offset, J


# --------------------------------------------------------------------------------------------
# Drive train referred to the drum. Motor side (rotor + gear input): Im q'' = kt0 i - bm q' - N tau_in;
# drum side: Id q'' = tau_out - M; mesh tau_out = e N tau_in. The factor e follows the power the
# mesh delivers to the drum, P = tau_out q': eta**tanh(P / P0) for a passive mesh, eta for the
# seed's constant reflection, 1 for an ideal mesh. u = R i + L di/dt + k_e q'.
# --------------------------------------------------------------------------------------------

class Drives:
    def __init__(self, motor, gearbox, drum_inertia, gear):
        n = float(gearbox["ratio"])
        self.eta = float(gearbox["efficiency"])
        self.model = gear.get("model", "passive")
        self.band = float(gear.get("power_band", 1.0))
        if self.model not in ("passive", "constant", "ideal"):
            raise SystemExit("unknown gear_efficiency model %r" % self.model)
        ones = np.ones(3)
        self.R = motor["armature_resistance"] * ones
        self.L = motor.get("armature_inductance", 0.0) * ones
        self.kt0 = n * motor["torque_constant"] * ones
        self.ke = n * motor["back_emf_constant"] * ones
        self.Im = n * n * (motor["rotor_inertia"] + gearbox.get("inertia", 0.0)) * ones
        self.Id = drum_inertia * ones
        self.bm = n * n * motor.get("viscous_friction", 0.0) * ones
        self.u_max = motor["voltage_max"] * ones
        self.i_max = motor.get("current_max", 0.0) * ones

    def factor(self, P):
        if self.model == "passive":
            return self.eta ** np.tanh(P / self.band)
        return np.full(3, self.eta if self.model == "constant" else 1.0)

    def lumped(self, e):
        """(k_t, I, b) of (e Im + Id) q'' = e kt0 i - e bm q' - M."""
        return e * self.kt0, e * self.Im + self.Id, e * self.bm


# --------------------------------------------------------------------------------------------
# Reference trajectory (rest-to-rest trapezoid on a line) and disturbance
# --------------------------------------------------------------------------------------------

class TrapezoidLine:
    """Piecewise quadratic p(t) from t = 0; right-continuous at the phase switches."""

    def __init__(self, start, end, v_max, accel_time):
        start, end = np.asarray(start, float), np.asarray(end, float)
        length = float(np.linalg.norm(end - start))
        u = (end - start) / length
        move_time = length / v_max  # = T - t_a
        if accel_time > move_time * (1 + 1e-9):
            raise ValueError("accel_time exceeds half the duration")
        cruise = max(move_time - accel_time, 0.0)
        peak = length / (accel_time + cruise)
        acc = peak / accel_time
        self.breaks, self.pieces = [0.0], []
        s = v = 0.0
        t = 0.0
        for duration, a in ((accel_time, acc), (cruise, 0.0), (accel_time, -acc)):
            if not duration > 0.0:
                continue
            c0 = start if not self.pieces else start + s * u
            self.pieces.append((c0, v * u, 0.5 * a * u))
            s += duration * (v + 0.5 * a * duration)
            v += a * duration
            t += duration
            self.breaks.append(t)
        self.start, self.end, self.t_end = start, end, t
        self.zero = np.zeros(3)

    def sample(self, t):
        """(position, velocity, acceleration) at t."""
        if t < 0.0:
            return self.start, self.zero, self.zero
        if t >= self.t_end:
            return self.end, self.zero, self.zero
        k = bisect.bisect_right(self.breaks, t, 1, len(self.breaks) - 1) - 1
        c0, c1, c2 = self.pieces[k]
        tau = t - self.breaks[k]
        return c0 + tau * (c1 + tau * c2), c1 + 2.0 * tau * c2, 2.0 * c2


class Sinusoid:
    def __init__(self, amplitude, frequency, phase=(0, 0, 0), offset=(0, 0, 0)):
        self.amplitude = np.asarray(amplitude, float)
        self.omega = 2.0 * math.pi * np.asarray(frequency, float)
        self.phase = np.asarray(phase, float)
        self.offset = np.asarray(offset, float)

    def force(self, t):
        return self.offset + self.amplitude * np.sin(self.omega * t + self.phase)


# --------------------------------------------------------------------------------------------
# Closed loop
# --------------------------------------------------------------------------------------------

class ClosedLoop:
    def __init__(self, robot, drives, trajectory, disturbance, kp, kv, feedforward=False):
        self.robot, self.d = robot, drives
        self.traj, self.dist = trajectory, disturbance
        self.kp = kp * np.ones(3)
        self.kv = kv * np.ones(3)
        self.feedforward = feedforward
        self.inductive = drives.L > 0.0  # drives whose current is a state
        self.any_inductive = bool(self.inductive.any())
        self.gravity_force = np.array([0.0, 0.0, -robot.mass * robot.gravity])
        self.eye = np.eye(3)
        self.rhs_evaluations = 0

    def rhs(self, t, x, u):
        """x = (p, p', i): p'' from (m 1 + J^T I J) p'' = m a_c + F - J^T (k_t i + I J'p' + b J p')."""
        self.rhs_evaluations += 1
        r, d = self.robot, self.d
        p, v = x[0:3], x[3:6]
        delta = p - r.points
        l = np.sqrt(np.einsum("ij,ij->i", delta, delta))
        grad = delta / l[:, None]
        J = r.A @ grad
        theta_rate = J @ v
        l_rate = grad @ v
        jdot_v = r.A @ ((v @ v - l_rate * l_rate) / l)
        # algebraic current (L = 0): i = (u - k_e q') / R with q' = -theta'
        current = (u + d.ke * theta_rate) / d.R
        di = np.zeros(3)
        if self.any_inductive:
            ind = self.inductive
            current[ind] = x[6:9][ind]
            di[ind] = (u[ind] - d.R[ind] * current[ind] + d.ke[ind] * theta_rate[ind]) / d.L[ind]
        load = self.gravity_force + self.dist.force(t)
        e = d.factor(np.zeros(3))
        for _ in range(60):  # the mesh factors that agree with the mesh powers they give
            kt, I, b = d.lumped(e)
            net = kt * current + I * jdot_v + b * theta_rate
            mass = r.mass * self.eye + J.T @ (I[:, None] * J)
            acc = np.linalg.solve(mass, load - J.T @ net)
            theta_acc = J @ acc + jdot_v
            M = net + I * (J @ acc)
            e_next = d.factor(-(M - d.Id * theta_acc) * theta_rate)
            if np.max(np.abs(e_next - e)) < 1e-14:
                break
            e = e_next
        return np.concatenate((v, acc, di))

    def inverse_dynamics_current(self, p, v, a):
        """Current that makes the carrier follow (p, p', p'') exactly with F_ext = 0."""
        r, d = self.robot, self.d
        _, J = r.kinematics(p)
        delta = p - r.points
        l = np.linalg.norm(delta, axis=1)
        l_rate = (delta / l[:, None]) @ v
        jdot_v = r.A @ ((v @ v - l_rate * l_rate) / l)
        W = r.mass * (np.array([0.0, 0.0, -r.gravity]) - a)
        M = np.linalg.solve(J.T, W)
        theta_rate = J @ v
        theta_acc = J @ a + jdot_v
        kt, I, b = d.lumped(d.factor(-(M - d.Id * theta_acc) * theta_rate))
        return (M - I * theta_acc - b * theta_rate) / kt, theta_rate

    def feedforward_voltage(self, t, p, v, a):
        d = self.d
        current, theta_rate = self.inverse_dynamics_current(p, v, a)
        di = np.zeros(3)
        if self.any_inductive:
            h = 1e-4
            ia, _ = self.inverse_dynamics_current(*self.traj.sample(t - h))
            ib, _ = self.inverse_dynamics_current(*self.traj.sample(t + h))
            di = (ib - ia) / (2 * h)
        return d.R * current + d.L * di - d.ke * theta_rate

    def control(self, t, x):
        """PD on q = -theta (+ optional feedforward), clamped to the supply and current limits."""
        r, d = self.robot, self.d
        p_ref, v_ref, a_ref = self.traj.sample(t)
        theta_ref, J_ref = r.kinematics(p_ref)
        theta, J = r.kinematics(x[0:3])
        theta_rate = J @ x[3:6]
        u = -self.kp * (theta_ref - theta) - self.kv * (J_ref @ v_ref - theta_rate)
        if self.feedforward:
            u = u + self.feedforward_voltage(t, p_ref, v_ref, a_ref)
        u = np.clip(u, -d.u_max, d.u_max)
        for i in range(3):
            if d.i_max[i] > 0.0 and d.L[i] == 0.0:
                emf = -d.ke[i] * theta_rate[i]
                lo, hi = emf - d.R[i] * d.i_max[i], emf + d.R[i] * d.i_max[i]
                if u[i] < lo or u[i] > hi:
                    u[i] = min(max(min(max(u[i], lo), hi), -d.u_max[i]), d.u_max[i])
        return u

    def initial_state(self, t0, position=None):
        r, d = self.robot, self.d
        p0, _, _ = self.traj.sample(t0)
        if position is not None:
            p0 = np.asarray(position, dtype=float)
        x = np.zeros(9)
        x[0:3] = p0
        if self.any_inductive:
            _, J = r.kinematics(p0)
            hold = np.linalg.solve(J.T, self.gravity_force + self.dist.force(t0))
            kt, _, _ = d.lumped(d.factor(np.zeros(3)))
            x[6:9] = np.where(self.inductive, hold / kt, 0.0)
        return x


def rk4_interval(loop, x, ta, tb, step, u):
    sub = max(1, int(math.ceil((tb - ta) / step - 1e-9)))
    h = (tb - ta) / sub
    f = loop.rhs
    for j in range(sub):
        t = ta + j * h
        k1 = f(t, x, u)
        k2 = f(t + 0.5 * h, x + 0.5 * h * k1, u)
        k3 = f(t + 0.5 * h, x + 0.5 * h * k2, u)
        k4 = f(t + h, x + h * k3, u)
        x = x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    return x, sub


def simulate(loop, duration, period, method, rtol, atol, rk4_step, initial_position=None):
    """Runs the ZOH loop; returns (times, positions, integrator steps, status)."""
    t0 = 0.0
    ticks = int(math.ceil(duration / period - 1e-9))
    times = np.empty(ticks + 1)
    positions = np.empty((ticks + 1, 3))
    x = loop.initial_state(t0, initial_position)
    times[0], positions[0] = t0, x[0:3]
    steps = 0
    for k in range(ticks):
        ta = t0 + k * period
        tb = t0 + min((k + 1) * period, duration)
        u = loop.control(ta, x)  # held over [ta, tb)
        if method == "RK4":
            x, n = rk4_interval(loop, x, ta, tb, rk4_step, u)
        else:
            sol = solve_ivp(loop.rhs, (ta, tb), x, method=method, rtol=rtol, atol=atol,
                            args=(u,))
            if not sol.success:
                return times[:k + 1], positions[:k + 1], steps, "failed: " + sol.message
            x = sol.y[:, -1]
            n = sol.t.size - 1
        steps += n
        if not np.all(np.isfinite(x)) or np.abs(x).max() > 1e6:
            return times[:k + 1], positions[:k + 1], steps, "blow_up"
        times[k + 1], positions[k + 1] = tb, x[0:3]
    return times, positions, steps, "completed"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--model", help="resolved model JSON (cdprsim show MODEL --json); '-' = "
                    "stdin; default: run $CDPRSIM (or build/cdprsim) show cpr-a --json")
    ap.add_argument("--case", default=DEFAULT_CASE,
                    help="case JSON (default: %(default)s); command-line values override it")
    ap.add_argument("--out", default="baseline_timeseries.csv", help="CSV of t,x,y,z")
    ap.add_argument("--method", choices=["RK45", "DOP853", "RK4"],
                    help="solve_ivp method, or RK4 = fixed-step NumPy RK4 at --rk4-step")
    ap.add_argument("--rtol", type=float)
    ap.add_argument("--atol", type=float)
    ap.add_argument("--rk4-step", type=float)
    ap.add_argument("--duration", type=float)
    ap.add_argument("--period", type=float, help="control period [s]")
    ap.add_argument("--kp", type=float, help="[V/rad]")
    ap.add_argument("--kv", type=float, help="[V s/rad]")
    ap.add_argument("--v-max", type=float, help="trapezoid peak speed [m/s]")
    ap.add_argument("--accel-time", type=float, help="trapezoid accel time [s]")
    # cdprsim starts at the closed loop's equilibrium (summary.json initial_state.position);
    # the baseline starts at rest there, so both runs begin from the same state
    ap.add_argument("--initial-position", type=float, nargs=3, metavar=("X", "Y", "Z"),
                    help="start at rest here instead of the trajectory's start [m]")
    args = ap.parse_args(argv)

    case = BUILTIN_CASE
    if args.case and os.path.exists(args.case):
        with open(args.case) as f:
            case = merged(case, json.load(f))
    elif args.case != DEFAULT_CASE:
        ap.error("case file not found: %s" % args.case)
    overrides = {
        ("integrator", "method"): args.method, ("integrator", "rtol"): args.rtol,
        ("integrator", "atol"): args.atol, ("integrator", "rk4_step"): args.rk4_step,
        ("controller", "period"): args.period, ("controller", "kp"): args.kp,
        ("controller", "kv"): args.kv, ("trajectory", "v_max"): args.v_max,
        ("trajectory", "accel_time"): args.accel_time,
    }
    for (section, key), value in overrides.items():
        if value is not None:
            case = merged(case, {section: {key: value}})
    if args.duration is not None:
        case = merged(case, {"duration": args.duration})

    if args.model == "-":
        spec = json.load(sys.stdin)
    elif args.model:
        with open(args.model) as f:
            spec = json.load(f)
    else:
        exe = os.environ.get("CDPRSIM", os.path.join(HERE, "..", "..", "build", "cdprsim"))
        spec = json.loads(subprocess.run([exe, "show", "cpr-a", "--json"], check=True,
                                         capture_output=True, text=True).stdout)

    robot = Robot(spec)
    drives = Drives(case["motor"], case["gearbox"], float(case["drum_inertia"]),
                    case.get("gear_efficiency", {}))
    tr = case["trajectory"]
    trajectory = TrapezoidLine(tr["start"], tr["end"], float(tr["v_max"]),
                               float(tr["accel_time"]))
    ds = case["disturbance"]
    disturbance = Sinusoid(ds["amplitude"], ds["frequency"], ds.get("phase", (0, 0, 0)),
                           ds.get("offset", (0, 0, 0)))
    ctl = case["controller"]
    loop = ClosedLoop(robot, drives, trajectory, disturbance, float(ctl["kp"]), float(ctl["kv"]),
                      bool(ctl.get("feedforward", False)))
    integ = case["integrator"]

    wall_start = time.perf_counter()
    times, positions, steps, status = simulate(
        loop, float(case["duration"]), float(ctl["period"]), integ["method"],
        float(integ["rtol"]), float(integ["atol"]), float(integ["rk4_step"]),
        args.initial_position)
    wall = time.perf_counter() - wall_start

    with open(args.out, "w") as f:
        f.write("t[s],x[m],y[m],z[m]\n")
        for t, p in zip(times, positions):
            f.write("%.17g,%.17g,%.17g,%.17g\n" % (t, p[0], p[1], p[2]))
    print(json.dumps({"wall_time_s": wall, "status": status, "method": integ["method"],
                      "rtol": integ["rtol"], "atol": integ["atol"], "samples": len(times),
                      "integrator_steps": steps, "rhs_evaluations": loop.rhs_evaluations}))
    return 0 if status == "completed" else 3


if __name__ == "__main__":
    sys.exit(main())
