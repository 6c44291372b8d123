#!/usr/bin/env bash
# End to end (issue 6): is Argus limited by its computation or by its plumbing? In one run, on
# loopback DDS (deploy/cyclonedds-loopback.xml, domains 92 and 93), for a catalog of OBJECTS
# (default 50 000) quiet LEO objects with ODS_PER_OBJECT ODs each (argus simulate, full LEO truth
# model; cached under /tmp), it prints:
#   a) Cyclone's own ddsperf throughput (pub size N / sub, KS topic, one key per object), N the
#      serialized size of the catalog's OrbitState samples (full covariance), in samples/s;
#   b) the DDS layer alone: the same samples through argus::bus's OrbitState writer and reader
#      with Argus's QoS, no pipeline (dds_layer_bench, two processes as ddsperf), with write
#      batching as argus replay and ddsperf publish; also one datagram per write, to show what
#      batching is worth;
#   c) end to end: `argus replay` of the catalog into a running argusd on a SQLite store (and on
#      PostgreSQL with ARGUS_BENCH_POSTGRES_URL), ODs/s = accepted ODs / wall time from none to
#      all accepted, polled from argusd's /metrics (0.2 s), with argusd's CPU and stage times;
#   d) the latency from a maneuver's confirming OD to its report on DDS, measured outside the
#      daemon (report_latency_bench): LATENCY_BURNERS burning objects among LATENCY_OBJECTS quiet
#      ones, all published at LATENCY_LOAD x the rate measured in c), into a fresh argusd.
# Targets (issue 6): >= 5 000 ODs/s end to end; the DDS layer within a factor 2 of ddsperf.
#
# Usage: tools/bench/e2e_bench.sh [BUILD_DIR]   (default build/release: argus, argusd, and
#   tools/bench/dds_layer_bench, report_latency_bench built there)
# Env: OBJECTS (50000; 2000 for a quick run), ODS_PER_OBJECT (4, ODs 6 h apart), DDS_SAMPLES
#   (300000), DDSPERF_SECONDS (6), LATENCY_OBJECTS (2000), LATENCY_BURNERS (10), LATENCY_DAYS (2),
#   LATENCY_LOAD (0.5), ARGUS_BIN_DIR (argus and argusd from there instead), BENCH_BIN_DIR
#   (the two bench programs), ARGUSD_EXTRA_ARGS (added to every argusd command line, e.g.
#   "--workers 2"), ARGUS_BENCH_POSTGRES_URL (a server whose user may create databases: a
#   throw-away database is created and dropped; "auto" starts a throw-away PostgreSQL 15 on
#   127.0.0.1:25493 with tests/support/postgres-test-server.sh), BENCH_CACHE (scenario cache,
#   /tmp/argus-e2e-bench-cache), GEN_JOBS (2 parallel argus simulate).
# c) takes most of the time, at argusd's rate: measured 2026-12-13 on 2 cores shared with other
# builds (load 2 to 8), the whole run took 12 min with a one-worker argusd, 7 min with
# --workers 2, plus 3 min the first time to generate the scenario; figures in the commit message
# that last touched this file.
set -euo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$repo/build/release}
argus=${ARGUS_BIN_DIR:-$build/tools/argus}/argus
argusd=${ARGUS_BIN_DIR:-$build/services/argusd}/argusd
bench_bin=${BENCH_BIN_DIR:-$build/tools/bench}
objects=${OBJECTS:-50000}
ods=${ODS_PER_OBJECT:-4}
dds_samples=${DDS_SAMPLES:-300000}
# b) first fills the producer's transient-local history (argus replay's durable depth, 4 per
# object), untimed: a one-off cost of a producer's start (new memory, ~4 kB a sample in Cyclone
# 0.10); the timed samples then show the steady state of a long-running producer.
dds_warmup=$((objects * 4))
ddsperf_seconds=${DDSPERF_SECONDS:-6}
latency_objects=${LATENCY_OBJECTS:-2000}
latency_burners=${LATENCY_BURNERS:-10}
latency_days=${LATENCY_DAYS:-2}
latency_load=${LATENCY_LOAD:-0.5}
cache=${BENCH_CACHE:-/tmp/argus-e2e-bench-cache}
gen_jobs=${GEN_JOBS:-2}
dds_domain=92     # ddsperf and the DDS-layer bench
argus_domain=93   # argusd and its producers
export CYCLONEDDS_URI=file://$repo/deploy/cyclonedds-loopback.xml
for tool in "$argus" "$argusd" "$bench_bin/dds_layer_bench" "$bench_bin/report_latency_bench"; do
  [ -x "$tool" ] || { echo "missing $tool (build it, or set ARGUS_BIN_DIR / BENCH_BIN_DIR)"; exit 2; }
