#!/usr/bin/env bash
# sweep --jobs, --emit and --collect through the command line, on composed lockstep runs of a
# primitive (2 drag scales x 2 controllers):
# - --jobs 1 and --jobs 2 write the same sweep.md and sweep.csv;
# - --emit writes a job list that GNU parallel runs here, and a Slurm array script that is valid
#   bash, has one task per run and runs, for a task, that run's line of the job list;
# - --collect tabulates the runs GNU parallel flew as --jobs did, and names missing and failed runs.
# usage: sweep_jobs.sh SWIFTLET_CLI SOURCE_DIR OUT_DIR BASE_DOMAIN (uses BASE_DOMAIN .. +4)
set -uo pipefail
cli="$1"; src="$2"; out="$3"; domain="$4"
rm -rf "$out"; mkdir -p "$out"
source "$(dirname "$0")/checks.sh"
sweep=("$cli" sweep "$src/deploy/scenarios/forward.yaml" --param guidance.guidance.model.drag_scale=1,2
  --controller bangbang --controller pid --compose --metric "legs[-1].time_of_arrival_s")
rows() { grep -c -E "$1" "$2" 2>/dev/null || true; }

# --jobs 1 and --jobs 2: the same tables.
"${sweep[@]}" --jobs 1 --domain "$domain" --out "$out/jobs1" >"$out/jobs1.log" 2>&1
rc=$?
check "--jobs 1: exit 0 (got $rc; $out/jobs1.log)" test "$rc" -eq 0
"${sweep[@]}" --jobs 2 --domain "$((domain + 1))" --out "$out/jobs2" >"$out/jobs2.log" 2>&1
rc=$?
check "--jobs 2: exit 0 (got $rc; $out/jobs2.log)" test "$rc" -eq 0
check "--jobs 2: four completed rows" test "$(rows '^(1|2),(bangbang|pid),1,1,[0-9.]+$' "$out/jobs2/sweep.csv")" -eq 4
check "--jobs 2: one progress line per run" test "$(rows '^sweep: [1-4]/4 runs done, 0 failed, ' "$out/jobs2.log")" -eq 4
check "--jobs 2: the domains of both slots" grep -q "on DDS domains $((domain + 1))-$((domain + 2))" "$out/jobs2.log"
check "--jobs 1 and 2: the same sweep.csv" cmp "$out/jobs1/sweep.csv" "$out/jobs2/sweep.csv"
check "--jobs 1 and 2: the same sweep.md" cmp "$out/jobs1/sweep.md" "$out/jobs2/sweep.md"
check "--jobs 2: a PNG" bash -c "head -c 8 '$out/jobs2/sweep.png' | od -An -c | grep -q 'P   N   G'"

# --emit: the job list and the Slurm array; nothing flown.
emit="$out/emit"
"${sweep[@]}" --emit "$emit" >"$out/emit.log" 2>&1
rc=$?
check "--emit: exit 0 (got $rc; $out/emit.log)" test "$rc" -eq 0
check "--emit: four jobs" test "$(wc -l <"$emit/jobs.txt")" -eq 4
check "--emit: no run flown" test "$(ls -d "$emit"/run-*/ 2>/dev/null | wc -l)" -eq 0
check "slurm.sh: valid bash" bash -n "$emit/slurm.sh"
check "slurm.sh: an array of four tasks" grep -qx '#SBATCH --array=0-3' "$emit/slurm.sh"
same_command() {  # task: slurm.sh's command for it is the job list's line task+1
  local a b
  eval "a=($(sed -n "$(($1 + 1))p" "$emit/jobs.txt"))"
  eval "b=($(SLURM_ARRAY_TASK_ID="$1" SWIFTLET_DRY_RUN=1 bash "$emit/slurm.sh"))"
  [ "${#a[@]}" -gt 5 ] && [ "${a[*]}" = "${b[*]}" ] && [ "${a[1]}" = launch ] && [ "${a[-1]}" != "" ]
}
for t in 0 3; do check "slurm.sh: task $t runs line $((t + 1)) of jobs.txt" same_command "$t"; done
check "slurm.sh: task 4 is no run" bash -c "! SLURM_ARRAY_TASK_ID=4 SWIFTLET_DRY_RUN=1 bash '$emit/slurm.sh' 2>/dev/null"

# GNU parallel runs the job list, each slot on its own domain; --collect tabulates it.
parallel --jobs 2 "SWIFTLET_DOMAIN=\$(($domain + 2 + {%})) sh -c {}" :::: "$emit/jobs.txt" >"$out/parallel.log" 2>&1
rc=$?
check "parallel: exit 0 (got $rc; $out/parallel.log)" test "$rc" -eq 0
"$cli" sweep --collect "$emit" >"$out/collect.log" 2>&1
rc=$?
check "--collect: exit 0 (got $rc; $out/collect.log)" test "$rc" -eq 0
check "--collect: the table of --jobs 2" cmp "$out/jobs2/sweep.csv" "$emit/sweep.csv"
check "--collect: a PNG" bash -c "head -c 8 '$emit/sweep.png' | od -An -c | grep -q 'P   N   G'"

# --collect names what did not complete.
rm "$emit/run-1/metrics.json"
sed -i 's/"outcome": *"completed"/"outcome": "aborted"/' "$emit/run-2/metrics.json"
"$cli" sweep --collect "$emit" >"$out/collect2.log" 2>&1
rc=$?
check "--collect: exit 1 with runs missing or failed (got $rc)" test "$rc" -eq 1
check "--collect: names the missing run" grep -q '^sweep: missing: run-1: ' "$out/collect2.log"
check "--collect: names the failed run" grep -q '^sweep: failed: run-2: aborted$' "$out/collect2.log"
check "--collect: counts them" grep -q '^sweep: 2 of 4 runs completed, 1 failed, 1 missing$' "$out/collect2.log"
check "--collect: the failed run's row has none completed" test "$(rows '^(1|2),(bangbang|pid),1,0,' "$emit/sweep.csv")" -eq 2

finish sweep_jobs
