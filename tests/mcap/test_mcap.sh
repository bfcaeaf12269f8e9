#!/usr/bin/env bash
# `swiftlet export --mcap` checked by readers that are not swiftlet's (check_mcap.mjs: @mcap/core
# and Foxglove's omgidl libraries, installed by ./swiftlet's setup into tests/mcap/node_modules).
# usage: test_mcap.sh SWIFTLET_CLI OUT_DIR CASE DOMAIN_A [DOMAIN_B]
#   rectangle  two lockstep 3-lap rectangle runs with record.mcap: true; launch's recording.mcap
#              files are byte-identical, equal to `export --mcap`, and agree with the CSV export;
#              `import` of the file and a new export give it back byte for byte
#   failover   a lockstep failover run (two guidance writers on one topic) agrees with its CSVs
#   bad-input  no recording, a truncated recording, an undecodable sample: non-zero exit, a
#              message naming what and how many, and no file a reader rejects; and a recording
#              of an earlier recorder (no source_ns) exports whole
# Exits 77 (skipped, with the reason) when node or the Node packages are missing.
set -euo pipefail
cli="$1"; out="$2"; case_="$3"; da="$4"; db="${5:-}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"

command -v node >/dev/null || { echo "SKIP: node is not installed (Debian package nodejs; ./swiftlet install adds it)"; exit 77; }
[ -d "$here/node_modules/@mcap/core" ] && [ -d "$here/node_modules/@foxglove/omgidl-serialization" ] \
  || { echo "SKIP: tests/mcap/node_modules is missing (./swiftlet install runs npm ci there when npm exists)"; exit 77; }
check() { node "$here/check_mcap.mjs" "$@"; }

rm -rf "$out"
mkdir -p "$out"

launch() {  # launch NAME SCENARIO DOMAIN [ARGS...] (--compose is faster; a kill fault needs processes)
  local name="$1" scenario="$2" domain="$3"; shift 3
  "$cli" launch "$scenario" --lockstep --quiet --seed 7 --domain "$domain" --out "$out/$name" "$@" \
    >"$out/$name.log" 2>&1
}

case "$case_" in
  rectangle)
    scenario="$out/rectangle-mcap.yaml"
    { cat "$root/deploy/scenarios/rectangle.yaml"; printf 'record:\n  mcap: true\n'; } >"$scenario"
    launch a "$scenario" "$da" --compose & a=$!
    launch b "$scenario" "$db" --compose & b=$!
    wait $a || { cat "$out/a.log"; exit 1; }
    wait $b || { cat "$out/b.log"; exit 1; }
    for r in a b; do [ -s "$out/$r/recording.mcap" ] || { echo "launch wrote no $r/recording.mcap"; cat "$out/$r.log"; exit 1; }; done
    cmp "$out/a/recording.mcap" "$out/b/recording.mcap" || { echo "two lockstep runs gave different MCAP files"; exit 1; }
    echo "rectangle: launch's recording.mcap of two lockstep runs byte-identical ($(wc -c <"$out/a/recording.mcap") bytes)"
    "$cli" export "$out/a" --mcap "$out/a/export.mcap"
    "$cli" export "$out/a" --csv "$out/a/csv"
    cmp "$out/a/recording.mcap" "$out/a/export.mcap" || { echo "export --mcap differs from launch's recording.mcap"; exit 1; }
    check "$out/a/export.mcap" "$out/a/csv" --layout "$root/deploy/foxglove/swiftlet-layout.json"
    # The other way: import gives a recording whose export is the same file, byte for byte.
    "$cli" import "$out/a/export.mcap" --out "$out/imported"
    "$cli" export "$out/imported" --mcap "$out/imported/again.mcap"
    cmp "$out/a/export.mcap" "$out/imported/again.mcap" || { echo "import then export differs from the export"; exit 1; }
    echo "rectangle: import then export gives the exported file back byte for byte"
    ;;
  failover)
    launch f "$root/deploy/scenarios/failover.yaml" "$da" || { cat "$out/f.log"; exit 1; }
    "$cli" export "$out/f" --mcap "$out/f/run.mcap" --csv "$out/f/csv"
    check "$out/f/run.mcap" "$out/f/csv" --writers guidance/status=2 --writers guidance/attitude_setpoint=2
    ;;
  bad-input)
    launch r "$root/deploy/scenarios/forward.yaml" "$da" --compose || { cat "$out/r.log"; exit 1; }
    expect_fail() {  # expect_fail NAME WANTED_TEXT ARGS...: non-zero status and WANTED_TEXT in stderr
      local name="$1" wanted="$2"; shift 2
      local rc=0
      "$cli" export "$@" >"$out/$name.out" 2>"$out/$name.err" || rc=$?
      [ "$rc" -ne 0 ] || { echo "$name: export exited 0"; cat "$out/$name.err"; exit 1; }
      grep -qF -- "$wanted" "$out/$name.err" || { echo "$name: no '$wanted' in:"; cat "$out/$name.err"; exit 1; }
      echo "$name: status $rc: $(head -1 "$out/$name.err")"
    }
    # 1. A directory without a recording: status 2, no file.
    mkdir -p "$out/empty"
    expect_fail no-recording "no recording" "$out/empty" --mcap "$out/empty/x.mcap"
    [ ! -e "$out/empty/x.mcap" ] && [ ! -e "$out/empty/x.mcap.partial" ] || { echo "no-recording: a file was written"; exit 1; }
    # 2. A sample whose bytes do not deserialize (its CDR cut to 6 bytes): the file lacks just it.
    mkdir -p "$out/bad-sample"
    cp "$out/r/recording.sqlite" "$out/bad-sample/"
    python3 - "$out/bad-sample/recording.sqlite" <<'EOF'
