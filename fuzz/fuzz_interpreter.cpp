// SPDX-License-Identifier: GPL-3.0-or-later
// Arbitrary bytes as a program image, run for a bounded number of instructions: every outcome
// must be a clean stop (budget, halt, fault), never a crash or undefined behaviour. Breakpoints,
// watchpoints, snapshots and the console are exercised on the way.
#include "vm/console.h"
#include "vm/machine.h"

#include <cstdint>
#include <cstdlib>
#include <span>

namespace {
class FlakyBus : public ofs::vm::CommandSink {
public:
    bool offer(std::uint32_t code, double) override { return (++calls + code) % 3 != 0; }
    unsigned calls = 0;
};
// What out, outi and outf print, split into lines as a host does: no piece over the limit, no
// line over its bound.
class CheckedConsole : public ofs::vm::ConsoleSink {
public:
    void print(std::string_view text) override {
        if (text.size() > ofs::vm::kMaxOutBytes) std::abort();
        ofs::vm::splitConsoleText(pending, text, [](const std::string& line) {
            if (line.size() > ofs::vm::kMaxConsoleLineBytes) std::abort();
        });
        if (pending.size() >= ofs::vm::kMaxConsoleLineBytes) std::abort();
    }
    std::string pending;
};
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // Reused across inputs (load() resets everything), so the fuzzer spends its time running.
    static ofs::vm::Machine machine;
    static ofs::vm::Machine copy;
    FlakyBus bus;
    CheckedConsole console;
    machine.load(std::span(data, size));
    machine.clearBreakpoints();
    machine.clearWatchpoints();
    if (size > 2) {
        machine.setBreakpoint(data[0] * 7u % 64);
        machine.addWatchpoint({data[1] * 100u, data[1] * 100u + 8});
    }
    std::uint64_t total = 0;
    for (int slice = 0; slice < 50 && machine.state() == ofs::vm::MachineState::Ready; ++slice) {
        const auto result = machine.run(400, &bus, &console);
        total += result.executed;
        if (result.executed > 400) std::abort();
    }
    if (total != machine.instructionCount()) std::abort();
    const auto snapshot = machine.snapshot();
    copy.restore(snapshot);
    if (!(copy.registers() == machine.registers())) std::abort();
    return 0;
}
