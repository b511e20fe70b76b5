#!/usr/bin/env bash
# Builds and passes the tests: one strict (-Werror) release build with every test but the long
# `accuracy` runs, then one AddressSanitizer + UBSan build of the core, geodesy, io and CLI
# tests.
# GUI tests need an X display: an Xvfb is started when none is set.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
scripts/install-deps.sh

xvfb_pid=""
cleanup() { [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null || true; }
trap cleanup EXIT
# -noreset: by default the server resets when its last client leaves, and a test that connects
# during the reset fails with "could not connect to display" (xorg/xserver#1102) — with two test
# processes at a time that moment comes often enough to fail a run now and then.
if [ -z "${DISPLAY:-}" ]; then
  display=":$(( (RANDOM % 400) + 100 ))"
  Xvfb "$display" -screen 0 1280x1024x24 -nolisten tcp -noreset >/dev/null 2>&1 &
  xvfb_pid=$!
  export DISPLAY="$display"
  # Ready when its socket is there (a loaded machine takes longer than a second).
  for _ in $(seq 100); do [ -S "/tmp/.X11-unix/X${display#:}" ] && break; sleep 0.1; done
fi

echo "== strict release build, all tests"
cmake --preset release
cmake --build --preset release
ctest --preset release

echo "== address + undefined sanitizer build: core, geodesy, io and CLI tests"
cmake --preset asan
cmake --build --preset asan
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  LSAN_OPTIONS="suppressions=$root/scripts/lsan.supp" ctest --preset asan