import sqlite3, sys
db = sqlite3.connect(sys.argv[1])
db.execute("UPDATE samples SET data = substr(data, 1, 6) WHERE id IN (SELECT id FROM samples WHERE topic = 'estimator/state' ORDER BY id LIMIT 3)")
db.commit()
EOF
    expect_fail bad-sample "estimator/state: 3 of" "$out/bad-sample" --mcap "$out/bad-sample/run.mcap"
    check "$out/bad-sample/run.mcap"
    # 3. A recording cut short (its last tenth lost): the samples on the pages present, in a file
    #    a reader accepts.
    mkdir -p "$out/truncated"
    size=$(wc -c <"$out/r/recording.sqlite")
    head -c $((size * 9 / 10)) "$out/r/recording.sqlite" >"$out/truncated/recording.sqlite"
    expect_fail truncated "cut short" "$out/truncated" --mcap "$out/truncated/run.mcap"
    grep -F "could be read from the pages present" "$out/truncated.err"
    [ -s "$out/truncated/run.mcap" ] || { echo "truncated: no file written"; exit 1; }
    [ ! -e "$out/truncated/run.mcap.partial" ] || { echo "truncated: a .partial file was left"; exit 1; }
    check "$out/truncated/run.mcap"
    # 4. A recording from before the samples had source_ns (an earlier recorder): exported whole.
    mkdir -p "$out/old"
    cp "$out/r/recording.sqlite" "$out/old/"
    python3 -c 'import sqlite3, sys; db = sqlite3.connect(sys.argv[1]); db.execute("ALTER TABLE samples DROP COLUMN source_ns"); db.commit()' \
      "$out/old/recording.sqlite"
    "$cli" export "$out/old" --mcap "$out/old/run.mcap" --csv "$out/old/csv"
    check "$out/old/run.mcap" "$out/old/csv"
    # 5. Import of a file that is not MCAP, and of an MCAP file cut short: status 2, nothing written.
    "$cli" export "$out/r" --mcap "$out/r/run.mcap"
    head -c 5000 "$out/r/run.mcap" >"$out/cut.mcap"
    rc=0; "$cli" import "$out/cut.mcap" --out "$out/imp-cut" 2>"$out/imp-cut.err" || rc=$?
    [ "$rc" -eq 2 ] && grep -qF "cut short" "$out/imp-cut.err" && [ ! -e "$out/imp-cut/recording.sqlite" ] \
      || { echo "import of a cut MCAP file: status $rc"; cat "$out/imp-cut.err"; exit 1; }
    echo "import cut: status 2: $(head -1 "$out/imp-cut.err")"
    rc=0; "$cli" import "$out/r/recording.sqlite" --out "$out/imp-sqlite" 2>"$out/imp-sqlite.err" || rc=$?
    [ "$rc" -eq 2 ] && grep -qF "not an MCAP file" "$out/imp-sqlite.err" || { echo "import of a non-MCAP file: status $rc"; exit 1; }
    echo "import not-mcap: status 2: $(head -1 "$out/imp-sqlite.err")"
    # 6. A scenario's record: key takes mcap: true or false, nothing else.
    printf 'flightplan: flightplans/forward.yaml\nrecord: {mcap: sometimes}\n' >"$out/bad-record.yaml"
    printf 'flightplan: flightplans/forward.yaml\nrecord: {csv: true}\n' >"$out/bad-record-key.yaml"
    for f in bad-record bad-record-key; do
      rc=0; "$cli" launch "$out/$f.yaml" --quiet --domain "$da" --out "$out/$f" >"$out/$f.log" 2>&1 || rc=$?
      [ "$rc" -eq 2 ] && grep -qE "must be true or false|unknown key 'csv'; known keys: mcap" "$out/$f.log" \
        || { echo "$f: status $rc"; cat "$out/$f.log"; exit 1; }
      echo "$f: status 2: $(head -1 "$out/$f.log")"
    done
    # 7. Not a database at all.
    mkdir -p "$out/garbage"
    head -c 4096 /dev/urandom >"$out/garbage/recording.sqlite"
    expect_fail garbage "recording.sqlite" "$out/garbage" --mcap "$out/garbage/run.mcap"
    if [ -e "$out/garbage/run.mcap" ]; then check "$out/garbage/run.mcap"; fi
    ;;
  *)
    echo "unknown case $case_"; exit 2 ;;
esac
