#!/usr/bin/env bash
# A secured real-time launch in which one component is never heard from on its first start, as
# when Debian's Fast DDS 2.9 loses the DDS-Security handshake between it and the launcher for
# good (docs/security.md, Known limit). The launcher restarts it once, 10 s after the first start,
# and the flight completes; the recording's events name the restart.
# The silent component is a stand-in for swiftlet_mocap in a copy of the bin directory: on its
# first start it only sleeps, started again it is the real mocap.
# usage: secure_restart.sh BIN_DIR SCENARIO OUT_DIR DOMAIN
set -uo pipefail
bin="$1"; scenario="$2"; out="$3"; domain="$4"
source "$(dirname "$0")/checks.sh"
unset SWIFTLET_KEYSTORE
rm -rf "$out"; mkdir -p "$out/bin"
for exe in "$bin"/swiftlet_*; do ln -s "$exe" "$out/bin/"; done
rm "$out/bin/swiftlet_mocap"
# A hard link (or a copy): the launcher starts the components it finds next to itself.
ln "$bin/swiftlet" "$out/bin/swiftlet" 2>/dev/null || cp "$bin/swiftlet" "$out/bin/swiftlet"
cat > "$out/bin/swiftlet_mocap" <<STANDIN
#!/usr/bin/env bash
[ -e "$out/mocap-started" ] && exec "$bin/swiftlet_mocap" "\$@"
: > "$out/mocap-started"
exec sleep 600
STANDIN
chmod +x "$out/bin/swiftlet_mocap"
cli="$out/bin/swiftlet"

"$cli" keys create "$out/ks" --scenario "$scenario" > "$out/keys.log" 2>&1 || { cat "$out/keys.log"; exit 1; }
"$cli" launch "$scenario" --realtime --no-report --domain "$domain" --out "$out/run" --secure "$out/ks" \
  > "$out/launch.log" 2>&1
rc=$?
# kind<TAB>detail of every launcher event in the recording
python3 - "$out/run/recording.sqlite" > "$out/events.txt" <<'PY'
import sqlite3, sys
for kind, detail in sqlite3.connect(sys.argv[1]).execute("select kind, detail from events order by id"):
    print(f"{kind}\t{detail}")
PY
check "the flight completes after the restart (launch exit $rc)" test $rc -eq 0
# Another pair may have lost its handshake as well (then named in the same reason) and be
# restarted beside the mocap.
check "the events name the restart and why" grep -qP \
  '^restart\tmocap: 10 s after a secured start: (.*, )?mocap not heard from(, .*)? \(a lost DDS-Security handshake\)$' \
  "$out/events.txt"
discovered=$(grep -oP '^discovered\t.* \K[0-9.]+(?= s after)' "$out/events.txt")
check "every component heard from more than 10 s after the first start (${discovered:-none} s)" \
  python3 -c "import sys; sys.exit(not float(sys.argv[1]) > 10)" "${discovered:-0}"
[ "$failed" -eq 0 ] || { tail -20 "$out/launch.log"; cat "$out/events.txt"; }
finish "security.restart_unheard"
