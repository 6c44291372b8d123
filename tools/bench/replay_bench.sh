#!/usr/bin/env bash
# Replay throughput and memory (issue 7): `argus replay` on a generated TLE catalog history of
# SIZE_MB (default 1024: "memory while replaying a 1 GB file"), published to DDS on loopback:
#   1. no reader matched (--wait-for-readers 0): what reading, parsing and writing cost, and the
#      replay's peak memory (max RSS), which must not grow with the file (streamed input);
#   2. into a real argusd (SQLite store in a temp dir) for the first E2E_SETS sets: the rate at
#      which the daemon takes them through the TLE path into its store, and both peaks.
# Usage: tools/bench/replay_bench.sh [BUILD_DIR] ; env SIZE_MB, E2E_SETS, DOMAIN.
# Measured 2026-12-13 on 2 shared cores, 1 GB = 7.67 M sets of 41 600 objects: 76 800 sets/s
# without a reader, max RSS 11.2 GB: the input is streamed, but each writer's transient-local
# history keeps kOrbitStateDepth (64) records per object (~4 kB each in Cyclone's writer
# history), so memory grows with the number of objects, not with the file. Into argusd:
# 3 900 sets/s (TLE path plus SQLite commits), argusd 178 MB.
set -euo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$repo/build/release}
size_mb=${SIZE_MB:-1024}
e2e_sets=${E2E_SETS:-100000}
domain=${DOMAIN:-91}
argus=$build/tools/argus/argus
argusd=$build/services/argusd/argusd
export CYCLONEDDS_URI=file://$repo/deploy/cyclonedds-loopback.xml
work=$(mktemp -d /tmp/argus-replay-bench-XXXXXX)
daemon=
trap '[ -n "$daemon" ] && kill "$daemon" 2>/dev/null; rm -rf "$work"' EXIT

echo "== generating a ${size_mb} MB TLE history in $work"
# A real history (CryoSat-2, 2010-2022, tests/data/tle-maneuvers: Shorten et al., arXiv
# 2212.08662) given to as many objects as the size needs, each under its own catalog number
# (checksums recomputed), interleaved in epoch order: a catalog whose every object behaves like a
# real one, maneuvers included.
python3 - "$repo/tests/data/tle-maneuvers/CryoSat-2.tle" "$work/history.tle" "$size_mb" <<'PY'
import sys
source, path, size_mb = sys.argv[1], sys.argv[2], int(sys.argv[3])
def checksum(line):
    return sum(int(c) if c.isdigit() else (1 if c == '-' else 0) for c in line[:68]) % 10
lines = [l.rstrip('\n') for l in open(source) if l.strip()]
sets = list(zip(lines[0::2], lines[1::2]))
per_object = sum(len(a) + len(b) + 2 for a, b in sets)
objects = max(1, (size_mb * 1024 * 1024) // per_object)
with open(path, 'w') as out:
    for l1, l2 in sets:
        for k in range(objects):
            number = f"{10000 + k:05d}"
            a = l1[:2] + number + l1[7:68]
            b = l2[:2] + number + l2[7:68]
            out.write(f"{a}{checksum(a)}\n{b}{checksum(b)}\n")
print(f"{len(sets)} sets x {objects} objects")
PY
sets=$(( $(wc -l < "$work/history.tle") / 2 ))

echo "== 1. argus replay, no reader (parse + publish)"
/usr/bin/time -f "%e s wall, %M kB max RSS" -o "$work/time1" \
  "$argus" replay "$work/history.tle" --domain "$domain" --wait-for-readers 0 --linger 0 \
  2> "$work/replay1.err" || { echo "replay failed:"; tail -3 "$work/replay1.err"; exit 1; }
grep "replay:" "$work/replay1.err" | tail -1
read -r wall1 _ _ rss1 _ < <(tail -1 "$work/time1")
printf 'replay, no reader: %d sets in %s s = %.0f sets/s; max RSS %.1f MB for a %d MB file\n' \
  "$sets" "$wall1" "$(echo "$sets / $wall1" | bc -l)" "$(echo "$rss1 / 1024" | bc -l)" "$size_mb"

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
