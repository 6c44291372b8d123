#!/usr/bin/env bash
# Runs every libFuzzer target of the fuzz build for SECONDS each, on its seed corpus, FUZZ_JOBS
# (default: the number of cores) at a time.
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

# One target's run; its report goes to stdout in one piece, its verdict to $artifacts.status.
run_target() {
  local binary=$1 name seeds work artifacts args corpora log marker report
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
  log=$build/fuzz-artifacts/$name.log
  marker=$artifacts/.run-started
  touch "$marker"
  # A crash counts if this run wrote it (crash-, leak-, timeout-, oom- files), even in fork mode
  # where libFuzzer itself may exit 0.
  if "$binary" "${args[@]}" "${corpora[@]}" >"$log" 2>&1 &&
    [[ -z $(find "$artifacts" -type f ! -name .run-started -newer "$marker" -print -quit) ]]; then
    report=$(grep -E '^(stat::|#[0-9]+.*DONE|Done|INFO: fuzzed for)' "$log" || true)
    printf '=== %s: %ss\n%s\n=== %s: ok\n' "$name" "$seconds" "$report" "$name"
    echo ok >"$artifacts.status"
  else
    report=$(tail -n 40 "$log")
    printf '=== %s: %ss\n%s\n=== %s: FAILED (log: %s, inputs: %s/)\n' "$name" "$seconds" \
      "$report" "$name" "$log" "$artifacts"
    echo failed >"$artifacts.status"
  fi
}

# FUZZ_JOBS targets at a time (default: the number of cores), each fuzzing for SECONDS on its
# own core: the same work per target as one after another, in less wall time.
max_jobs=${FUZZ_JOBS:-$(nproc)}
names=()
for binary in "${targets[@]}"; do
  [[ -x $binary && -f $binary ]] || continue
  names+=("$(basename "$binary")")
  rm -f "$build/fuzz-artifacts/${names[-1]}.status"
  run_target "$binary" &
  while (($(jobs -rp | wc -l) >= max_jobs)); do
    wait -n || true
  done
done
wait

failed=()
for name in "${names[@]}"; do
  [[ $(cat "$build/fuzz-artifacts/$name.status" 2>/dev/null) == ok ]] || failed+=("$name")
done
if [[ ${#failed[@]} -gt 0 ]]; then
  echo "crashes in: ${failed[*]}" >&2
  exit 1
fi
