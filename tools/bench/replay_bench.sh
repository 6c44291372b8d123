#!/usr/bin/env bash
# Replay throughput and memory (issue 7): `argus replay` on a generated TLE catalog history of
# SIZE_MB (default 1024: "memory while replaying a 1 GB file") for OBJECTS objects (default
# 20 000), published to DDS on loopback:
#   1. no reader matched (--wait-for-readers 0): what reading, parsing and writing cost, and the
#      replay's peak memory (max RSS) for the whole file and for a quarter of it: the input is
#      streamed and the writers keep --durable-depth records per object, so the two peaks must
#      be the same (memory follows the catalog's size, not the file's); then the quarter again
#      at --durable-depth 64 (the topic's default depth) for what a deep late-joiner history
#      costs;
#   2. into a real argusd (SQLite store in a temp dir) for the first E2E_SETS sets: the rate at
#      which the daemon takes them through the TLE path into its store, and both peaks.
# Usage: tools/bench/replay_bench.sh [BUILD_DIR] ; env SIZE_MB, OBJECTS, E2E_SETS, DOMAIN.
# Measured 2026-12-13 on 2 shared cores: see the commit message that last touched this file.
set -euo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$repo/build/release}
size_mb=${SIZE_MB:-1024}
objects=${OBJECTS:-20000}
e2e_sets=${E2E_SETS:-100000}
domain=${DOMAIN:-91}
argus=$build/tools/argus/argus
argusd=$build/services/argusd/argusd
export CYCLONEDDS_URI=file://$repo/deploy/cyclonedds-loopback.xml
work=$(mktemp -d /tmp/argus-replay-bench-XXXXXX)
daemon=
trap '[ -n "$daemon" ] && kill "$daemon" 2>/dev/null; rm -rf "$work"' EXIT

echo "== generating a ${size_mb} MB TLE history of $objects objects in $work"
# A real history (CryoSat-2, 2011-2012, tests/data/tle-maneuvers: Shorten et al., arXiv
# 2212.08662) given to every object under its own catalog number (checksums recomputed). To fill
# the size with a fixed catalog, the history repeats in rounds shifted by 4 years (leap years
# stay leap years), each round a real sequence of ODs, maneuvers included. Written in epoch
# order, all objects at each epoch.
python3 - "$repo/tests/data/tle-maneuvers/CryoSat-2.tle" "$work/history.tle" "$size_mb" \
  "$objects" <<'PY'
import sys
source, path, size_mb, objects = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
def checksum(line):
    return sum(int(c) if c.isdigit() else (1 if c == '-' else 0) for c in line[:68]) % 10
lines = [l.rstrip('\n') for l in open(source) if l.strip()]
sets = list(zip(lines[0::2], lines[1::2]))
wanted_per_object = size_mb * 1024 * 1024 // (objects * 140)
written = 0
with open(path, 'w') as out:
    for shift in range(0, 44, 4):  # two-digit TLE years: stay before 2057
        for l1, l2 in sets:
            if written >= wanted_per_object:
                break
            written += 1
            head = l1[:18] + f"{int(l1[18:20]) + shift:02d}" + l1[20:68]
            for k in range(objects):
                number = f"{10000 + k:05d}"
                a = head[:2] + number + head[7:68]
                b = l2[:2] + number + l2[7:68]
                out.write(f"{a}{checksum(a)}\n{b}{checksum(b)}\n")
if written < wanted_per_object:
    sys.exit(f"{objects} objects cannot fill {size_mb} MB with this history: use more OBJECTS")
print(f"{written} sets x {objects} objects")
PY
sets=$(( $(wc -l < "$work/history.tle") / 2 ))
head -n $(( (sets / 4) * 2 )) "$work/history.tle" > "$work/quarter.tle"

# replay_without_reader FILE LABEL [OPTIONS...]: one replay with no reader; prints its line.
replay_without_reader() {
  local file=$1 label=$2; shift 2
  local n=$(( $(wc -l < "$file") / 2 ))
  /usr/bin/time -f "%e s wall, %M kB max RSS" -o "$work/time1" \
    "$argus" replay "$file" --domain "$domain" --wait-for-readers 0 --linger 0 "$@" \
    2> "$work/replay1.err" || { echo "replay failed:"; tail -3 "$work/replay1.err"; exit 1; }
  local wall _a _b rss _c
  read -r wall _a _b rss _c < <(tail -1 "$work/time1")
  printf 'replay, no reader, %s: %d sets (%d MB) in %s s = %.0f sets/s; max RSS %.1f MB\n' \
    "$label" "$n" $(( $(stat -c %s "$file") / 1048576 )) "$wall" "$(echo "$n / $wall" | bc -l)" \
    "$(echo "$rss / 1024" | bc -l)"
}

echo "== 1. argus replay, no reader (parse + publish), $objects objects"
replay_without_reader "$work/history.tle" "whole file, default --durable-depth"
replay_without_reader "$work/quarter.tle" "a quarter, default --durable-depth"
replay_without_reader "$work/quarter.tle" "a quarter, --durable-depth 64" --durable-depth 64

echo "== 2. argus replay into argusd (TLE path, SQLite store), first $e2e_sets sets"
head -n $((2 * e2e_sets)) "$work/history.tle" > "$work/slice.tle"
"$argusd" --domain "$domain" --store "sqlite://$work/argus.db" --http off 2> "$work/argusd.err" &
daemon=$!
for _ in $(seq 1 100); do grep -q "argusd ready" "$work/argusd.err" && break; sleep 0.1; done
start=$(date +%s.%N)
/usr/bin/time -f "%M" -o "$work/time2" "$argus" replay "$work/slice.tle" --domain "$domain" \
  --linger 600 2> "$work/replay2.err" || { tail -5 "$work/replay2.err"; exit 1; }
# The replay returns once argusd's reader acknowledged every set; SIGTERM then drains and
# stores what was delivered, and the stop log line counts it.
daemon_rss_kb=$(awk '/VmHWM/ {print $2}' "/proc/$daemon/status")
kill -TERM "$daemon"
wait "$daemon" || true
daemon=
end=$(date +%s.%N)
grep "argusd stopped" "$work/argusd.err" | sed 's/.*argusd: //'
printf 'replay -> argusd -> store: %d sets in %.1f s = %.0f sets/s; max RSS replay %.1f MB, argusd %.1f MB\n' \
  "$e2e_sets" "$(echo "$end - $start" | bc -l)" "$(echo "$e2e_sets / ($end - $start)" | bc -l)" \
  "$(echo "$(tail -1 "$work/time2") / 1024" | bc -l)" "$(echo "$daemon_rss_kb / 1024" | bc -l)"
