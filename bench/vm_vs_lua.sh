#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The interpreter's speed against lua5.4 and luajit with its JIT off (an interpreter against
# interpreters), on two programs:
#   counting loop: bench/counting_loop.asm (10^8 iterations, 4*10^8 instructions) against
#                  `local s,i,n=0,0,100000000 while i<n do s=s+i i=i+1 end`
#   fib:           bench/fib.asm (recursive fib(27): call/ret/push/pop, 635,621 calls) against
#                  bench/fib.lua, the same function
#   fib x20:       bench/fib_loop.asm, the call-heavy loop: the same fib(27) 20 times in one
#                  process (12.7 million calls), against bench/fib_loop.lua
#   start-up:      bench/halt.asm against an empty chunk: what each process costs before it
#                  runs anything. fib is short enough for that to weigh, so its ratios are also
#                  printed with each one's start-up taken off (the interpreters alone).
# Runs are interleaved (every ofs-cli, lua5.4, luajit, then again) so that a busy spell hits all
# alike; each figure is the median of 7 (RUNS=N to change). The time is the process's CPU time
# (user + system, from bash's `time`), not the wall clock: on a machine shared with builds a
# process waiting for a core would otherwise be charged for it. Ratios below 1: ofs-cli is faster.
#
# usage: bench/vm_vs_lua.sh [OFS_CLI...]
#   default: $OFS_BUILD_DIR/app/ofs-cli (build/ if unset), built first. Several binaries (say a
#   baseline and a new build) are measured in the same run against the same Lua runs.
set -euo pipefail
cd "$(dirname "$0")/.."

clis=("$@")
if [[ ${#clis[@]} -eq 0 ]]; then
  BUILD_DIR=${OFS_BUILD_DIR:-build}
  if [[ -f $BUILD_DIR/CMakeCache.txt ]]; then
    cmake --build "$BUILD_DIR" --target ofs-cli >/dev/null
  else
    ./scripts/build.sh >/dev/null
  fi
  clis=("$BUILD_DIR/app/ofs-cli")
fi
for cli in "${clis[@]}"; do
  [[ -x $cli ]] || { echo "vm_vs_lua: $cli is not an executable" >&2; exit 1; }
done
for tool in lua5.4 luajit; do
  command -v "$tool" >/dev/null || { echo "vm_vs_lua: $tool missing (scripts/deps.sh)" >&2; exit 1; }
done

readonly RUNS=${RUNS:-7}
readonly LUA_LOOP='local s,i,n=0,0,100000000 while i<n do s=s+i i=i+1 end'

# CPU milliseconds (user + system) one run of "$@" takes, its output discarded.
cpu_ms() {
  local TIMEFORMAT='%3U %3S' t
  t=$({ time "$@" >/dev/null 2>&1; } 2>&1)
  awk -v t="$t" 'BEGIN { split(t, a, " "); printf "%d\n", (a[1] + a[2]) * 1000 + 0.5 }'
}

median() { printf '%s\n' "$@" | sort -n | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }

# One benchmark: its name, then how to run it under ofs-cli, lua5.4 and luajit -joff.
declare -A times
run_all() {
  local bench=$1 i k
  for ((i = 1; i <= RUNS; ++i)); do
    local line="$bench run $i:"
    for k in "${!clis[@]}"; do
      local ms
      ms=$(cpu_ms "${clis[k]}" exec "bench/$2" --max-instructions 1000000000)
      times[$bench,vm$k]+="$ms "
      line+=" ofs$k ${ms} ms,"
    done
    local lua jit
    lua=$(cpu_ms lua5.4 "${@:3:1}" "${@:4:1}")
    jit=$(cpu_ms luajit -joff "${@:3:1}" "${@:4:1}")
    times[$bench,lua]+="$lua "
    times[$bench,jit]+="$jit "
    echo "$line lua5.4 ${lua} ms, luajit -joff ${jit} ms" >&2
  done
}

run_all "counting loop" counting_loop.asm -e "$LUA_LOOP"
run_all "fib" fib.asm bench/fib.lua ""
run_all "fib x20" fib_loop.asm bench/fib_loop.lua ""
run_all "start-up" halt.asm -e ""

echo "median of $RUNS, CPU time (user + system):"
for k in "${!clis[@]}"; do
  echo "  ofs$k: ${clis[k]}"
done
for bench in "counting loop" "fib" "fib x20" "start-up"; do
  # shellcheck disable=SC2086
  lua=$(median ${times[$bench,lua]})
  # shellcheck disable=SC2086
  jit=$(median ${times[$bench,jit]})
  line="  $bench: lua5.4 ${lua} ms, luajit -joff ${jit} ms"
  for k in "${!clis[@]}"; do
    # shellcheck disable=SC2086
    line+=", ofs$k $(median ${times[$bench,vm$k]}) ms"
  done
  echo "$line"
  for k in "${!clis[@]}"; do
    # shellcheck disable=SC2086
    vm=$(median ${times[$bench,vm$k]})
    awk -v b="$bench" -v k="$k" -v v="$vm" -v l="$lua" -v j="$jit" 'BEGIN {
      printf "%s: ofs%d/luajit-joff %.2f, ofs%d/lua5.4 %.2f\n", b, k, v / j, k, v / l
    }'
  done
done
# shellcheck disable=SC2086
lua0=$(median ${times[start-up,lua]})
# shellcheck disable=SC2086
jit0=$(median ${times[start-up,jit]})
# shellcheck disable=SC2086
lua=$(median ${times[fib,lua]})
# shellcheck disable=SC2086
jit=$(median ${times[fib,jit]})
for k in "${!clis[@]}"; do
  # shellcheck disable=SC2086
  vm=$(median ${times[fib,vm$k]})
  # shellcheck disable=SC2086
  vm0=$(median ${times[start-up,vm$k]})
  awk -v k="$k" -v v="$((vm - vm0))" -v l="$((lua - lua0))" -v j="$((jit - jit0))" 'BEGIN {
    printf "fib less start-up: ofs%d/luajit-joff %.2f, ofs%d/lua5.4 %.2f\n", k, v / j, k, v / l
  }'
done
