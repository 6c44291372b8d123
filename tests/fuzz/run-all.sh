#!/usr/bin/env bash
# Runs every libFuzzer target of the fuzz build for SECONDS each, on its seed corpus.
#
#   tests/fuzz/run-all.sh SECONDS [BUILD_DIR]      (BUILD_DIR default: build/fuzz)
#
# Build first: cmake --preset fuzz && cmake --build --preset fuzz. Seeds are read from
# tests/fuzz/corpus/<target>/ and never written; what the fuzzer finds goes to
# BUILD_DIR/fuzz-corpus/<target>/, crashes to BUILD_DIR/fuzz-artifacts/<target>/. Exits non-zero
# if any target found a crash, and prints each target's final statistics. Extra libFuzzer flags
# may come in FUZZ_FLAGS, e.g. FUZZ_FLAGS="-fork=1 -ignore_crashes=1" to keep going after a crash
# (each crash is still saved under fuzz-artifacts/ and fails the run).
set -euo pipefail

if [[ $# -lt 1 || ! $1 =~ ^[0-9]+$ ]]; then
  echo "usage: $0 SECONDS [BUILD_DIR]" >&2
  exit 2
fi
seconds=$1
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
build=${2:-$here/../../build/fuzz}
if [[ ! -d $build ]]; then
  echo "no build directory $build (cmake --preset fuzz && cmake --build --preset fuzz)" >&2
  exit 2
fi
build=$(cd "$build" && pwd)

shopt -s nullglob
targets=("$build"/tests/fuzz/fuzz_*)
if [[ ${#targets[@]} -eq 0 ]]; then
  echo "no fuzz targets under $build/tests/fuzz (build the fuzz preset first)" >&2
  exit 2
fi

failed=()
for binary in "${targets[@]}"; do
  [[ -x $binary && -f $binary ]] || continue
  name=$(basename "$binary")
  seeds=$here/corpus/$name
  work=$build/fuzz-corpus/$name
  artifacts=$build/fuzz-artifacts/$name
  mkdir -p "$work" "$artifacts"
  args=(-max_total_time="$seconds" -print_final_stats=1 -artifact_prefix="$artifacts/")
  if [[ -f $here/$name.dict ]]; then
    args+=(-dict="$here/$name.dict")
  fi
  if [[ -n ${FUZZ_FLAGS:-} ]]; then
    read -r -a extra <<<"$FUZZ_FLAGS"
    args+=("${extra[@]}")
  fi
  corpora=("$work")
  if [[ -d $seeds ]]; then
    corpora+=("$seeds")
  fi
  echo "=== $name: ${seconds}s"
  log=$build/fuzz-artifacts/$name.log
  marker=$artifacts/.run-started
  touch "$marker"
  # A crash counts if this run wrote it (crash-, leak-, timeout-, oom- files), even in fork mode
  # where libFuzzer itself may exit 0.
  if "$binary" "${args[@]}" "${corpora[@]}" >"$log" 2>&1 &&
    [[ -z $(find "$artifacts" -type f ! -name .run-started -newer "$marker" -print -quit) ]]; then
    grep -E '^(stat::|#[0-9]+.*DONE|Done|INFO: fuzzed for)' "$log" || true
    echo "=== $name: ok"
  else
    tail -n 40 "$log"
    echo "=== $name: FAILED (log: $log, inputs: $artifacts/)"
    failed+=("$name")
  fi
done

if [[ ${#failed[@]} -gt 0 ]]; then
  echo "crashes in: ${failed[*]}" >&2
  exit 1
fi
