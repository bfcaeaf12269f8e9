#!/usr/bin/env bash
# folders.py (./swiftlet coverage's per-folder table) on a gcovr summary with known counts.
set -euo pipefail
script="$1"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
cat >"$tmp/summary.json" <<'JSON'
{"files": [
  {"filename": "components/guidance/switching.cpp", "line_covered": 95, "line_total": 100},
  {"filename": "components/plant/plant_node.cpp", "line_covered": 5, "line_total": 20},
  {"filename": "sim/plant.cpp", "line_covered": 50, "line_total": 50},
  {"filename": "common/dds_node.cpp", "line_covered": 79, "line_total": 100},
  {"filename": "tools/report/metrics.cpp", "line_covered": 9, "line_total": 10},
  {"filename": "tools/sim_harness.cpp", "line_covered": 1, "line_total": 10},
  {"filename": "tests/common/test_executor.cpp", "line_covered": 1, "line_total": 1000},
  {"filename": "build/idl/MocapPose.cxx", "line_covered": 0, "line_total": 1000}
]}
JSON
python3 "$script" "$tmp/summary.json" /src "$tmp/out.md" >"$tmp/stdout"
expect() { grep -qF -- "$1" "$tmp/out.md" || { echo "missing row: $1"; cat "$tmp/out.md"; exit 1; }; }
expect "| **components/** | 100 | 120 | 83.3 | 90 % (missed) |"
expect "| components/guidance/ | 95 | 100 | 95.0 | |"
expect "| components/plant/ | 5 | 20 | 25.0 | |"
expect "| **sim/** | 50 | 50 | 100.0 | 90 % (met) |"
expect "| **common/** | 79 | 100 | 79.0 | 80 % (missed) |"
expect "| **tools/** | 10 | 20 | 50.0 | 80 % (missed) |"
expect "| tools/report/ | 9 | 10 | 90.0 | |"
! grep -q "tests\|build" "$tmp/out.md" || { echo "tests/ or build/ counted"; exit 1; }
cmp -s "$tmp/out.md" "$tmp/stdout" || { echo "stdout differs from the file"; exit 1; }
# Bad input: exit 2, naming the file.
echo "{" >"$tmp/bad.json"
if python3 "$script" "$tmp/bad.json" /src "$tmp/x.md" 2>"$tmp/err"; then echo "bad JSON accepted"; exit 1; fi
grep -q "bad.json" "$tmp/err" || { echo "error does not name the file"; cat "$tmp/err"; exit 1; }
echo ok
