#!/usr/bin/env bash
# The speed a user feels (issue 17), in one run, side by side: a 1-hour 100 Hz continuous raw log
# (the paper's well as one in-run at 0.2 m/s: 8 curves, ~390 k rows, ~28 MB, fixed seed) read by
# `wc -l` (the floor), by numpy.loadtxt in one Python process (numbers only, no processing; where
# /usr/bin/python3 has numpy) and by the whole `apsida-cli process`; best of 5, CPU (user + sys)
# beside wall, ratios printed. Then `apsida-cli --version` (start-up), the read and processLog
# stages in-process (apsida_rss_probe), and the peak RSS of `apsida-cli process` on a 6-hour log
# against its samples as doubles. The output (with the date and the load) goes to
# docs/PERFORMANCE.md.
#
#   scripts/bench.sh [BUILD_DIR]        (default build/release; builds nothing)
#
# Needs apsida-cli and apsida_rss_probe (APSIDA_BUILD_BENCHMARKS=ON) in BUILD_DIR and python3 for
# the timing (os.wait4: the child's CPU time and max RSS). Not part of ctest. About a minute.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build/release}"
cli="$build/app/cli/apsida-cli"
probe="$build/tests/bench/apsida_rss_probe"
for f in "$cli" "$probe"; do
  [ -x "$f" ] || { echo "bench.sh: $f not built (cmake --build --preset release)" >&2; exit 2; }
done
python=/usr/bin/python3
[ -x "$python" ] || python="$(command -v python3)"
work="$(mktemp -d "${TMPDIR:-/tmp}/apsida-bench.XXXXXX")"
trap 'rm -rf "$work"' EXIT

"$probe" --simulate-long "$work/one.las" 0.2 >/dev/null
"$probe" --simulate-continuous "$work/six.las" 6 >/dev/null

exec "$python" - "$cli" "$probe" "$work" <<'PY'
import os, re, subprocess, sys, time
cli, probe, work = sys.argv[1:4]
one, six = os.path.join(work, "one.las"), os.path.join(work, "six.las")
RUNS = 5

def run(cmd):
    """wall [s], CPU user+sys [s], max RSS [MiB], stdout of one run of cmd."""
    t0 = time.perf_counter()
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
    out = p.stdout.read()
    _, status, ru = os.wait4(p.pid, 0)
    wall = time.perf_counter() - t0
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit("bench.sh: %s failed" % " ".join(cmd))
    return wall, ru.ru_utime + ru.ru_stime, ru.ru_maxrss / 1024.0, out.decode()

def best(cmd, runs=RUNS):
    r = [run(cmd) for _ in range(runs)]
    return min(x[0] for x in r), min(x[1] for x in r), max(x[2] for x in r), r[-1][3]

def load():
    return open("/proc/loadavg").read().split()[0]

def header_and_rows(path):
    """Lines up to the ~A line, data rows after it."""
    header, rows, data = 0, 0, False
    with open(path, "rb") as f:
        for line in f:
            if data:
                rows += 1
            else:
                header += 1
                data = line.lstrip().upper().startswith(b"~A")
    return header, rows

size = os.path.getsize(one)
header, rows_one = header_and_rows(one)
cpu = ""
for line in open("/proc/cpuinfo"):
    if line.startswith("model name"):
        cpu = line.split(":", 1)[1].strip()
        break
print("date %s, %d cores (%s), load at start %s" %
      (time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), os.cpu_count(), cpu, load()))
print("1-hour log: %d rows, %.1f MB (%s)" % (rows_one, size / 1e6, os.path.basename(one)))
print()

results = []
wc = best(["wc", "-l", one])
results.append(("wc -l (the floor)", wc[0], wc[1]))

numpy = None
try:
    import numpy as np
    for _ in range(1):
        np.loadtxt(one, skiprows=header)  # warm
    walls, cpus = [], []
    for _ in range(RUNS):
        t0, c0 = time.perf_counter(), time.process_time()
        a = np.loadtxt(one, skiprows=header)
        walls.append(time.perf_counter() - t0)
        cpus.append(time.process_time() - c0)
    assert a.shape == (rows_one, 8), a.shape
    numpy = (min(walls), min(cpus))
    results.append(("numpy.loadtxt, in-process (numbers only)", numpy[0], numpy[1]))
except ImportError:
    print("(numpy not installed: its row is left out)")

out = os.path.join(work, "out")
ours = best([cli, "process", one, "--out", out])
results.append(("apsida-cli process (read, segment, solve, CSVs)", ours[0], ours[1]))

print("| 1-hour 100 Hz raw log, best of %d | wall [s] | CPU [s] |" % RUNS)
print("| --- | --- | --- |")
for name, w, c in results:
    print("| %s | %.3f | %.3f |" % (name, w, c))
print("| lasio.read (issue 17, not installable here) | 4.18 | |")
print()
print("apsida-cli process / wc -l: %.1fx (wall)" % (ours[0] / wc[0]))
if numpy:
    print("apsida-cli process / numpy.loadtxt: %.2fx (wall), %.2fx (CPU)  [target <= 0.5]" %
          (ours[0] / numpy[0], ours[1] / numpy[1]))
print("lasio.read 4.18 s / apsida-cli process: %.0fx  [target >= 35]" % (4.18 / ours[0]))
print("apsida-cli process wall: %.3f s  [target <= 0.12]" % ours[0])
print()

version = best([cli, "--version"], runs=20)
print("apsida-cli --version: best of 20 %.1f ms CPU, %.1f ms wall  [target <= 10 ms CPU]" %
      (version[1] * 1e3, version[0] * 1e3))

stages = []
for _ in range(RUNS):
    o = run([probe, one])[3]
    g = lambda key: float(re.search(r"^%s ([0-9.]+)" % key, o, re.M).group(1))
    stages.append((g("read_seconds"), g("process_log_seconds")))
read_s = min(s[0] for s in stages)
log_s = min(s[1] for s in stages)
print("in-process (apsida_rss_probe, wall, best of %d): read %.1f ms [target <= 60], "
      "processLog %.1f ms [target <= 60], %.1f M samples/s" %
      (RUNS, read_s * 1e3, log_s * 1e3, rows_one / log_s / 1e6))

rows_six = header_and_rows(six)[1]
w6, c6, rss6, _ = run([cli, "process", six, "--out", os.path.join(work, "out6")])
samples = rows_six * 8 * 8 / 2**20
print("6-hour log: %d rows, %.0f MB; apsida-cli process %.2f s wall, %.2f s CPU, peak RSS "
      "%.1f MiB = %.2fx its samples as doubles (%.1f MiB)  [target <= 1.3]" %
      (rows_six, os.path.getsize(six) / 1e6, w6, c6, rss6, rss6 / samples, samples))
print("load at end %s" % load())
PY
