// SPDX-License-Identifier: GPL-3.0-or-later
// Any byte image disassembles to text that assembles back to exactly the same bytes.
#include "vm/assembler.h"
#include "vm/disassembler.h"
#include "vm/memory_map.h"

#include <cstdint>
#include <cstdlib>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size > ofs::vm::kTelemetryBase) size = ofs::vm::kTelemetryBase;
    const std::vector<std::uint8_t> image(data, data + size);
    const ofs::vm::Program program = ofs::vm::assemble(ofs::vm::disassemble(image));
    if (!program.ok() || program.image != image) std::abort();
    return 0;
}
