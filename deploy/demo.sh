#!/usr/bin/env bash
# The Argus demo on a fresh Debian 12 machine: install, build, start argusd on its embedded
# default store (./argus.db in demo-run/), replay the bundled sample catalog over DDS on
# loopback, stop the daemon, and print the maneuver reports beside the injected truth.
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

kill -TERM "$daemon"
wait "$daemon"
trap - EXIT
echo "== argusd log"
cat argusd.log
echo
echo "== maneuver reports in the store (argus query)"
"$argus" query --db sqlite://argus.db
echo
echo "== injected truth (tests/data/demo/sample-truth.jsonl)"
cat "$repo/tests/data/demo/sample-truth.jsonl"
