#!/usr/bin/env bash
# Whole-process speed of `cdprsim simulate` (issue 10 part 2): the paper case as one process,
# parse + reference check + simulation + streamed output + summary, RUNS times; prints the median
# wall time and the real-time factor (simulated time / wall), how much of it simulate() itself
# took (summary.json's wall_time_s) and how much the rest of the process (start, load, reference
# check, result folder, summary, exit), and what a process that computes nothing costs on this
# machine. A benchmark, not a test: the figures vary with the machine's load
# (docs/validation.md sec. 5).
# usage: bench/cli_speed.sh [CDPRSIM] [RUNS] [SCENARIO]
set -euo pipefail
bin=${1:-build/cdprsim}
runs=${2:-21}
scenario=${3:-cpr-a}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
python3 - "$bin" "$runs" "$scenario" "$out" <<'PY'
import json, statistics, subprocess, sys, time
binary, runs, scenario, out = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4]
def run(k):
    folder = f"{out}/run{k}"
    start = time.perf_counter()
    subprocess.run([binary, "simulate", scenario, "--out", folder], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - start, folder
run(-1)  # page cache
times, inside, rest, folder = [], [], [], None
for k in range(runs):
    t, folder = run(k)
    times.append(t)
    wall = json.load(open(f"{folder}/summary.json"))["wall_time_s"]
    inside.append(wall)
    rest.append(t - wall)
simulated = json.load(open(f"{folder}/summary.json"))["simulated_time_s"]
times.sort()
med = statistics.median(times)
print(f"{scenario}: {runs} processes, wall median {med * 1e3:.1f} ms (min {times[0] * 1e3:.1f}, "
      f"max {times[-1] * 1e3:.1f}), {simulated / med:.0f}x real time for {simulated:.2f} s simulated")
print(f"  of which simulate() (summary.json wall_time_s) median {statistics.median(inside) * 1e3:.1f} ms, "
      f"the rest of the process median {statistics.median(rest) * 1e3:.1f} ms "
      f"(min {min(rest) * 1e3:.1f}); {simulated / 300 * 1e3:.1f} ms is 300x")
# what any process costs here, for scale: /bin/true, and cdprsim that only starts and exits
def floor(command):
    walls = []
    for _ in range(runs):
        start = time.perf_counter()
        subprocess.run(command, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        walls.append(time.perf_counter() - start)
    return statistics.median(walls) * 1e3
print(f"process floor: /bin/true {floor(['/bin/true']):.2f} ms, "
      f"cdprsim --version {floor([binary, '--version']):.2f} ms (medians of {runs})")
PY
