// SPDX-License-Identifier: GPL-3.0-or-later
// Interpreter speed inside one process. The loop below is bench/counting_loop.asm, which
// bench/vm_vs_lua.sh runs through `ofs-cli exec` against lua5.4 and luajit -joff running
// `local s,i,n=0,0,100000000 while i<n do s=s+i i=i+1 end`: the VM must keep up with lua5.4.
#include "vm/assembler.h"
#include "vm/include_files.h"
#include "vm/machine.h"

#include <benchmark/benchmark.h>

#include <cstdint>
#include <fstream>
#include <sstream>
#include <vector>

namespace {

using ofs::vm::Machine;

// set r2, 1 / set r3, N / loop: add r0,r1 / add r1,r2 / cmp r1,r3 / jc loop / halt
std::vector<std::uint8_t> countingLoop(std::uint32_t iterations) {
    std::vector<std::uint8_t> code = {0x03, 2, 1, 0, 0, 0, 0x03, 3};
    for (int i = 0; i < 4; ++i)
        code.push_back(static_cast<std::uint8_t>(iterations >> (8 * i)));
    const std::uint8_t loop = static_cast<std::uint8_t>(code.size());
    code.insert(code.end(), {0x0B, 0, 1, 0x0B, 1, 2, 0x1A, 1, 3, 0x1E, loop, 0, 0, 0, 0x24});
    return code;
}

// Loads and runs `image` to its halt once per benchmark iteration; reports instr/s.
void runToHalt(benchmark::State& state, const std::vector<std::uint8_t>& image) {
    Machine machine;
    std::uint64_t instructions = 0;
    for (auto _ : state) {
        machine.load(image);
        const auto result = machine.run(~std::uint64_t{0});
        instructions += result.executed;
        benchmark::DoNotOptimize(machine.registers().r[0]);
    }
    state.counters["instr/s"] =
        benchmark::Counter(static_cast<double>(instructions), benchmark::Counter::kIsRate);
}

void BM_CountingLoop(benchmark::State& state) {
    runToHalt(state, countingLoop(static_cast<std::uint32_t>(state.range(0))));
}
BENCHMARK(BM_CountingLoop)->Arg(100'000'000)->Unit(benchmark::kMillisecond)->Iterations(3);

// The library's pattern: a loop that calls a subroutine each iteration, the subroutine saving a
// register on the stack (call, push, add, pop, ret: the cost of a call with one saved register).
// set r2, 1 / set r3, N / loop: call sub / add r1,r2 / cmp r1,r3 / jc loop / halt
// sub: push r4 / add r0,r1 / pop r4 / ret
std::vector<std::uint8_t> callingLoop(std::uint32_t iterations) {
    std::vector<std::uint8_t> code = {0x03, 2, 1, 0, 0, 0, 0x03, 3};
    for (int i = 0; i < 4; ++i)
        code.push_back(static_cast<std::uint8_t>(iterations >> (8 * i)));
    const std::uint8_t loop = static_cast<std::uint8_t>(code.size());
    const std::uint8_t sub = static_cast<std::uint8_t>(loop + 5 + 3 + 3 + 5 + 1);
    code.insert(code.end(),
                {0x26, sub, 0, 0, 0, 0x0B, 1, 2, 0x1A, 1, 3, 0x1E, loop, 0, 0, 0, 0x24});
    code.insert(code.end(), {0x28, 4, 0x0B, 0, 1, 0x29, 4, 0x27});
    return code;
}

void BM_CallingLoop(benchmark::State& state) {
    const auto iterations = static_cast<std::uint32_t>(state.range(0));
    runToHalt(state, callingLoop(iterations));
    state.counters["calls/s"] = benchmark::Counter(
        static_cast<double>(state.iterations()) * iterations, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CallingLoop)->Arg(10'000'000)->Unit(benchmark::kMillisecond)->Iterations(3);

// bench/fib.asm (bench/vm_vs_lua.sh runs it against bench/fib.lua): recursive fib(27), 635,621
// calls through call/ret/push/pop; the interpreter's own share of that script's figure.
void BM_Fib(benchmark::State& state) {
    std::ifstream file(OFS_BENCH_DIR "/fib.asm");
    std::stringstream text;
    text << file.rdbuf();
    // With a file name, so that its include of fib_routine.asm is found beside it.
    const ofs::vm::Program program =
        ofs::vm::assemble(text.str(), ofs::vm::fileOptions(OFS_BENCH_DIR "/fib.asm"));
    if (!program.ok()) {
        state.SkipWithError("bench/fib.asm does not assemble");
        return;
    }
    runToHalt(state, program.image);
}
BENCHMARK(BM_Fib)->Unit(benchmark::kMillisecond)->Iterations(20);

// The engine's pattern: many short slices (400 instructions = one 4 ms tick at 100 kHz).
void BM_TickSlices(benchmark::State& state) {
    const auto image = countingLoop(2'000'000'000u);
    Machine machine;
    machine.load(image);
    for (auto _ : state)
        benchmark::DoNotOptimize(machine.run(400));
    state.SetItemsProcessed(state.iterations() * 400);
}
BENCHMARK(BM_TickSlices);

} // namespace

BENCHMARK_MAIN();
