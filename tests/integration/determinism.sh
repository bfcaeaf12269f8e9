#!/usr/bin/env bash
# Two lockstep runs of one scenario and seed must export byte-identical CSVs.
# usage: determinism.sh SWIFTLET_CLI SCENARIO OUT_DIR DOMAIN_A DOMAIN_B [ARGS_A [ARGS_B]]
# ARGS_A, ARGS_B: more launch options for run a and run b (one word each, e.g. --compose).
set -euo pipefail
cli="$1"; scenario="$2"; out="$3"; da="$4"; db="$5"
args_a=(${6:-}); args_b=(${7:-})
rm -rf "$out"
mkdir -p "$out"
"$cli" launch "$scenario" --lockstep --quiet --seed 7 --domain "$da" --out "$out/a" "${args_a[@]}" > "$out/a.log" 2>&1 &
a=$!
"$cli" launch "$scenario" --lockstep --quiet --seed 7 --domain "$db" --out "$out/b" "${args_b[@]}" > "$out/b.log" 2>&1 &
b=$!
wait $a || { cat "$out/a.log"; exit 1; }
wait $b || { cat "$out/b.log"; exit 1; }
"$cli" export "$out/a" --csv "$out/a/csv"
"$cli" export "$out/b" --csv "$out/b/csv"
n=$(ls "$out/a/csv" | wc -l)
[ "$n" -ge 8 ] || { echo "only $n CSV files exported"; exit 1; }
if diff -r -q "$out/a/csv" "$out/b/csv"; then
  echo "determinism: $n CSV files byte-identical ($(cat "$out"/a/csv/* | wc -c) bytes)"
else
  echo "determinism: the two runs differ"; exit 1
fi
