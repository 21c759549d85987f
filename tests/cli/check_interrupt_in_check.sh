#!/usr/bin/env bash
# check_interrupt_in_check.sh OUT CDPRSIM SCENARIO: runs `CDPRSIM simulate SCENARIO --yes --out OUT`
# on a reference long enough that its check before the run takes hours, sends SIGINT once the
# estimate was printed (the interrupt guard is installed right after it), and checks: exit 130,
# the message says the check was interrupted, and nothing was written.
set -u
out=$1 bin=$2 scenario=$3
case $out in */out/*) rm -rf -- "$out" ;; *) echo "check_interrupt_in_check.sh: refusing '$out'" >&2; exit 2 ;; esac
err=$(mktemp)
trap 'rm -f "$err"' EXIT
"$bin" simulate "$scenario" --yes --out "$out" 2>"$err" >/dev/null &
pid=$!
for _ in $(seq 600); do
  grep -q "a large run" "$err" && break
  sleep 0.1
done
sleep 0.5
kill -INT "$pid"
wait "$pid"
status=$?
cat "$err"
failed=0
[ "$status" -eq 130 ] || { echo "check_interrupt_in_check.sh: exit $status, expected 130" >&2; failed=1; }
grep -q "interrupted during the reference check" "$err" ||
  { echo "check_interrupt_in_check.sh: no 'interrupted during the reference check'" >&2; failed=1; }
! test -e "$out" || { echo "check_interrupt_in_check.sh: $out was written" >&2; failed=1; }
exit $failed
