#!/usr/bin/env bash
# The install step of ./swiftlet against stand-ins on PATH: dpkg-query, apt-get, apt-cache, id and
# sudo are scripts that record their arguments, so that the script's behaviour on a fresh machine
# (some packages missing, dpkg-query exiting 1 as the real one does) is checked without touching
# the system. Usage: test_install.sh [path/to/swiftlet]; prints "N passed, M failed".
set -u

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
script="${1:-$here/../../swiftlet}"
script="$(cd "$(dirname "$script")" && pwd)/$(basename "$script")"
packages_file="$(dirname "$script")/deploy/debian-packages.txt"
mapfile -t wanted < <(sed -e 's/#.*//' -e 's/[[:space:]]//g' "$packages_file" | grep -v '^$')
[ ${#wanted[@]} -ge 4 ] || { echo "fewer than 4 packages in $packages_file"; exit 1; }

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
passed=0
failed=0

# A PATH holding only the stand-ins and the few real tools the script uses, so that no real
# apt-get, dpkg-query or sudo can be reached.
make_path() {
  local case_dir="$1"
  mkdir -p "$case_dir/bin"
  local tool
  for tool in bash env awk grep sed cat dirname basename nproc mkdir rm printf tr sort uniq head wc; do
    local real
    real="$(command -v "$tool")" && ln -sf "$real" "$case_dir/bin/$tool"
  done
}

# Stand-ins. State lives in $STATE: installed.txt (one package a line), calls.txt (one call a line),
# unknown.txt (packages the apt sources lack). Behaviour switches: $STATE/fail-update, fail-install.
write_stand_ins() {
  local bin="$1/bin"
  cat >"$bin/dpkg-query" <<'EOF'
#!/usr/bin/env bash
# Like dpkg-query -W -f='${Package} ${db:Status-Abbrev}\n' PKG...: a line per known package,
# "no packages found" on stderr and status 1 for any unknown one.
echo "dpkg-query $*" >>"$STATE/calls.txt"
format="${2#-f=}"
shift 2
rc=0
for p in "$@"; do
  if grep -qx -- "$p" "$STATE/installed.txt"; then
    line="${format//'${Package}'/$p}"
    line="${line//'${Status}'/install ok installed}"
    line="${line//'${db:Status-Abbrev}'/ii }"
    printf "${line//%/%%}"
  else
    echo "dpkg-query: no packages found matching $p" >&2
    rc=1
  fi
done
exit $rc
EOF
  cat >"$bin/apt-get" <<'EOF'
#!/usr/bin/env bash
echo "apt-get $*" >>"$STATE/calls.txt"
case "$1" in
  update) [ -e "$STATE/fail-update" ] && { echo "E: Could not resolve the mirror"; exit 100; }; exit 0 ;;
  install)
    [ -e "$STATE/fail-install" ] && { echo "E: Sub-process /usr/bin/dpkg returned an error code (1)"; exit 100; }
    for a in "$@"; do case "$a" in install|-*) ;; *) echo "Setting up $a (1.0) ..."; echo "$a" >>"$STATE/installed.txt" ;; esac; done
    exit 0 ;;
esac
exit 0
EOF
  cat >"$bin/apt-cache" <<'EOF'
#!/usr/bin/env bash
echo "apt-cache $*" >>"$STATE/calls.txt"
p="${*: -1}"
grep -qx -- "$p" "$STATE/unknown.txt" && { echo "E: No packages found" >&2; exit 100; }
echo "Package: $p"
EOF
  cat >"$bin/id" <<'EOF'
#!/usr/bin/env bash
echo "${FAKE_UID:-0}"
EOF
  chmod +x "$bin"/dpkg-query "$bin"/apt-get "$bin"/apt-cache "$bin"/id
}

# prepare NAME INSTALLED_COUNT: a case directory with the first INSTALLED_COUNT wanted packages
# installed. run_script then runs `swiftlet install` there and leaves its status in $rc, its output
# in $out and the stand-ins' calls in $calls.
prepare() {
  case_dir="$work/$1"
  export STATE="$case_dir/state"
  mkdir -p "$STATE"
  : >"$STATE/calls.txt"
  : >"$STATE/unknown.txt"
  printf '%s\n' "${wanted[@]:0:$2}" >"$STATE/installed.txt"
  make_path "$case_dir"
  write_stand_ins "$case_dir"
}

run_script() {
  out="$(PATH="$case_dir/bin" FAKE_UID="${FAKE_UID:-0}" bash "$script" install 2>&1)"
  rc=$?
  calls="$(cat "$STATE/calls.txt")"
}

check() {
  local what="$1"; shift
  if "$@"; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "FAILED: $what"
    echo "  status: $rc"
    echo "  output:"; sed 's/^/    /' <<<"$out"
    echo "  calls:"; sed 's/^/    /' <<<"$calls"
  fi
}

has() { grep -qF -- "$1" <<<"$2"; }
lacks() { ! grep -qF -- "$1" <<<"$2"; }

