// The Flight PL/0 compiler on arbitrary text: no crash, no hang, and whatever compiles also
// assembles (the generated code is the compiler's, so an assembly error there is a compiler
// bug). What assembles then runs a bounded slice, so the generated code is exercised too.
#include "pl0/compiler.h"
#include "vm/include_files.h"
#include "vm/machine.h"

#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    // The math library from memory: a fuzz run touches no disk.
    static const ofs::vm::IncludeResolver resolver = ofs::vm::memoryIncludes(
        {{"lib/math.asm", "sqrt: ret\nsin: ret\ncos: ret\ntan: ret\natan: ret\n"
                          "asin: ret\nacos: ret\nexp: ret\nln: ret\n"
                          "atan2: ret\npow: ret\n"}});
    ofs::vm::AssembleOptions options;
    options.fileName = "fuzz.pl0";
    options.resolver = resolver;
    const ofs::pl0::Pl0Program built = ofs::pl0::build(text, options);
    if (built.compiled.ok() && !built.program.ok()) std::abort(); // generated code must assemble
    if (!built.ok()) return 0;
    ofs::vm::Machine machine;
    machine.load(built.program.image);
    machine.run(20000);
    return 0;
}
