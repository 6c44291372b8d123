#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine and runs every Argus test: the command README.md names and
# .ci/run calls. Steps:
#   1. install the Debian packages (deploy/install-deps.sh; needs root or sudo)
#   2. check formatting (clang-format, the repo's .clang-format)
#   3. release build, then every ctest suite: unit, validation, integration (the real argusd
#      and argus over real Cyclone DDS on loopback, deploy/cyclonedds-loopback.xml, with the
#      tests' own domain ids; no DDS daemon is needed, Cyclone is brokerless) and e2e (argusd's
#      dashboard in headless Chromium through playwright-core, installed here by `npm ci`)
#   4. ASan+UBSan build (preset dev), unit tests
#   5. libFuzzer build (preset fuzz), every fuzz target for ARGUS_FUZZ_SECONDS (default 20)
# Servers: a throw-away PostgreSQL 15 on 127.0.0.1 (tests/support/postgres-test-server.sh; its
# URL in ARGUS_TEST_POSTGRES_URL, and ARGUS_REQUIRE_POSTGRES=1 so that no PostgreSQL test is
# skipped), stopped on exit; the integration tests start argusd themselves.
# Environment: ARGUS_JOBS (default: nproc), ARGUS_SKIP_SANITIZE=1, ARGUS_SKIP_FUZZ=1 to skip
# steps 4 and 5 locally.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${ARGUS_JOBS:-$(nproc)}"
step() { printf '\n==== %s (%s)\n' "$1" "$(date -u +%H:%M:%S)"; }

step "1/5 dependencies"
bash deploy/install-deps.sh

step "2/5 clang-format"
mapfile -t sources < <(git ls-files -co --exclude-standard -- '*.cpp' '*.hpp' '*.h' '*.c' | grep -v '^build/')
unformatted=()
for f in "${sources[@]}"; do
  [ -f "$f" ] || continue
  clang-format --dry-run -Werror "$f" >/dev/null 2>&1 || unformatted+=("$f")
done
if [ "${#unformatted[@]}" -gt 0 ]; then
  echo "not clang-format clean (run clang-format -i on them):"; printf '  %s\n' "${unformatted[@]}"
  exit 1
fi
echo "${#sources[@]} files clean"

step "PostgreSQL test server on loopback"
pg_dir=$(mktemp -d /tmp/argus-ci-postgres-XXXXXX)
chmod 755 "$pg_dir"
trap 'bash tests/support/postgres-test-server.sh stop "$pg_dir/server" >/dev/null 2>&1; rm -rf "$pg_dir"' EXIT
ARGUS_TEST_POSTGRES_URL=$(bash tests/support/postgres-test-server.sh start "$pg_dir/server" "${ARGUS_TEST_POSTGRES_PORT:-25432}")
export ARGUS_TEST_POSTGRES_URL ARGUS_REQUIRE_POSTGRES=1
echo "$ARGUS_TEST_POSTGRES_URL"

step "3/5 release build and all tests"
cmake --preset release >/dev/null
cmake --build --preset release -j "$jobs"
# tests/e2e: playwright-core (pinned in its package-lock.json; it downloads no browser) drives
# Debian's chromium against the real argusd.
# Without Node.js, CMake registers no e2e test (tests/e2e/CMakeLists.txt), so nothing to install.
if command -v npm >/dev/null; then
  (cd tests/e2e && npm ci --no-audit --no-fund)
else
  echo "npm not found: the e2e tests are not registered"
fi
ctest --preset release -j "$jobs"

if [ "${ARGUS_SKIP_SANITIZE:-0}" != 1 ]; then
  step "4/5 ASan+UBSan build, unit tests"
  cmake --preset dev >/dev/null
  mapfile -t unit_targets < <(cd tests/unit && for d in */; do d=${d%/}; ls "$d"/*_test.cpp >/dev/null 2>&1 && echo "test_$d"; done)
  cmake --build --preset dev -j "$jobs" --target "${unit_targets[@]}" bus_test_peer
  # Leak suppressions are for third-party libraries only, each with its reason in the file.
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    LSAN_OPTIONS="suppressions=$PWD/tests/support/lsan-suppressions.txt" \
    ctest --preset dev -j "$jobs"
fi

if [ "${ARGUS_SKIP_FUZZ:-0}" != 1 ]; then
  step "5/5 fuzz targets"
  cmake --preset fuzz >/dev/null
  mapfile -t fuzz_targets < <(cd tests/fuzz && ls fuzz_*.cpp | sed "s/\.cpp$//")
  cmake --build --preset fuzz -j "$jobs" --target "${fuzz_targets[@]}"
  bash tests/fuzz/run-all.sh "${ARGUS_FUZZ_SECONDS:-20}" build/fuzz
fi

step "all tests passed"
