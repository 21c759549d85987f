#!/usr/bin/env bash
# check_report.sh HTML KIND [EVENT]: HTML is a report of KIND (simulate, compare, cwu, robot) as
# docs/report-format.md lays it out: the blocks in order, DATA `cdprsim-report/1` with runs, no
# web address outside XML namespaces, and (if EVENT is given) an event interval of that kind.
set -u
html=$1 kind=$2 event=${3:-}
[ -s "$html" ] || { echo "check_report.sh: $html is missing or empty" >&2; exit 1; }
/usr/bin/python3 - "$html" "$kind" "$event" <<'PY'
import json, re, sys
path, kind, event = sys.argv[1:4]
text = open(path, encoding="utf-8").read()
errors = []
if not text.startswith("<!doctype html>"):
    errors.append("does not start with <!doctype html>")
order = ['<style>', 'id="cdpr-app"', 'id="cdpr-data"', 'id="cdpr-licenses"', '<script>']
positions = [text.find(s) for s in order]
if -1 in positions or positions != sorted(positions):
    errors.append("blocks missing or out of order: %s" % positions)
m = re.search(r'<script type="application/json" id="cdpr-data">(.*?)</script>', text, re.S)
data = json.loads(m.group(1)) if m else {}
if data.get("format") != "cdprsim-report/1":
    errors.append("format is %r" % data.get("format"))
if data.get("kind") != kind:
    errors.append("kind is %r, expected %r" % (data.get("kind"), kind))
runs = data.get("runs") or []
if not runs:
    errors.append("no runs")
for run in runs:
    lengths = {len(c) for c in run["data"]}
    if len(run["data"]) != len(run["columns"]) or len(lengths) != 1:
        errors.append("run %s: data is not one equal-length array per column" % run["name"])
    if kind == "cwu" and run.get("winch") is None:
        errors.append("cwu run without winch")
    if kind != "cwu" and not (run.get("geometry") or {}).get("segments"):
        errors.append("run %s without geometry segments" % run["name"])
    if kind == "robot":
        # the body view's data: the carrier's points and the pose columns that place them
        geometry = run.get("geometry") or {}
        body = geometry.get("body") or {}
        for key in ("center_of_mass", "orientation_columns", "camera_columns", "camera_reference_columns"):
            if key not in body:
                errors.append("run %s: geometry.body without %s" % (run["name"], key))
        for c in body.get("orientation_columns", []) + body.get("camera_columns", []):
            if c not in run["columns"]:
                errors.append("run %s: body column %s is not a column" % (run["name"], c))
        for seg in geometry.get("segments", []):
            if len(seg.get("attachment", [])) != 3 or seg.get("tension_column") not in run["columns"]:
                errors.append("run %s: cable %s without attachment or force column" % (run["name"], seg.get("name")))
if event and not any(e["kind"] == event for r in runs for e in r["events"]):
    errors.append("no %s event interval" % event)
for url in re.findall(r"https?://[^\s\"')]+", text):
    if not url.startswith("http://www.w3.org/"):
        errors.append("web address " + url)
        break
if "cdpr-licenses" in text and "MIT License" not in text:
    errors.append("no uPlot licence text")
for e in errors:
    print("check_report.sh: %s: %s" % (path, e), file=sys.stderr)
sys.exit(1 if errors else 0)
PY
