#!/usr/bin/env bash
# check_sweep_interrupt.sh OUT CDPRSIM STUDY: starts `CDPRSIM sweep STUDY --out OUT/cut`, sends
# SIGINT once its journal holds 3 rows, and checks: exit 130, index.json complete false, a
# results.csv of whole rows; then --resume exits 0 without redoing the finished runs and its
# table equals an uninterrupted sweep's byte for byte. OUT is removed first (must hold /out/).
set -u
out=$1 bin=$2 study=$3
case $out in */out/*) rm -rf -- "$out" ;; *) echo "refusing '$out'" >&2; exit 2 ;; esac
mkdir -p "$out"
"$bin" sweep "$study" --out "$out/cut" --jobs 2 &
pid=$!
for _ in $(seq 600); do
  lines=$(wc -l < "$out/cut/journal.csv" 2>/dev/null || echo 0)
  [ "$lines" -ge 5 ] && break  # tag, header, 3 rows
  sleep 0.05
done
kill -INT "$pid"
wait "$pid"
status=$?
[ "$status" -eq 130 ] || { echo "exit $status, expected 130" >&2; exit 1; }
grep -q '"complete": false' "$out/cut/index.json" || { echo "index.json not incomplete" >&2; exit 1; }
done_rows=$(($(wc -l < "$out/cut/results.csv") - 1))
"$bin" sweep "$study" --out "$out/cut" --jobs 2 --resume > "$out/resume.txt" || exit 1
grep -q "from the earlier run" "$out/resume.txt" || { cat "$out/resume.txt"; exit 1; }
grep -q "$done_rows from the earlier run" "$out/resume.txt" || { cat "$out/resume.txt"; exit 1; }
"$bin" sweep "$study" --out "$out/whole" --jobs 2 >/dev/null || exit 1
cmp "$out/cut/results.csv" "$out/whole/results.csv" || exit 1
echo "interrupted after $done_rows rows, resumed to the uninterrupted table"
