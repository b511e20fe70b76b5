#!/usr/bin/env bash
# The desktop's speed as a user feels it (issue 17, item 5), on a 6-hour 100 Hz continuous raw log
# (2.2 M rows, 158 MB, fixed seed): the first view — the milliseconds from the start of the process
# to the first frame of the raw-log view with the log's data on it, the real main window opening
# the file as `apsida LOG` does (best and median of 5 runs; the same for the 3D trajectory, the
# first tab of a first start, which waits for the processing) — and the raw log's pan and zoom
# frame times (mean, median, 95th percentile, frames per second). The output (with the date and
# the load) goes to docs/PERFORMANCE.md, "Desktop: first view and pan/zoom".
#
#   scripts/bench-desktop.sh [BUILD_DIR]     (default build/release; builds nothing)
#
# Needs apsida_desktop_bench and apsida_rss_probe (APSIDA_BUILD_BENCHMARKS=ON) in BUILD_DIR and an
# X server: $DISPLAY, else :77 (start one: Xvfb :77 -screen 0 1280x1024x24 -nolisten tcp -noreset &).
# Not part of ctest. About a minute. scripts/bench.sh is the CLI's.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build/release}"
bench="$build/tests/bench/apsida_desktop_bench"
probe="$build/tests/bench/apsida_rss_probe"
for f in "$bench" "$probe"; do
  [ -x "$f" ] || { echo "bench-desktop.sh: $f not built (cmake --build --preset release)" >&2; exit 2; }
done
export DISPLAY="${DISPLAY:-:77}"
work="$(mktemp -d "${TMPDIR:-/tmp}/apsida-bench-desktop.XXXXXX")"
trap 'rm -rf "$work"' EXIT
six="$work/six.las"
"$probe" --simulate-continuous "$six" 6 >/dev/null

echo "date $(date -u '+%Y-%m-%d %H:%M UTC'), $(nproc) cores, load at start $(cut -d' ' -f1-3 /proc/loadavg)"
echo "6-hour log: $(($(wc -l <"$six"))) lines, $(du -m "$six" | cut -f1) MB"
cat "$six" >/dev/null  # in the page cache, as a file just written or opened before

first_view() {  # VIEW: the first-view milliseconds of 5 runs, best and median
  local view="$1" runs=() out
  for _ in 1 2 3 4 5; do
    out="$("$bench" first-view "$six" --view "$view")"
    runs+=("$(sed -n 's/^first_view_ms //p' <<<"$out")")
  done
  echo "$out" | sed 's/^/  /'
  printf '%s\n' "${runs[@]}" | sort -n | awk -v v="$view" '
    { a[NR] = $1 } END { printf "first view, %s: best %d ms, median %d ms of %d runs (all: ", v, a[1], a[int((NR + 1) / 2)], NR;
      for (i = 1; i <= NR; ++i) printf "%s%d", (i > 1 ? " " : ""), a[i]; print ")  [target <= 2000 ms]" }'
}
first_view raw-log
first_view trajectory
"$bench" pan-zoom "$six" --steps 100
echo "load at end $(cut -d' ' -f1-3 /proc/loadavg)"
