#!/usr/bin/env bash
# The interpreter speed figure: `ofs-cli exec bench/counting_loop.asm` (10^8 iterations,
# 4*10^8 instructions) against the same loop in lua5.4 and in luajit with its JIT off (the
# interpreter against interpreters). Runs are interleaved (vm, lua, luajit, vm, ...) so that a
# busy spell on the machine hits all three alike; each gets its best of 7.
#
# usage: scripts/bench_vm.sh [OFS_CLI...]
#   default: $OFS_BUILD_DIR/app/ofs-cli, built first; several paths (say a baseline binary and
#   a new one) are interleaved with the rest and each compared with the same lua runs.
set -euo pipefail
cd "$(dirname "$0")/.."

clis=("$@")
if [[ ${#clis[@]} -eq 0 ]]; then
  BUILD_DIR=${OFS_BUILD_DIR:-build}
  ./scripts/build.sh >/dev/null
  clis=("$BUILD_DIR/app/ofs-cli")
fi
for cli in "${clis[@]}"; do
  [[ -x $cli ]] || { echo "bench_vm: $cli is not an executable" >&2; exit 1; }
done
for tool in lua5.4 luajit; do
  command -v "$tool" >/dev/null || { echo "bench_vm: $tool missing (scripts/deps.sh)" >&2; exit 1; }
done

readonly RUNS=7
readonly LUA_LOOP='local s,i,n=0,0,100000000 while i<n do s=s+i i=i+1 end'

# Milliseconds one run of "$@" takes, its output discarded.
time_ms() {
  local start end
  start=$(date +%s%N)
  "$@" >/dev/null
  end=$(date +%s%N)
  echo $(((end - start) / 1000000))
}

# best[k] for clis[k]; the two lua figures after them.
declare -a best
lua_best="" jit_best=""
for ((i = 1; i <= RUNS; ++i)); do
  line="run $i:"
  for k in "${!clis[@]}"; do
    ms=$(time_ms "${clis[k]}" exec bench/counting_loop.asm --max-instructions 1000000000)
    [[ -z ${best[k]:-} || $ms -lt ${best[k]} ]] && best[k]=$ms
    line+=" vm$k ${ms} ms,"
  done
  lua=$(time_ms lua5.4 -e "$LUA_LOOP")
  jit=$(time_ms luajit -joff -e "$LUA_LOOP")
  echo "$line lua5.4 ${lua} ms, luajit -joff ${jit} ms" >&2
  [[ -z $lua_best || $lua -lt $lua_best ]] && lua_best=$lua
  [[ -z $jit_best || $jit -lt $jit_best ]] && jit_best=$jit
done

echo "best of $RUNS, 10^8 iterations (4*10^8 VM instructions):"
for k in "${!clis[@]}"; do
  echo "  vm$k          : ${best[k]} ms  (${clis[k]})"
done
echo "  lua5.4       : ${lua_best} ms"
echo "  luajit -joff : ${jit_best} ms"
for k in "${!clis[@]}"; do
  awk -v k="$k" -v v="${best[k]}" -v l="$lua_best" -v j="$jit_best" 'BEGIN {
    printf "  vm%d takes %.2fx lua5.4'"'"'s time and %.2fx luajit -joff'"'"'s (below 1: the VM is faster)\n",
           k, v / l, v / j
  }'
done
