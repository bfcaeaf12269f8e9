# The counting the verb scripts share (verbs.sh, sweep_jobs.sh), sourced by them and never run
# alone: `check WHAT COMMAND...` runs the command and counts it; `finish NAME` prints the closing
# line "NAME: N passed, N failed" and fails when a check did.
passed=0; failed=0
check() {  # what, command...
  local what="$1"; shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAILED: $what"; fi
}
finish() {  # name
  echo "$1: $passed passed, $failed failed"
  [ "$failed" -eq 0 ]
}
