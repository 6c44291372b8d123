#!/usr/bin/env bash
# Installs every Debian 12 package that Argus needs to build, test and run its demo.
# Idempotent and non-interactive: a package already installed is left as it is.
# Usage: sudo deploy/install-deps.sh [--build]   (root on CI and on the development machines)
#   --build: only what building needs (the Dockerfile's build stage), not the test servers,
#            browsers and tools.
set -euo pipefail

build_packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config git clang clang-format clang-tidy
  libclang-rt-14-dev
  # numerics
  libeigen3-dev libceres-dev liberfa-dev
  # DDS (C API + idlc)
  cyclonedds-dev cyclonedds-tools
  # DDS Security: Cyclone's plugins (libdds_security_*.so) and openssl for the test PKI
  # (deploy/security/make-test-pki.sh)
  libddsc0debian openssl
  # a foreign DDS for the interop test (tests/interop): CMake finds Fast DDS at configure time,
  # and fastddsgen, a Java program (hence the JRE, which it calls without depending on it),
  # generates its types from proto/argus.idl at build time. About 40 packages, 40 MB to fetch,
  # 60 MB installed, 20 s (measured on Debian 12 with a JRE present; OpenJDK 17's is 190 MB more)
  libfastrtps-dev libfastcdr-dev fastddsgen default-jre-headless
  # storage (the PostgreSQL server for tests is in test_packages)
  libsqlite3-dev sqlite3 libpqxx-dev
  # service plumbing
  libcli11-dev libspdlog-dev libfmt-dev nlohmann-json3-dev libyaml-cpp-dev
  libcpp-httplib-dev prometheus-cpp-dev libsystemd-dev
  libtinyxml2-dev
  # the tests and benchmarks are part of the build tree (CMake finds them at configure time)
  libgtest-dev libgmock-dev googletest libbenchmark-dev
)
test_packages=(
  # a throw-away PostgreSQL 15 (tests/support/postgres-test-server.sh)
  postgresql-15 postgresql-client-15
  # the unit file's check (systemd-analyze verify)
  systemd
  # tools/bench/replay_bench.sh: peak memory (GNU time) and arithmetic (bc)
  time bc
  # Vallado's SGP4 verification data ships here (tests/data keeps a copy)
  python3-sgp4
  # the dashboard's end-to-end test drives Debian's Chromium (tests/e2e; Node.js and npm come
  # with the machine, and playwright-core from the npm registry, pinned in its lock file)
  chromium
)

packages=("${build_packages[@]}")
[ "${1:-}" = "--build" ] || packages+=("${test_packages[@]}")

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
