#!/usr/bin/env bash
# check_run.sh [CHECKS...] -- CMD [ARGS...]
#
# Runs CMD (after removing the output folder given with --out), then checks its exit code, its
# combined stdout+stderr and the files it wrote. Fails (exit 1) naming every failed check.
#
# Checks (FILE is relative to the --out folder):
#   --out DIR                 the folder CMD writes; removed before the run (must contain /out/)
#   --code N                  expected exit code (default 0)
#   --match REGEX             the output matches the extended REGEX
#   --no-match REGEX          the output does not match the extended REGEX
#   --contains FILE TEXT      FILE holds TEXT (literally)
#   --exists FILE             FILE exists and is not empty
#   --header FILE PREFIX      the first line of FILE starts with PREFIX (literally)
#   --lines FILE N            FILE has exactly N lines
#   --json-keys FILE K1,K2..  FILE is a JSON object holding every top-level key K
#   --json-eq FILE KEY VALUE  KEY (dotted path, e.g. events.blow_up or a.list.0.b) equals VALUE
#                             (as text; JSON null reads null)
#   --json-gt FILE KEY NUMBER KEY (dotted path) is a number > NUMBER
#   --csv-column FILE COLUMN VALUES  the CSV column COLUMN holds exactly VALUES (comma list),
#                                    in order
set -u
PYTHON=/usr/bin/python3
out="" code=0
checks=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do
  case $1 in
    --out) out=$2; shift 2 ;;
    --code) code=$2; shift 2 ;;
    --match | --no-match | --exists) checks+=("$1" "$2" "" ""); shift 2 ;;
    --header | --lines | --json-keys | --contains) checks+=("$1" "$2" "$3" ""); shift 3 ;;
    --json-eq | --json-gt | --csv-column) checks+=("$1" "$2" "$3" "$4"); shift 4 ;;
    *) echo "check_run.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done
if [ $# -lt 2 ]; then
  echo "check_run.sh: expected -- CMD [ARGS...]" >&2
  exit 2
fi
shift
if [ -n "$out" ]; then
  case $out in
    */out/*) rm -rf -- "$out" ;;
    *) echo "check_run.sh: refusing to clear '$out' (not under an out/ folder)" >&2; exit 2 ;;
  esac
fi

output=$("$@" 2>&1)
status=$?
echo "$output"
failed=0
fail() {
  echo "check_run.sh: $*" >&2
  failed=1
}

[ "$status" -eq "$code" ] || fail "exit code $status, expected $code"

# json_query FILE KEY: prints the value at the dotted KEY as JSON, or fails.
json_query() {
  "$PYTHON" -c '
import json, sys
value = json.load(open(sys.argv[1]))
for part in sys.argv[2].split("."):
    if isinstance(value, list) and part.isdigit() and int(part) < len(value):
        value = value[int(part)]
        continue
    if not isinstance(value, dict) or part not in value:
        sys.exit("no key " + sys.argv[2])
    value = value[part]
print(value if isinstance(value, str) else json.dumps(value))
' "$1" "$2"
}

i=0
while [ $i -lt ${#checks[@]} ]; do
  kind=${checks[$i]} a=${checks[$((i + 1))]} b=${checks[$((i + 2))]} c=${checks[$((i + 3))]}
  i=$((i + 4))
  file="$out/$a"
  case $kind in
    --match)
      grep -Eq -- "$a" <<<"$output" || fail "output does not match /$a/"
      continue ;;
    --no-match)
      if grep -Eq -- "$a" <<<"$output"; then fail "output matches /$a/"; fi
      continue ;;
  esac
  if [ ! -s "$file" ]; then
    fail "$file is missing or empty"
    continue
  fi
  case $kind in
    --exists) ;;
    --contains)
      grep -Fq -- "$b" "$file" || fail "$file does not hold '$b'" ;;
    --header)
      first=$(head -n 1 "$file")
      [ "${first#"$b"}" != "$first" ] || fail "$file: header '${first:0:80}...' does not start with '$b'" ;;
    --lines)
      n=$(wc -l <"$file")
      [ "$n" -eq "$b" ] || fail "$file: $n lines, expected $b" ;;
    --json-keys)
      "$PYTHON" -c '
import json, sys
data = json.load(open(sys.argv[1]))
if not isinstance(data, dict):
    sys.exit("not a JSON object")
missing = [k for k in sys.argv[2].split(",") if k not in data]
if missing:
    sys.exit("missing keys: " + ", ".join(missing))
' "$file" "$b" || fail "$file: JSON keys check failed" ;;
    --json-eq)
      value=$(json_query "$file" "$b") || { fail "$file: no key $b"; continue; }
      [ "$value" = "$c" ] || fail "$file: $b is '$value', expected '$c'" ;;
    --json-gt)
      value=$(json_query "$file" "$b") || { fail "$file: no key $b"; continue; }
      "$PYTHON" -c 'import sys; sys.exit(0 if float(sys.argv[1]) > float(sys.argv[2]) else 1)' \
        "$value" "$c" 2>/dev/null || fail "$file: $b is $value, expected > $c" ;;
    --csv-column)
      values=$("$PYTHON" -c '
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1], newline="")))
if rows and sys.argv[2] not in rows[0]:
    sys.exit("no column " + sys.argv[2])
print(",".join(row[sys.argv[2]] for row in rows))
' "$file" "$b") || { fail "$file: no column $b"; continue; }
      [ "$values" = "$c" ] || fail "$file: column $b is '${values:0:200}', expected '$c'" ;;
  esac
done
exit $failed
