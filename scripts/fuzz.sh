#!/usr/bin/env bash
# Fuzz the flight computer with libFuzzer (clang, ASan + UBSan).
#   scripts/fuzz.sh --list            print the targets
#   scripts/fuzz.sh TARGET SECONDS    build and run TARGET for SECONDS on a copy of its corpus
set -euo pipefail
cd "$(dirname "$0")/.."
TARGETS=(fuzz_assembler fuzz_interpreter fuzz_roundtrip)
if [[ ${1:-} == --list ]]; then printf '%s\n' "${TARGETS[@]}"; exit 0; fi
if [[ $# -ne 2 ]]; then echo "usage: scripts/fuzz.sh --list | TARGET SECONDS" >&2; exit 3; fi
target=$1 seconds=$2
[[ " ${TARGETS[*]} " == *" $target "* ]] || { echo "fuzz: unknown target '$target' (try --list)" >&2; exit 3; }
./scripts/deps.sh
BUILD_DIR=build-fuzz
if [[ ! -f $BUILD_DIR/CMakeCache.txt ]]; then
  CC=clang CXX=clang++ cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DOFS_VM_ONLY=ON -DOFS_BUILD_FUZZERS=ON -DOFS_BUILD_TESTS=OFF -DOFS_BUILD_BENCHMARKS=OFF
fi
cmake --build "$BUILD_DIR" --target "$target"
corpus_name=${target#fuzz_}
work=fuzz-corpus-work/$corpus_name
mkdir -p "$work"
cp -n fuzz/corpus/"$corpus_name"/* "$work"/ 2>/dev/null || true
# The shipped programs and the test listings are the assembler's best seeds.
[[ $corpus_name == assembler ]] && cp -n programs/*.asm tests/data/*.asm "$work"/
"$BUILD_DIR/fuzz/$target" -max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="fuzz-corpus-work/$target-" "$work"
