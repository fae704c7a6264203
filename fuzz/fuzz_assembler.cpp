// Arbitrary text into the assembler: it must never crash, hang or leak, and whatever it accepts
// must disassemble back to the same bytes and run without harming the host.
#include "vm/assembler.h"
#include "vm/disassembler.h"
#include "vm/machine.h"

#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view source(reinterpret_cast<const char*>(data), size);
    const ofs::vm::Program program = ofs::vm::assemble(source);
    for (const auto& d : program.diagnostics)
        (void)ofs::vm::formatDiagnostic("fuzz.asm", d);
    if (!program.ok()) return 0;
    (void)ofs::vm::listing(program);
    const ofs::vm::Program again = ofs::vm::assemble(ofs::vm::disassemble(program.image));
    if (!again.ok() || again.image != program.image) std::abort();
    ofs::vm::Machine machine;
    machine.load(program.image);
    machine.run(10'000);
    return 0;
}