done
command -v ddsperf > /dev/null || { echo "ddsperf missing (Debian package cyclonedds-tools)"; exit 2; }
[ "$ods" -ge 2 ] || { echo "ODS_PER_OBJECT must be >= 2 (a prediction needs a track)"; exit 2; }

work=$(mktemp -d /tmp/argus-e2e-bench-XXXXXX)
pg_dir=
pg_drop=
# Every process this script starts in the background is one of its jobs: at exit, the ones still
# running are ended (only those: a finished job's pid may belong to someone else by then).
cleanup() {
  local alive
  alive=$(jobs -p)
  if [ -n "$alive" ]; then
    # shellcheck disable=SC2086  # a list of pids
    kill $alive 2> /dev/null || true
    # argusd drains its backlog on SIGTERM, which an interrupted run need not wait for.
    for _ in $(seq 1 30); do [ -z "$(jobs -rp)" ] && break; sleep 0.1; done
    alive=$(jobs -rp)
    # shellcheck disable=SC2086
    [ -z "$alive" ] || kill -KILL $alive 2> /dev/null || true
    wait 2> /dev/null || true
  fi
  if [ -n "$pg_drop" ]; then psql "$pg_drop" -qc "DROP DATABASE IF EXISTS $pg_db" > /dev/null 2>&1 || true; fi
  if [ -n "$pg_dir" ]; then bash "$repo/tests/support/postgres-test-server.sh" stop "$pg_dir" || true; fi
  rm -rf "$work"
}
trap cleanup EXIT
trap 'exit 130' INT TERM
start_s=$(date +%s)
# The cores are shared: the load average says how much of them the run had.
load_start=$(cut -d' ' -f1-3 /proc/loadavg)
now() { date +%s.%N; }
# Arithmetic and tests in awk (bc cannot read Prometheus's 1e-05).
calc() { awk "BEGIN { printf \"%.6f\", $* }"; }
holds() { awk "BEGIN { exit !($*) }"; }
fmt0() { printf '%.0f' "$1"; }

# --- the scenarios: chunks of at most 10 000 objects (argus simulate's limit), object ids
# renamed to 10 characters ("Q000012345", a realistic key length) so that the chunks do not
# collide; cached by their parameters, since 50 000 objects take a few CPU minutes.
chunk=10000
od_days=$(calc "($ods - 1) * 6 / 24")
mkdir -p "$cache"
# simulate_start OUT COUNT DAYS SEED: argus simulate of COUNT quiet objects into OUT.raw, in the
# background (the process itself, so that the exit trap ends it); rename_keys makes OUT from it.
simulate_start() {
  "$argus" simulate --out "$1.raw" --quiet-objects "$2" --burning-objects 0 --days "$3" \
    --burn-at-hours 0 --seed "$4" 2> "$1.log" &
}
# rename_keys OUT PREFIX FIRST_INDEX: simulate numbers the objects 90001...; the key is the only
# thing renamed, to PREFIX + 9 digits from FIRST_INDEX.
rename_keys() {
  grep -q "wrote" "$1.log" || { echo "argus simulate failed for $1:"; cat "$1.log"; exit 1; }
  python3 - "$1.raw" "$1.tmp" "$2" "$3" <<'PY'
import re, sys
source, target, prefix, first = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
key = re.compile(r'^\{"object_id":"(\d+)"')
with open(source) as inp, open(target, 'w') as out:
    for line in inp:
        out.write(key.sub(lambda m: '{"object_id":"%s%09d"' % (prefix, first + int(m.group(1)) - 90001), line, 1))
PY
  mv "$1.tmp" "$1" && rm -f "$1.raw" "$1.log"
}
quiet_files=()
missing=()  # "FILE FIRST_INDEX" of the chunks to make
running=0
gen_start=$(now)
echo "== scenario: $objects quiet LEO objects x $ods ODs (6 h apart; cache $cache)"
for ((first = 0; first < objects; first += chunk)); do
  count=$(( objects - first < chunk ? objects - first : chunk ))
  file=$cache/quiet-from$first-n$count-ods$ods.jsonl
  quiet_files+=("$file")
  [ -s "$file" ] && continue
  echo "   simulating objects $first..$((first + count - 1)) (about $((count * ods / 1600)) s of CPU)"
  if (( running >= gen_jobs )); then wait -n || true; running=$((running - 1)); fi
  simulate_start "$file" "$count" "$od_days" $((first / chunk + 1))
  running=$((running + 1))
  missing+=("$file $first")
