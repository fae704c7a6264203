// SPDX-License-Identifier: GPL-3.0-or-later
// The return addresses on the VM's stack, for the Call Stack view and Step Out. The machine
// keeps no list of calls (a call is a push like any other), so the stack is read as a debugger
// reads one: each word from sp up to the top that is the address just after one of the
// program's `call` instructions is a frame. A pushed value that happens to equal such an
// address looks like one too; everything else on the stack is saved data.
#pragma once

#include "vm/memory_map.h"
#include "vm/program.h"

#include <cstdint>
#include <span>
#include <vector>

namespace ofs::ide {

struct CallFrame {
    std::uint32_t slot = 0;          // where on the stack the return address lies
    std::uint32_t returnAddress = 0; // the instruction after the call
    std::uint32_t callAddress = 0;   // the call itself
    std::uint32_t target = 0;        // the subroutine it called
};

// Innermost first. `memory` is the whole memory (kMemorySize bytes); `top` the stack's top, the
// flight's telemetry base (a legacy recording's is kLegacyTelemetryBase).
std::vector<CallFrame> callStack(const vm::Program& program, std::span<const std::uint8_t> memory,
                                 std::uint32_t sp, std::uint32_t top = vm::kStackTop);

} // namespace ofs::ide
