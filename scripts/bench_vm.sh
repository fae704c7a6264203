#!/usr/bin/env bash
# The interpreter speed figure: the VM's counting loop (10^8 iterations, 4*10^8 instructions)
# against lua5.4 running the equivalent loop, side by side on this machine. Prints the ratio.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${OFS_BUILD_DIR:-build}
./scripts/build.sh >/dev/null
vm_ms=$("$BUILD_DIR/bench/bench_vm" --benchmark_filter=BM_CountingLoop --benchmark_format=csv 2>/dev/null |
  awk -F, '/BM_CountingLoop/ {print $4}')
lua_best=""
for _ in 1 2 3; do
  start=$(date +%s%N)
  lua5.4 -e 'local s,i,n=0,0,100000000 while i<n do s=s+i i=i+1 end'
  ms=$(( ($(date +%s%N) - start) / 1000000 ))
  [[ -z $lua_best || $ms -lt $lua_best ]] && lua_best=$ms
done
echo "ofs vm : ${vm_ms} ms for 10^8 iterations (4*10^8 instructions)"
echo "lua5.4 : ${lua_best} ms (best of 3)"
awk -v v="$vm_ms" -v l="$lua_best" 'BEGIN { printf "ratio  : the VM takes %.2f of lua5.4'"'"'s time (%.2fx as fast)\n", v / l, l / v }'