done
latency_quiet=$cache/latency-quiet-n$latency_objects-days$latency_days.jsonl
latency_burning=$cache/latency-burners-n$latency_burners-days$latency_days.jsonl
if [ ! -s "$latency_quiet" ]; then
  if (( running >= gen_jobs )); then wait -n || true; fi
  simulate_start "$latency_quiet" "$latency_objects" "$latency_days" 101
  missing+=("$latency_quiet 0 L")
fi
if [ ! -s "$latency_burning" ]; then
  # Burns large enough (0.5..5 m/s) to be detected every time: the latency is the subject here.
  "$argus" simulate --out "$latency_burning.tmp" --quiet-objects 0 \
    --burning-objects "$latency_burners" --burn-min-mps 0.5 --burn-max-mps 5 \
    --days "$latency_days" --burn-at-hours 0 --seed 102 2> /dev/null
  mv "$latency_burning.tmp" "$latency_burning"
fi
wait || true  # the simulations; a failed one leaves no output, which rename_keys reports
for entry in "${missing[@]}"; do
  read -r file first prefix <<< "$entry"
  rename_keys "$file" "${prefix:-Q}" "$first"
done
total_ods=$(cat "${quiet_files[@]}" | wc -l)
printf '   %d ODs ready in %.0f s\n' "$total_ods" "$(calc "$(now) - $gen_start")"

