#!/usr/bin/env bash
# The Argus demo on a fresh Debian 12 machine: install, build, start argusd on its embedded
# default store (./argus.db in demo-run/), replay over DDS on loopback the bundled simulated
# catalog and a real TLE history (CryoSat-2, June-August 2020), stop the daemon, and print the
# maneuver reports beside the injected truth and beside the operator's maneuver list.
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
domain=${ARGUS_DEMO_DOMAIN:-42}

bash deploy/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)" --target argus argusd

argus=$repo/build/release/tools/argus/argus
argusd=$repo/build/release/services/argusd/argusd
export CYCLONEDDS_URI=file://$repo/deploy/cyclonedds-loopback.xml
rm -rf demo-run && mkdir -p demo-run && cd demo-run

echo "== starting argusd (domain $domain, store ./argus.db)"
"$argusd" --domain "$domain" --http 127.0.0.1:0 2> argusd.log &
daemon=$!
trap 'kill "$daemon" 2>/dev/null || true' EXIT
for _ in $(seq 1 100); do
  grep -q "argusd ready" argusd.log && break
  sleep 0.1
done

echo "== replaying $(wc -l < "$repo/tests/data/demo/sample-states.jsonl") ODs of the bundled sample"
"$argus" replay "$repo/tests/data/demo/sample-states.jsonl" --domain "$domain"
cs2=$repo/tests/data/demo/cryosat-2-2020-summer.tle
echo "== replaying $(($(wc -l < "$cs2") / 2)) real CryoSat-2 TLEs (June-August 2020)"
"$argus" replay "$cs2" --domain "$domain"

kill -TERM "$daemon"
wait "$daemon"
trap - EXIT
echo "== argusd log"
cat argusd.log
echo
echo "== simulated catalog: maneuver reports in the store (argus query)"
"$argus" query --db sqlite://argus.db --object 90001
echo
echo "== injected truth (tests/data/demo/sample-truth.jsonl)"
cat "$repo/tests/data/demo/sample-truth.jsonl"
echo
echo "== CryoSat-2 (36508): maneuver reports from its TLEs"
"$argus" query --db sqlite://argus.db --object 36508
echo
# The operator's list for the same period (International DORIS Service maneuver file, times
# TAI, format ids-doris.org/documents/BC/satellites/man.readme): start, burns, dv per burn.
echo "== CryoSat-2: the operator's maneuvers in the same period (cs2man.txt, TAI)"
awk '{
  line = sprintf("%s day %s %s:%s TAI, %d burn(s), dv", $2, $3, $4, $5, $11)
  for (b = 0; b < $11; ++b) {
    i = 12 + 15 * b
    dv = sqrt($(i + 6)^2 + $(i + 7)^2 + $(i + 8)^2)
    line = line sprintf(" %.3f", dv)
  }
  print line " m/s"
}' "$repo/tests/data/demo/cryosat-2-2020-summer.man.txt"