n=${#wanted[@]}
expected_missing="${wanted[*]:$((n - 3))}"

# 1. A fresh machine: the last three wanted packages are missing.
prepare missing_three $((n - 3)); run_script
check "missing packages: status 0" test "$rc" -eq 0
check "missing packages: apt-get update is called" has "apt-get update" "$calls"
check "missing packages: apt-get installs exactly the missing ones" \
  has "apt-get install -y -q --no-install-recommends $expected_missing" "$calls"
check "missing packages: the output counts and names them" has "installing 3 missing Debian packages: $expected_missing" "$out"
check "missing packages: the output says it finished" has "every Debian package swiftlet needs is present" "$out"

# 2. Nothing missing: no apt-get at all.
prepare all_installed "$n"; run_script
check "all installed: status 0" test "$rc" -eq 0
check "all installed: apt-get is not called" lacks "apt-get" "$calls"
check "all installed: says so" has "are installed" "$out"

# 3. apt-get install fails.
prepare install_fails $((n - 2))
touch "$STATE/fail-install"
run_script
check "install fails: non-zero status" test "$rc" -ne 0
check "install fails: apt's error is shown" has "E: Sub-process /usr/bin/dpkg returned an error code" "$out"
check "install fails: the script says what failed" has "apt-get install failed" "$out"

# 4. apt-get update fails.
prepare update_fails $((n - 1))
touch "$STATE/fail-update"
run_script
check "update fails: non-zero status" test "$rc" -ne 0
check "update fails: the script says what failed" has "apt-get update failed" "$out"
check "update fails: nothing is installed" lacks "apt-get install" "$calls"

# 5. A package the apt sources do not have.
prepare unknown_package $((n - 2))
echo "${wanted[$((n - 1))]}" >"$STATE/unknown.txt"
run_script
check "unknown package: non-zero status" test "$rc" -ne 0
check "unknown package: named" has "have no package ${wanted[$((n - 1))]}" "$out"
check "unknown package: nothing is installed" lacks "apt-get install" "$calls"

# 6. Not root, and no sudo on PATH.
prepare not_root $((n - 1))
FAKE_UID=1000 run_script
check "not root: non-zero status" test "$rc" -ne 0
check "not root: says why and what to run" has "not root and has no sudo" "$out"
check "not root: apt-get is not called" lacks "apt-get" "$calls"

# 7. Not root, with sudo: every apt-get goes through it.
prepare with_sudo $((n - 1))
cat >"$case_dir/bin/sudo" <<'EOF'
#!/usr/bin/env bash
echo "sudo $*" >>"$STATE/calls.txt"
exec "$@"
EOF
chmod +x "$case_dir/bin/sudo"
FAKE_UID=1000 run_script
check "sudo: status 0" test "$rc" -eq 0
check "sudo: apt-get install goes through sudo" has "sudo apt-get install -y -q --no-install-recommends ${wanted[$((n - 1))]}" "$calls"

# 8. ./swiftlet test on a machine whose /dev/shm is Docker's default 64 MB: refused before the
# build (no cmake is on this PATH, so a build would fail with another message), with the fix named.
prepare small_shm "$n"
cat >"$case_dir/bin/df" <<'EOF'
#!/usr/bin/env bash
echo "Filesystem 1048576-blocks Used Available Capacity Mounted on"
echo "shm 64 0 64 0% /dev/shm"
EOF
chmod +x "$case_dir/bin/df"
out="$(PATH="$case_dir/bin" bash "$script" test 2>&1)"; rc=$?
check "small /dev/shm: non-zero status" test "$rc" -ne 0
check "small /dev/shm: says how much it has and how to grow it" has "/dev/shm has 64 MB free" "$out"
check "small /dev/shm: names Docker's option" has "--shm-size=2g" "$out"
check "small /dev/shm: stops before the build" lacks "building" "$out"

# 9. node without npm (Debian 12 packages npm apart from nodejs): Debian's npm is installed.
prepare node_without_npm "$n"
printf '#!/usr/bin/env bash\necho "node $*" >>"$STATE/calls.txt"\n' >"$case_dir/bin/node"
chmod +x "$case_dir/bin/node"
run_script
check "node without npm: status 0" test "$rc" -eq 0
check "node without npm: says why" has "node came without npm" "$out"
check "node without npm: apt-get installs npm" has "apt-get install -y -q --no-install-recommends npm" "$calls"

# 10. node with its own npm (NodeSource's nodejs): no apt-get; npm ci in tests/mcap, whose failure
#    (the stand-in fails, so the real tree is not touched) is a warning, not an error.
prepare node_with_npm "$n"
printf '#!/usr/bin/env bash\necho "node $*" >>"$STATE/calls.txt"\n' >"$case_dir/bin/node"
printf '#!/usr/bin/env bash\necho "npm $*" >>"$STATE/calls.txt"\nexit 1\n' >"$case_dir/bin/npm"
chmod +x "$case_dir/bin/node" "$case_dir/bin/npm"
run_script
check "node with npm: status 0" test "$rc" -eq 0
check "node with npm: apt-get is not called" lacks "apt-get" "$calls"
check "node with npm: the Node packages are installed or npm ci is tried" has "tests/mcap" "$out"

# 11. No node at all: the mcap tests will be skipped, and nothing fails.
prepare no_node "$n"; run_script
check "no node: status 0" test "$rc" -eq 0
check "no node: says the mcap tests will be skipped" has "mcap.* tests" "$out"

echo "install: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
