// SPDX-License-Identifier: GPL-3.0-or-later
// Arbitrary text into the assembler: it must never crash, hang or leak, and whatever it accepts
// must disassemble back to the same bytes and run without harming the host.
//
// The input is a small file system: lines "=== NAME" start the file NAME (in memory, under
// prog/, or lib/ for a NAME starting so), the text before the first one is prog/main.asm. So
// includes, their lookup, cycles, repeats and nesting are fuzzed without touching a disk.
#include "vm/assembler.h"
#include "vm/disassembler.h"
#include "vm/include_files.h"
#include "vm/listing.h"
#include "vm/machine.h"

#include <cstdint>
#include <cstdlib>
#include <map>
#include <string>
#include <string_view>

namespace {

constexpr std::string_view kMain = "prog/main.asm";

std::map<std::string, std::string> filesOf(std::string_view input) {
    std::map<std::string, std::string> files;
    std::string* current = &files[std::string(kMain)];
    std::size_t start = 0;
    while (start < input.size()) {
        std::size_t end = input.find('\n', start);
        if (end == std::string_view::npos) end = input.size();
        const std::string_view line = input.substr(start, end - start);
        if (line.starts_with("=== ")) {
            const std::string name(line.substr(4));
            current = &files[name.starts_with("lib/") ? name : "prog/" + name];
        } else {
            current->append(line);
            current->push_back('\n');
        }
        start = end + 1;
    }
    return files;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view input(reinterpret_cast<const char*>(data), size);
    auto files = filesOf(input);
    const std::string main = files.at(std::string(kMain));
    ofs::vm::AssembleOptions options;
    options.fileName = kMain;
    options.resolver = ofs::vm::memoryIncludes(std::move(files));
    const ofs::vm::Program program = ofs::vm::assemble(main, options);
    for (const auto& d : program.diagnostics)
        (void)ofs::vm::formatDiagnostic("fuzz.asm", d);
    for (const auto& span : program.spans)
        if (span.line < 1 ||
            static_cast<std::size_t>(span.line) > program.linesOf(span.file).size())
            std::abort();
    if (!program.ok()) return 0;
    (void)ofs::vm::listing(program);
    const ofs::vm::Program again = ofs::vm::assemble(ofs::vm::disassemble(program.image));
    if (!again.ok() || again.image != program.image) std::abort();
    ofs::vm::Machine machine;
    machine.load(program.image);
    machine.run(10'000);
    return 0;
}
