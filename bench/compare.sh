#!/usr/bin/env bash
# Runs the C++ simulator and the plain NumPy/SciPy baseline (bench/baseline/cpr_sim.py) on the
# same case, checks that the carrier trajectories agree, and reports the speedup.
#
# Builds nothing: expects build/cdprsim (or $CDPRSIM). Environment:
#   CDPRSIM     simulator binary                         (default: build/cdprsim)
#   SCENARIO    scenario given to `cdprsim simulate`     (default: scenarios/cpr-a.yaml)
#   MODEL       model given to `cdprsim show --json`     (default: cpr-a)
#   CASE        case JSON of the baseline                (default: bench/baseline/paper_case.json)
#   RUNS_CPP    number of C++ runs                       (default: 5)
#   RUNS_PY     number of Python runs                    (default: 3)
#   TOLERANCE   max allowed carrier deviation [m]        (default: 1e-5)
#   KEEP        if set, keep the work directory and print its path
# Extra arguments are passed to cpr_sim.py (e.g. --method DOP853).
#
# Last line of output: `speedup: N`, N = median baseline wall time / median cdprsim wall time.
# Exit status: 0 on agreement, 1 if the trajectories disagree or anything fails.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

PY=/usr/bin/python3
cdprsim="${CDPRSIM:-build/cdprsim}"
scenario="${SCENARIO:-scenarios/cpr-a.yaml}"
model="${MODEL:-cpr-a}"
case_file="${CASE:-bench/baseline/paper_case.json}"
runs_cpp="${RUNS_CPP:-5}"
runs_py="${RUNS_PY:-3}"
tolerance="${TOLERANCE:-1e-5}"

die() { echo "compare.sh: $*" >&2; exit 1; }

[[ -x "$cdprsim" ]] || die "no simulator at '$cdprsim' (build it first, or set CDPRSIM)"
[[ -e "$scenario" ]] || [[ "$scenario" != */* && "$scenario" != *.* ]] \
  || die "no scenario '$scenario' (set SCENARIO)"
[[ -f "$case_file" ]] || die "no case file '$case_file' (set CASE)"
[[ "$runs_cpp" =~ ^[1-9][0-9]*$ && "$runs_py" =~ ^[1-9][0-9]*$ ]] \
  || die "RUNS_CPP and RUNS_PY must be positive integers"
"$PY" -c 'import numpy, scipy' 2>/dev/null \
  || die "$PY cannot import numpy and scipy (apt-get install python3-numpy python3-scipy)"

work="$(mktemp -d "${TMPDIR:-/tmp}/cdpr-compare.XXXXXX")"
if [[ -n "${KEEP:-}" ]]; then
  echo "work directory: $work"
else
  trap 'rm -rf "$work"' EXIT
fi

# JSON helpers (stdin: one JSON document; key searched at the top level, then anywhere)
json_get() {
  "$PY" -c '
import json, sys
key = sys.argv[1]
def find(v):
    if isinstance(v, dict):
        if key in v:
            return v[key]
        for x in v.values():
            r = find(x)
            if r is not None:
                return r
    elif isinstance(v, list):
        for x in v:
            r = find(x)
            if r is not None:
                return r
    return None
r = find(json.load(sys.stdin))
if r is None:
    sys.exit("no key %r" % key)
print(json.dumps(r) if isinstance(r, (bool, dict, list)) else r)
' "$1"
}
median() { "$PY" -c 'import statistics, sys; print(repr(statistics.median(float(a) for a in sys.argv[1:])))' "$@"; }

# --- C++ -------------------------------------------------------------------------------------
cpp_times=()
for ((k = 1; k <= runs_cpp; ++k)); do
  out="$work/cpp$k"
  # --repeat 9: the summary's wall time is the median of 9 in-process runs, so the C++ figure is
  # not that of a cold process (here the first ~30 ms of a process run at a lower clock), as the
  # baseline's second-long runs are not either
  "$cdprsim" simulate "$scenario" --out "$out" --repeat 9 >"$work/cpp$k.log" 2>&1 \
    || { cat "$work/cpp$k.log" >&2; die "cdprsim simulate failed (run $k)"; }
  [[ -f "$out/summary.json" && -f "$out/timeseries.csv" ]] \
    || die "cdprsim simulate wrote no $out/summary.json or $out/timeseries.csv"
  w="$(json_get wall_time_s <"$out/summary.json")" || die "no wall_time_s in $out/summary.json"
  cpp_times+=("$w")
done

# --- Python baseline ---------------------------------------------------------------------------
"$cdprsim" show "$model" --json >"$work/model.json" || die "cdprsim show $model --json failed"
# start where cdprsim started (the closed loop's equilibrium by default, issue 9 part 5)
read -r -a start < <("$PY" -c 'import json, sys; print(*json.load(sys.stdin)["initial_state"]["position"])' \
  <"$work/cpp1/summary.json") || die "no initial_state.position in $work/cpp1/summary.json"
py_times=()
for ((k = 1; k <= runs_py; ++k)); do
  "$PY" bench/baseline/cpr_sim.py --model "$work/model.json" --case "$case_file" \
    --out "$work/py$k.csv" \
    --initial-position "${start[@]}" "$@" >"$work/py$k.json" 2>"$work/py$k.err" \
    || { cat "$work/py$k.err" "$work/py$k.json" >&2; die "cpr_sim.py failed (run $k)"; }
  w="$(tail -n 1 "$work/py$k.json" | json_get wall_time_s)" || die "cpr_sim.py printed no wall_time_s"
  py_times+=("$w")
done

# --- agreement ---------------------------------------------------------------------------------
cmp_json="$("$PY" bench/baseline/compare_trajectories.py "$work/cpp1/timeseries.csv" "$work/py1.csv")" \
  || die "could not compare the trajectories"
dev="$(json_get max_deviation_m <<<"$cmp_json")"
at="$(json_get at_t_s <<<"$cmp_json")"
samples="$(json_get common_samples <<<"$cmp_json")"
span="$(json_get same_span <<<"$cmp_json")"

cpp_med="$(median "${cpp_times[@]}")"
py_med="$(median "${py_times[@]}")"
method="$(tail -n 1 "$work/py1.json" | json_get method)"

echo "case:        $scenario (cdprsim) vs $case_file on model $model (baseline, solve_ivp $method)"
echo "agreement:   max |p_cpp - p_py| = $dev m at t = $at s over $samples samples (tolerance $tolerance m)"
echo "cdprsim:     median wall time $cpp_med s over $runs_cpp runs (${cpp_times[*]})"
echo "baseline:    median wall time $py_med s over $runs_py runs (${py_times[*]})"

status=0
if [[ "$span" != "true" ]]; then
  echo "compare.sh: the two runs do not cover the same time span (different duration?)" >&2
  status=1
fi
if ! "$PY" -c 'import sys; sys.exit(0 if float(sys.argv[1]) <= float(sys.argv[2]) else 1)' \
  "$dev" "$tolerance"; then
  echo "compare.sh: the trajectories disagree: $dev m > $tolerance m" >&2
  status=1
fi
"$PY" -c 'import sys; c = float(sys.argv[2]); sys.exit(0 if c > 0 else 1)' "$py_med" "$cpp_med" \
  || die "cdprsim reported a non-positive wall time ($cpp_med s)"
echo "speedup: $("$PY" -c 'import sys; print("%.1f" % (float(sys.argv[1]) / float(sys.argv[2])))' \
  "$py_med" "$cpp_med")"
exit "$status"
