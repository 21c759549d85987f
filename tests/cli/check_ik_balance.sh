#!/usr/bin/env bash
# cdprsim ik of the 6-DOF models (issue 11 contract): structure_matrix * tensions + wrench = 0,
# the tensions inside tension_bounds, 6 rows and one column per cable, at the reference pose and
# at a tilted pose with an external wrench, and for the hanging greenhouse carrier at its static
# pose.
# usage: check_ik_balance.sh CDPRSIM
set -euo pipefail
bin=$1
check() {
  "$bin" ik "$@" --json | python3 -c '
import json, sys
d = json.load(sys.stdin)
A, t, w = d["structure_matrix"], d["tensions"], d["wrench"]
lo, hi = d["tension_bounds"]
assert len(A) == 6 and all(len(row) == len(t) == len(d["lengths"]) for row in A), "shape"
assert len(d["pose"]) == 6, "pose"
res = max(abs(sum(a * x for a, x in zip(row, t)) + wr) for row, wr in zip(A, w))
assert res < 1e-9 * max(1.0, max(abs(x) for x in w)), f"balance residual {res}"
assert d["feasible"] and all(lo - 1e-9 <= x <= hi + 1e-9 for x in t), "bounds"
print(d["model"], "balance", res)
'
}
check ipanema1
check ipanema1 --pose 2.1 1.4 -0.9 0.05 -0.04 0.1 --wrench 10 -5 0 1 0 -2
check cogiro
check cogiro --pose 7.0 5.0 -3.0 0.02 0.03 -0.05
# the hanging carrier: its static pose (orientation solved), with a force at the hanging point
check greenhouse
check greenhouse --position 1.0 0.8 -0.9 --force 5 -3 0
check "$(dirname "$0")/data/hanging_offset.yaml" --pose 0.7 0.5 -0.8 0 0 0.3
