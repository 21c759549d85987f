#!/usr/bin/env bash
# cdprsim fk of the rigid-body models (issue 11): FK(IK(pose)) = pose to 1e-9 through the JSON,
# and for the hanging carriers the static pose: ik --position gives the pose with the centre of
# mass straight below the hanging point, fk of its lengths gives it back (greenhouse: 4 ropes at
# A; data/hanging_offset.yaml: 3 ropes at a point off A, the 3-cable equilibrium).
# usage: check_fk_ik.sh CDPRSIM
set -euo pipefail
bin=$1
offset=$(dirname "$0")/data/hanging_offset.yaml
roundtrip() {
  local model=$1
  shift
  "$bin" ik "$model" "$@" --json >"$tmp/ik.json"
  # shellcheck disable=SC2046,SC2086
  "$bin" fk "$model" --lengths $(python3 -c '
import json, sys
print(" ".join(repr(x) for x in json.load(open(sys.argv[1]))["lengths"]))' "$tmp/ik.json") \
    ${fk_extra:-} --json >"$tmp/fk.json"
  python3 - "$tmp/ik.json" "$tmp/fk.json" <<'PY'
import json, math, sys
ik, fk = (json.load(open(f)) for f in sys.argv[1:])
assert fk["status"] == "converged", fk["status"]
err = max(abs(a - b) for a, b in zip(ik["pose"], fk["pose"]))
assert err < 1e-9, f"FK(IK(pose)) - pose = {err}"
assert fk["residual"] < 1e-9, fk["residual"]
if "hanging" in ik:
    # the orientation balances gravity: R (c - b0) straight down
    assert fk["problem"] == "hanging" and abs(ik["wrench_residual"]) < 1e-9
    rx, ry, rz = ik["pose"][3:]
    c = [a - b for a, b in zip(ik["hanging"]["center_of_mass"], ik["hanging"]["point"])]
    def rot(axis, a, v):
        i, j = [(1, 2), (2, 0), (0, 1)][axis]
        w = list(v)
        w[i] = math.cos(a) * v[i] - math.sin(a) * v[j]
        w[j] = math.sin(a) * v[i] + math.cos(a) * v[j]
        return w
    cw = rot(2, rz, rot(1, ry, rot(0, rx, c)))
    assert math.hypot(cw[0], cw[1]) < 1e-12 and cw[2] < 0, f"R c = {cw}"
print(ik["model"], fk["problem"], "iterations", fk["iterations"], "pose error", err,
      "length residual", fk["residual"], "tilt", ik.get("hanging", {}).get("tilt", 0.0))
PY
}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
roundtrip ipanema1 --pose 2.1 1.4 -0.9 0.05 -0.04 0.1
roundtrip ipanema1 --pose 1.8 1.6 -1.1 -0.05 0.03 -0.1
roundtrip cogiro --pose 7.0 5.0 -3.0 0.02 0.03 -0.05
roundtrip cogiro --pose 8.2 6.1 -2.5 -0.04 0.0 0.1
roundtrip greenhouse
roundtrip greenhouse --position 1.0 0.8 -0.9
# the yaw is neutral: fk keeps the guess's, so the guess carries ik's yaw
fk_extra="--guess 1.6 1.3 -0.5 0 0 0.4" roundtrip greenhouse --pose 2.0 1.5 -1.2 0.3 -0.2 0.4
roundtrip "$offset" --position 1.2 0.4 -0.7
fk_extra="--guess 0.8 0.6 -0.6 0 0 0.3" roundtrip "$offset" --pose 0.7 0.5 -0.8 0 0 0.3
