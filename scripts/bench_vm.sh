#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The interpreter speed figures: now bench/vm_vs_lua.sh (the counting loop and recursive fib(27)
# against lua5.4 and luajit -joff). Kept so that old instructions still work.
# usage: scripts/bench_vm.sh [OFS_CLI...]
exec "$(dirname "$0")/../bench/vm_vs_lua.sh" "$@"
