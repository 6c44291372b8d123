#!/usr/bin/env bash
# SGP4 throughput, side by side, single thread, same TLEs and times (issue 3):
#   Argus (tools/bench/sgp4_bench), satellite.js (npm, with the machine's Node.js) and Debian's
#   python3-sgp4 (pure Python on this machine: printed for scale).
# Usage: tools/bench/sgp4_compare.sh [BUILD_DIR] [SECONDS]
#   BUILD_DIR defaults to build/release (cmake --preset release); SECONDS per measurement, 2.
# Each implementation runs every TLE of tools/bench/sgp4_bench.tle (27 sets, mostly deep space)
# and of sgp4_bench_near_earth.tle (6 LEO sets) at 0, 10, ..., 1440 min.
# Argus propagations are given twice: with the const propagate(t), which integrates the deep-space
# resonance from the epoch on every call, and with a caller-owned Sgp4ResonanceCache per object,
# which resumes it as satellite.js's satrec does (identical states; only resonant orbits differ).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${1:-$root/build/release}"
seconds="${2:-2}"
start=0 stop=1440 step=10

bench="$build/tools/bench/sgp4_bench"
if [[ ! -x "$bench" ]]; then
  echo "sgp4_compare: $bench not built (cmake --preset release && cmake --build --preset release --target sgp4_bench)" >&2
  exit 2
fi
if ! command -v node >/dev/null; then
  echo "sgp4_compare: node not found" >&2
  exit 2
fi
if [[ ! -d "$here/satellite_js/node_modules/satellite.js" ]]; then
  (cd "$here/satellite_js" && npm install --no-audit --no-fund --silent)
fi
python=/usr/bin/python3  # Debian's interpreter, which sees python3-sgp4

# python3-sgp4: same method (rounds, warm-up, parse + init), shorter as it is ~100x slower.
python_bench() {
  "$python" - "$1" "$start" "$stop" "$step" "$seconds" <<'PY'
import sys, time
from sgp4 import api
from sgp4.api import Satrec
path, start, stop, step, seconds = sys.argv[1], *map(float, sys.argv[2:])
seconds = min(seconds, 1.0)
lines = open(path).read().splitlines()
sets = [(lines[i][:69], lines[i + 1][:69]) for i in range(len(lines) - 1)
        if lines[i].startswith("1 ") and lines[i + 1].startswith("2 ")]
times, k = [], 0
while True:
    t = start + k * step
    if t >= stop - 1e-9 * step:
        times.append(stop)
        break
    times.append(t)
    k += 1
def run_for(sec, body):
    count, begin = 0, time.perf_counter()
    while True:
        count += body()
        spent = time.perf_counter() - begin
        if spent >= sec:
            return count / spent
def init_round():
    for l1, l2 in sets:
        Satrec.twoline2rv(l1, l2)
    return len(sets)
sats = [Satrec.twoline2rv(l1, l2) for l1, l2 in sets]
def prop_round():
    for s in sats:
        for t in times:
            s.sgp4_tsince(t)
    return len(sats) * len(times)
run_for(0.2, init_round)
init = run_for(seconds, init_round)
run_for(0.2, prop_round)
prop = run_for(seconds, prop_round)
kind = "C++ extension" if api.accelerated else "pure Python"
print(f"python-sgp4 ({kind}) sets={len(sets)} times={len(times)} init_per_s={init:.0f} prop_per_s={prop:.0f}")
PY
}

field() {  # field NAME LINE -> value of NAME=... in LINE
  sed -n "s/.*[[:space:]]$1=\([0-9.e+-]*\).*/\1/p" <<<"$2"
}

for tle in "$here/sgp4_bench.tle" "$here/sgp4_bench_near_earth.tle"; do
  echo "== $(basename "$tle"): times $start..$stop min step $step, ${seconds} s per figure, single thread"
  argus_line="$("$bench" "$tle" "$start" "$stop" "$step" "$seconds")"
  js_line="$(node "$here/satellite_js/bench.js" "$tle" "$start" "$stop" "$step" "$seconds")"
  py_line="$(python_bench "$tle")"
  echo "  $argus_line"
  echo "  $js_line"
  echo "  $py_line"
  a_init="$(field init_per_s "$argus_line")"; a_prop="$(field prop_per_s "$argus_line")"
  a_only="$(field init_only_per_s "$argus_line")"; a_cached="$(field prop_cached_per_s "$argus_line")"
  j_init="$(field init_per_s "$js_line")"; j_prop="$(field prop_per_s "$js_line")"
  p_init="$(field init_per_s "$py_line")"; p_prop="$(field prop_per_s "$py_line")"
  awk -v ai="$a_init" -v ao="$a_only" -v ap="$a_prop" -v ac="$a_cached" -v ji="$j_init" -v jp="$j_prop" \
      -v pi="$p_init" -v pp="$p_prop" 'BEGIN {
    printf "  %-34s %16s %16s\n", "", "init/s", "propagations/s"
    printf "  %-34s %16.0f %16.0f\n", "argus (parse + init; const)", ai, ap
    printf "  %-34s %16s %16.0f\n", "argus (resonance cache, as sat.js)", "-", ac
    printf "  %-34s %16.0f %16s\n", "argus (init from parsed elements)", ao, "-"
    printf "  %-34s %16.0f %16.0f\n", "satellite.js", ji, jp
    printf "  %-34s %16.0f %16.0f\n", "python-sgp4", pi, pp
    printf "  %-34s %15.1fx %15.1fx   (targets: 3x, 2x)\n", "argus / satellite.js", ai / ji, ap / jp
    printf "  %-34s %16s %15.1fx   (both caching)\n", "argus cached / satellite.js", "", ac / jp
  }'
done