# --- a) ddsperf, b) the DDS layer alone
read -r size_line < <("$bench_bin/dds_layer_bench" size "${quiet_files[0]}")
sample_size=${size_line#size_bytes=}
sample_size=${sample_size%% *}
echo "== a) ddsperf pub size $sample_size / sub, $objects keys, ${ddsperf_seconds} s, domain $dds_domain"
ddsperf -i $dds_domain -n "$objects" -D $((ddsperf_seconds + 3)) sub > "$work/ddsperf-sub.txt" 2>&1 &
ddsperf_sub=$!
sleep 1
ddsperf -i $dds_domain -n "$objects" -D "$ddsperf_seconds" pub size "$sample_size" \
  > "$work/ddsperf-pub.txt" 2>&1 || true
wait "$ddsperf_sub" || true
# "[PID] T size S total N lost L delta D lost L rate ...": the rate over the whole seconds that
# received data (the first and the last are partial: they only bound the interval).
ddsperf_rate=$(awk 'BEGIN { n = 0 } $3 == "size" && $10 > 0 { t[n] = $2; total[n] = $6; lost += $12; n++ }
  END { if (n < 4) { print 0, lost; exit }
        printf "%.0f %d\n", (total[n-2] - total[0]) / (t[n-2] - t[0]), lost }' \
  "$work/ddsperf-sub.txt")
read -r ddsperf_rate ddsperf_lost <<< "$ddsperf_rate"
echo "   $ddsperf_rate samples/s, ${ddsperf_lost:-?} lost"

# dds_layer [--no-batch]: one pub/sub run; sets layer_rate and layer_received.
dds_layer() {
  "$bench_bin/dds_layer_bench" sub --domain $dds_domain --warmup "$dds_warmup" \
    --samples "$dds_samples" --timeout 300 \
    > "$work/dds-sub.txt" 2>&1 &
  local sub=$!
  for _ in $(seq 1 100); do grep -q "sub: ready" "$work/dds-sub.txt" && break; sleep 0.1; done
  "$bench_bin/dds_layer_bench" pub --domain $dds_domain --warmup "$dds_warmup" \
    --samples "$dds_samples" "$@" \
    "${quiet_files[@]}" 2>&1 | sed 's/^/   /' || true
  wait "$sub" || true
  local line
  line=$(grep '^received=' "$work/dds-sub.txt" || echo "received=0 rate=0")
  layer_rate=$(sed -n 's/.* rate=\([0-9]*\).*/\1/p' <<< "$line")
  layer_received=$(sed -n 's/^received=\([0-9]*\).*/\1/p' <<< "$line")
  echo "   sub: $line"
}
echo "== b) DDS layer alone: argus::bus OrbitState writer -> reader, Argus QoS, $dds_samples samples after $dds_warmup untimed"
dds_layer
dds_rate=$layer_rate dds_received=$layer_received
echo "== b') the same without write batching (one datagram per write; argus replay batches)"
dds_layer --no-batch
dds_batch_rate=$layer_rate dds_batch_received=$layer_received

# --- c) end to end
# metric TEXT NAME: the value of an unlabelled Prometheus sample (0 when absent).
metric() { awk -v n="$2" '$1 == n { v = $2 } END { print v + 0 }' <<< "$1"; }
# labelled_sum TEXT PREFIX: sum of the samples whose name{labels} starts with PREFIX.
labelled_sum() { awk -v p="$2" 'index($1, p) == 1 { s += $2 } END { print s + 0 }' <<< "$1"; }
cpu_seconds() { awk '{ print ($14 + $15) / 100 }' "/proc/$1/stat"; }  # utime + stime, 100 Hz ticks

# start_daemon STORE_URL LOG: starts argusd on $argus_domain; sets daemon and port.
start_daemon() {
  # shellcheck disable=SC2086  # ARGUSD_EXTRA_ARGS is a list of options
  "$argusd" --domain $argus_domain --store "$1" --http 127.0.0.1:0 ${ARGUSD_EXTRA_ARGS:-} \
    2> "$2" &
  daemon=$!
  for _ in $(seq 1 300); do grep -q "argusd ready" "$2" && break; sleep 0.1; done
  grep -q "argusd ready" "$2" || { echo "argusd did not start:"; tail -5 "$2"; exit 1; }
  port=$(sed -n 's/.*http: serving on 127\.0\.0\.1:\([0-9]*\).*/\1/p' "$2" | head -1)
}
stop_daemon() {
  kill -TERM "$daemon"
  wait "$daemon" || true
}
stage_line() {  # stage_line METRICS STAGE WALL: "pipeline 93.1 s (97% of the wall time) in 812 batches"
  local sum count
  sum=$(labelled_sum "$1" "argus_stage_seconds_sum{stage=\"$2\"")
  count=$(labelled_sum "$1" "argus_stage_seconds_count{stage=\"$2\"")
  printf '%s %.1f s (%.0f%%) in %d batches' "$2" "$sum" "$(calc "100 * $sum / $3")" "$count"
}

# e2e LABEL STORE_URL: replay the catalog into a fresh argusd; sets e2e_rate, e2e_predicted_rate,
# e2e_where (where the time went) and e2e_reports.
e2e() {
  local label=$1 store=$2 log=$work/argusd-$1.log
  echo "== c) end to end, $label: argus replay ($total_ods ODs) -> argusd -> store"
  start_daemon "$store" "$log"
  local cpu0 replay_start replay replay_end='' zero_t='' last_t='' n=0 t text report_t=0
  local stalled_t rejected
  cpu0=$(cpu_seconds "$daemon")
  replay_start=$(now)
  "$argus" replay "${quiet_files[@]}" --domain $argus_domain --linger 3600 \
    2> "$work/replay-$label.log" &
  replay=$!
  stalled_t=$(now)
  local previous=0
  # Poll the counters: the last poll that saw none accepted and the first that saw them all
  # bound the wall time (to within a poll, 0.2 s).
  while :; do
    sleep 0.2
    t=$(now)
    text=$(curl -fsS "http://127.0.0.1:$port/metrics" 2> /dev/null) || continue
    n=$(fmt0 "$(metric "$text" argus_states_accepted_total)")
    rejected=$(fmt0 "$(labelled_sum "$text" argus_states_rejected_total)")
    if [ "$n" -eq 0 ]; then zero_t=$t; fi
    if [ "$n" -gt "$previous" ]; then last_t=$t; stalled_t=$t; previous=$n; fi
    if [ -z "$replay_end" ] && ! kill -0 "$replay" 2> /dev/null; then replay_end=$t; fi
    if [ $((n + rejected)) -ge "$total_ods" ]; then break; fi
    if holds "$t - $stalled_t > 120"; then
      echo "   no progress for 120 s at $n accepted, $rejected rejected: giving up"; break
    fi
    if holds "$t - $report_t >= 15"; then
      report_t=$t
      printf '   %d of %d accepted after %.0f s\n' "$n" "$total_ods" "$(calc "$t - $replay_start")"
    fi
  done
  local cpu1 wall
  cpu1=$(cpu_seconds "$daemon")
  text=$(curl -fsS "http://127.0.0.1:$port/metrics" 2> /dev/null || echo "$text")
  wait "$replay" || echo "   argus replay failed: $(tail -1 "$work/replay-$label.log")"
  [ -n "$replay_end" ] || replay_end=$(now)
  stop_daemon
  grep "argusd stopped" "$log" | sed 's/.*argusd: /   /'
  wall=$(calc "$last_t - ${zero_t:-$replay_start}")
  e2e_rate=$(fmt0 "$(calc "$previous / $wall")")
  # A track's first OD only heads it (no prediction): the rate of the ODs that were predicted.
  local heads=$(( objects < previous ? objects : previous ))
  e2e_predicted_rate=$(fmt0 "$(calc "($previous - $heads) / $wall")")
  printf '   %d accepted in %.1f s (none to all accepted) = %s ODs/s; %s ODs/s of the %d that were predicted\n' \
    "$previous" "$wall" "$e2e_rate" "$e2e_predicted_rate" "$((previous - heads))"
  printf '   argus replay had published everything (and argusd'"'"'s reader had it) %.1f s after its start\n' \
    "$(calc "$replay_end - $replay_start")"
  printf '   argusd CPU %.1f s over the run = %.2f cores; %s; %s; %s\n' \
    "$(calc "$cpu1 - $cpu0")" "$(calc "($cpu1 - $cpu0) / $wall")" \
    "$(stage_line "$text" pipeline "$wall")" "$(stage_line "$text" commit "$wall")" \
    "$(stage_line "$text" publish "$wall")"
  # For the table: computation or plumbing?
  e2e_where=$(printf 'DDS had it all after %.0f s of %.0f; pipeline %.0f%% (summed over workers), commit %.0f%% of the wall; %.2f cores' \
    "$(calc "$replay_end - $replay_start")" "$wall" \
    "$(calc "100 * $(labelled_sum "$text" 'argus_stage_seconds_sum{stage="pipeline"') / $wall")" \
    "$(calc "100 * $(labelled_sum "$text" 'argus_stage_seconds_sum{stage="commit"') / $wall")" \
    "$(calc "($cpu1 - $cpu0) / $wall")")
  e2e_reports=$(sed -n 's/.*accepted, \([0-9]*\) reports.*/\1/p' "$log")
}
e2e sqlite "sqlite://$work/argus.db"
sqlite_rate=$e2e_rate
sqlite_predicted_rate=$e2e_predicted_rate
sqlite_where=$e2e_where
sqlite_reports=$e2e_reports
pg_rate=
if [ -n "${ARGUS_BENCH_POSTGRES_URL:-}" ]; then
  pg_db=argus_e2e_bench_$$
  if [ "$ARGUS_BENCH_POSTGRES_URL" = auto ]; then
    pg_dir=$work/postgres
    chmod 755 "$work"  # the server runs as the postgres user
    server=$(bash "$repo/tests/support/postgres-test-server.sh" start "$pg_dir" 25493)
  else
    server=$ARGUS_BENCH_POSTGRES_URL
  fi
  psql "$server" -qc "CREATE DATABASE $pg_db" > /dev/null
  pg_drop=$server
  e2e postgresql "${server%/*}/$pg_db"
  pg_rate=$e2e_rate
  pg_predicted_rate=$e2e_predicted_rate
  pg_where=$e2e_where
fi

# --- d) maneuver latency at a steady load below capacity
latency_rate=$(fmt0 "$(calc "$latency_load * $sqlite_predicted_rate")")
[ "$latency_rate" -ge 1 ] || latency_rate=1
echo "== d) latency: $latency_burners burning among $latency_objects quiet objects over" \
  "$latency_days days, all ODs at $latency_rate ODs/s ($latency_load x c's predicted rate)"
start_daemon "sqlite://$work/latency.db" "$work/argusd-latency.log"
# In the background and waited for, so that an interrupt does not wait for it to finish.
"$bench_bin/report_latency_bench" --domain $argus_domain --rate "$latency_rate" \
  --quiet "$latency_quiet" --burners "$latency_burning" --timeout 120 > "$work/latency.txt" 2>&1 &
wait "$!" || true
grep -v '^report ' "$work/latency.txt" | sed 's/^/   /'
latency_metrics=$(curl -fsS "http://127.0.0.1:$port/metrics" 2> /dev/null || true)
stop_daemon
latency_line=$(grep '^latency ' "$work/latency.txt" || echo "latency n=0")
lat() { sed -n "s/.* $1=\([^ ]*\).*/\1/p" <<< "$latency_line"; }
# Inside the daemon, per batch, from a stage's histogram: the buckets of the 99th percentile and
# of the slowest batch ("p99 <= 0.01 s, max <= 2.5 s"). A maneuver's estimation is one slow
# batch among many quick ones, so the max is the one that shows it.
stage_buckets() {
  awk -v s="$1" 'BEGIN { n = 0 } index($1, "argus_stage_seconds_bucket{stage=\"" s "\"") == 1 {
      match($1, /le="[^"]*"/); le[n] = substr($1, RSTART + 4, RLENGTH - 5); c[n++] = $2 }
    END { if (n == 0 || c[n-1] == 0) { print "-"; exit }
          for (i = 0; i < n && c[i] < 0.99 * c[n-1]; i++) {}
          for (j = 0; j < n && c[j] < c[n-1]; j++) {}
          printf "p99 <= %s s, max <= %s s\n", le[i], le[j] }' <<< "$latency_metrics"
}

# --- the table
target_dds=$(fmt0 "$(calc "$ddsperf_rate / 2")")
verdict() { if holds "$1 >= $2"; then echo "met"; else printf 'MISSED (%.1fx short)' "$(calc "$2 / ($1 + 0.0001)")"; fi; }
echo
echo "== Argus end to end: $objects quiet LEO objects x $ods ODs, $(nproc) cores, $(date -u +%Y-%m-%d)"
printf '%-62s %18s   %s\n' "measurement" "figure" "target"
printf '%-62s %18s   %s\n' "a) ddsperf pub/sub, KS $sample_size B (= one OrbitState), $objects keys" \
  "$ddsperf_rate /s" "reference"
printf '%-62s %18s   %s\n' "b) DDS layer: argus::bus writer -> reader, Argus QoS, warm" "$dds_rate /s" \
  ">= $target_dds /s (ddsperf / 2): $(verdict "$dds_rate" "$target_dds")"
printf '%-62s %18s   %s\n' "   (received $dds_received of $dds_samples)" "" ""
printf '%-62s %18s   %s\n' "b') the same, one datagram per write (no batching)" \
  "$dds_batch_rate /s" "diagnostic ($dds_batch_received of $dds_samples received)"
printf '%-62s %18s   %s\n' "c) end to end, SQLite: replay -> argusd -> store (all ODs)" \
  "$sqlite_rate ODs/s" ">= 5000 ODs/s: $(verdict "$sqlite_rate" 5000)"
printf '%-62s %18s   %s\n' "   ODs that needed a prediction (not a track's first)" \
  "$sqlite_predicted_rate ODs/s" ">= 5000 ODs/s: $(verdict "$sqlite_predicted_rate" 5000)"
printf '%-62s %18s   %s\n' "   where the time went" "" "$sqlite_where"
printf '%-62s %18s   %s\n' "   maneuver reports on quiet objects (false alarms)" "${sqlite_reports:-?}" \
  "of $((total_ods - objects)) OD pairs"
if [ -n "$pg_rate" ]; then
  printf '%-62s %18s   %s\n' "c) end to end, PostgreSQL (all ODs)" "$pg_rate ODs/s" \
    ">= 5000 ODs/s: $(verdict "$pg_rate" 5000)"
  printf '%-62s %18s   %s\n' "   ODs that needed a prediction (not a track's first)" \
    "$pg_predicted_rate ODs/s" ">= 5000 ODs/s: $(verdict "$pg_predicted_rate" 5000)"
  printf '%-62s %18s   %s\n' "   where the time went" "" "$pg_where"
fi
printf '%-62s %18s   %s\n' "d) maneuver: confirming OD published -> report received, p99" \
  "$(lat p99) s" "n=$(lat n) of $(lat of), p50 $(lat p50) s, max $(lat max) s; $(lat false_alarms) false alarm(s)"
printf '%-62s %18s   %s\n' "   inside argusd during d), per batch: pipeline" "" \
  "$(stage_buckets pipeline); commit $(stage_buckets commit)"
echo "(ARGUSD_EXTRA_ARGS: '${ARGUSD_EXTRA_ARGS:-}'; load average $load_start at the start," \
  "$(cut -d' ' -f1-3 /proc/loadavg) at the end; the run took $(( $(date +%s) - start_s )) s)"
