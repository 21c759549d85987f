#!/usr/bin/env bash
# corrupt_folder.sh CDPRSIM SOURCE WORK CORRUPTION CODE REGEX
#
# Copies the result folder SOURCE to WORK (removed first; must contain /out/), applies
# CORRUPTION to the copy, runs `CDPRSIM report WORK` and checks its exit code and message.
# Corruptions (RUN is WORK, or WORK/cpr-a for a compare folder):
#   none            leave it as written
#   truncate-rows   keep the header and the first 100 rows (a cut at a row boundary)
#   header-only     keep only the header line
#   no-header       drop the header line
#   rename-column   change the header's second column name
#   cell:TEXT       replace the third column of data row 20 with TEXT (nan, inf, empty, x1)
#   same-time       repeat data row 20 (two rows with the same time)
#   flip-digit      change one digit of row 20 (same length: only the CRC-32 can tell)
#   append-row      append a copy of the last row with a later time
#   summary-empty   summary.json becomes {}
#   drop-key:KEY    remove top-level KEY from summary.json
#   set-kind:TEXT   set summary.json's "kind" to TEXT
set -u
bin=$1 src=$2 work=$3 corruption=$4 code=$5 pattern=$6
case $work in */out/*) rm -rf -- "$work" ;; *) echo "corrupt_folder.sh: refusing '$work'" >&2; exit 2 ;; esac
cp -a -- "$src" "$work" || exit 2
run=$work
[ -f "$work/comparison.json" ] && run=$work/cpr-a
/usr/bin/python3 - "$run" "$corruption" <<'PY' || exit 2
import json, sys
run, corruption = sys.argv[1:3]
csv_path, summary_path = run + "/timeseries.csv", run + "/summary.json"
lines = open(csv_path, encoding="utf-8").read().split("\n")[:-1]
kind, _, arg = corruption.partition(":")
if kind == "truncate-rows":
    lines = lines[:101]
elif kind == "header-only":
    lines = lines[:1]
elif kind == "no-header":
    lines = lines[1:]
elif kind == "rename-column":
    cells = lines[0].split(","); cells[1] = "x[mm]"; lines[0] = ",".join(cells)
elif kind == "cell":
    cells = lines[20].split(","); cells[2] = arg; lines[20] = ",".join(cells)
elif kind == "same-time":
    lines.insert(21, lines[20])
elif kind == "flip-digit":
    cells = lines[20].split(",")
    c = cells[2]; i = max(k for k, ch in enumerate(c) if ch.isdigit() and ch not in "09")
    cells[2] = c[:i] + str(int(c[i]) + 1) + c[i + 1:]; lines[20] = ",".join(cells)
elif kind == "append-row":
    cells = lines[-1].split(","); cells[0] = repr(float(cells[0]) + 1.0); lines.append(",".join(cells))
elif kind == "summary-empty":
    open(summary_path, "w").write("{}\n")
elif kind == "drop-key":
    s = json.load(open(summary_path)); del s[arg]; json.dump(s, open(summary_path, "w"))
elif kind == "set-kind":
    s = json.load(open(summary_path)); s["kind"] = arg; json.dump(s, open(summary_path, "w"))
elif kind != "none":
    sys.exit("unknown corruption " + corruption)
open(csv_path, "w", encoding="utf-8").write("".join(l + "\n" for l in lines))
PY
exec bash "$(dirname "$0")/expect.sh" "$code" "$pattern" "$bin" report "$work" -o "$work.html"
