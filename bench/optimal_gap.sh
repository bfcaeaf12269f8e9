#!/usr/bin/env bash
# The gap to the time-optimal reference (docs/optimal.md): flies the six Table III primitives and
# the rectangle with bangbang, bangbang-comp and pid (lockstep, composed, each scenario's seed),
# solves each under both model levels at the scenarios' guidance tilt limit, writes the rectangle
# with the suggested speeds and flies it too, then prints the Markdown tables of docs/optimal.md.
#   bench/optimal_gap.sh [BUILD_DIR] [WORK_DIR]    (DDS domain SWIFTLET_OPTIMAL_DOMAIN, default 110)
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
work="${2:-$(mktemp -d /tmp/swiftlet-optimal-gap.XXXXXX)}"
domain="${SWIFTLET_OPTIMAL_DOMAIN:-110}"
swiftlet="$build/bin/swiftlet"
vehicle="$root/deploy/vehicles/bebop.yaml"
# The scenarios' guidance flies at the tilt of deploy/params/guidance_indoor.yaml.
tilt="$(awk '/max_tilt_deg:/ {print $2; exit}' "$root/deploy/params/guidance_indoor.yaml")"
primitives="forward backward sideways forward-up forward-down forward-sideways"
controllers="bangbang bangbang-comp pid"
mkdir -p "$work"
echo "work directory: $work (tilt limit $tilt deg)" >&2

fly() {  # scenario-file out-dir controller; a finished run directory is kept (lockstep: the same run)
  [ -f "$2/metrics.json" ] && return 0
  "$swiftlet" launch "$1" --lockstep --compose --controller "$3" --domain "$domain" --quiet --no-report --out "$2" \
    >"$2.log" 2>&1 || { echo "launch $1 $3 failed: $2.log" >&2; exit 1; }
}

for s in $primitives rectangle; do
  for c in $controllers; do fly "$root/deploy/scenarios/$s.yaml" "$work/fly-$s-$c" "$c"; done
  for level in point-mass rigid-body; do
    /usr/bin/time -f "%e" -o "$work/opt-$s-$level.wall" \
      "$swiftlet" optimal --vehicle "$vehicle" --level "$level" --max-tilt-deg "$tilt" \
      --flightplan "$root/deploy/flightplans/$s.yaml" --out "$work/opt-$s-$level.json"
  done
done
for level in point-mass rigid-body; do
  "$swiftlet" optimal --vehicle "$vehicle" --level "$level" --max-tilt-deg "$tilt" \
    --suggest-speeds "$root/deploy/flightplans/rectangle.yaml" --plan-out "$work/rectangle-$level.yaml" \
    --out "$work/suggest-$level.json"
  sed "s#^flightplan: .*#flightplan: $work/rectangle-$level.yaml#" "$root/deploy/scenarios/rectangle.yaml" \
    >"$work/rectangle-$level-scenario.yaml"
  for c in $controllers; do fly "$work/rectangle-$level-scenario.yaml" "$work/fly-suggested-$level-$c" "$c"; done
done

python3 - "$work" "$primitives" "$controllers" <<'EOF'
import json, sys
work, primitives, controllers = sys.argv[1], sys.argv[2].split(), sys.argv[3].split()
load = lambda p: json.load(open(f"{work}/{p}"))
levels = ["point-mass", "rigid-body"]

def leg(run, frm, to):
    return [l for l in load(f"{run}/metrics.json")["legs"] if l["from"] == frm and l["to"] == to][0]

def last_lap(run):
    return load(f"{run}/metrics.json")["laps"][-1]["lap_time_s"]

print("| primitive | optimum (a) s | optimum (b) s | " + " | ".join(f"{c} s (/a, /b; velocity error)" for c in controllers) + " |")
print("|---|---|---|" + "---|" * len(controllers))
for s in primitives:
    opt = [load(f"opt-{s}-{l}.json")["min_time_s"] for l in levels]
    cells = []
    for c in controllers:
        l = leg(f"fly-{s}-{c}", 0, 1)
        t = l["time_of_arrival_s"]
        cells.append(f"{t:.3f} ({t/opt[0]:.2f}, {t/opt[1]:.2f}; {l['velocity_error_mps']:.2f} m/s)")
    print(f"| {s} | {opt[0]:.3f} | {opt[1]:.3f} | " + " | ".join(cells) + " |")
print()
opt = [load(f"opt-rectangle-{l}.json")["min_time_s"] for l in levels]
print("| rectangle, last lap | optimum (a) s | optimum (b) s | " + " | ".join(f"{c} s (/a, /b)" for c in controllers) + " |")
print("|---|---|---|" + "---|" * len(controllers))
for label, prefix in [("hand-chosen 2 m/s", "fly-rectangle"), ("suggested (a)", "fly-suggested-point-mass"),
                      ("suggested (b)", "fly-suggested-rigid-body")]:
    cells = []
    for c in controllers:
        t = last_lap(f"{prefix}-{c}")
        cells.append(f"{t:.3f} ({t/opt[0]:.2f}, {t/opt[1]:.2f})")
    print(f"| {label} | {opt[0]:.3f} | {opt[1]:.3f} | " + " | ".join(cells) + " |")
print()
for l in levels:
    j = load(f"suggest-{l}.json")
    print(f"suggested speeds ({l}): {j['suggested_speeds_mps']}, optimal lap {j['min_time_s']:.3f} s, "
          f"leg times {[round(x, 3) for x in j['leg_times_s']]}")
walls = {f"{s} {l}": open(f"{work}/opt-{s}-{l}.wall").read().split()[-1] for s in primitives + ["rectangle"] for l in levels}
print("solve wall times (s):", walls)
EOF
