#!/usr/bin/env bash
# check_interrupt.sh SIGNAL BYTES OUT CDPRSIM ARGS...: starts `CDPRSIM ARGS... --out OUT`
# (OUT removed first; must contain /out/), sends SIGNAL once OUT/timeseries.csv has grown past
# BYTES (the run is simulating, whatever the machine's load), and checks: exit
# 130, summary.json says status interrupted with stop.t > 0, its series block matches the CSV
# (rows = lines - 1, and samples where the summary has them; the last row's time <= stop.t),
# and `report` accepts the folder.
set -u
signal=$1 bytes=$2 out=$3 bin=$4
shift 4
case $out in */out/*) rm -rf -- "$out" ;; *) echo "check_interrupt.sh: refusing '$out'" >&2; exit 2 ;; esac
"$bin" "$@" --out "$out" &
pid=$!
for _ in $(seq 600); do
  size=$(stat -c %s "$out/timeseries.csv" 2>/dev/null || echo 0)
  [ "$size" -gt "$bytes" ] && break
  sleep 0.1
done
kill "-$signal" "$pid"
wait "$pid"
status=$?
failed=0
[ "$status" -eq 130 ] || { echo "check_interrupt.sh: exit $status, expected 130" >&2; failed=1; }
/usr/bin/python3 - "$out" <<'PY' || failed=1
import json, sys, zlib
out = sys.argv[1]
s = json.load(open(out + "/summary.json"))
data = open(out + "/timeseries.csv", "rb").read()
rows = data.count(b"\n") - 1
last_t = float(data.rstrip(b"\n").rsplit(b"\n", 1)[-1].split(b",")[0])
errors = []
if s["status"] != "interrupted": errors.append("status %r" % s["status"])
if not s.get("stop", {}).get("t", 0) > 0: errors.append("no stop.t > 0")
if s["series"]["rows"] != rows or s.get("samples", rows) != rows: errors.append("rows %d vs %r" % (rows, s["series"]))
if s["series"]["crc32"] != "%08x" % zlib.crc32(data): errors.append("crc32")
if last_t > s["stop"]["t"] + 1e-9: errors.append("last row t = %g after stop.t" % last_t)
if rows < 10 or last_t >= 299: errors.append("not interrupted mid-run (%d rows)" % rows)
for e in errors: print("check_interrupt.sh:", e, file=sys.stderr)
print("interrupted at t = %g s with %d rows" % (s["stop"]["t"], rows))
sys.exit(1 if errors else 0)
PY
"$bin" report "$out" >/dev/null || { echo "check_interrupt.sh: report refused the folder" >&2; failed=1; }
exit $failed
