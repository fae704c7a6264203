// SPDX-License-Identifier: GPL-3.0-or-later
// The Flight PL/0 compiler on arbitrary text: no crash, no hang, and whatever compiles also
// assembles (the generated code is the compiler's, so an assembly error there is a compiler
// bug; a program too large for the memory is the one exception). What assembles then runs a
// bounded slice, so the generated code is exercised too.
//
// An input that starts with byte 0x01 (which no PL/0 text starts with) is a chain, expanded
// before compiling: a flat `T op T op … op T` of up to 4,095 terms, eight times the 500 levels
// the parser allows and past what -max_len lets a text reach, for the recursion over long
// expressions (docs/pl0.md, "Limits"). (Chains of 131,071 terms, for the token limit, took
// seconds each under the sanitizers and left the fuzzer 3 inputs a second; that limit has its
// unit test.)
//   byte 1       the operators, cycled through: bit i set takes kOps[i] (none: all of them)
//   byte 2       where the chain stands (kPlaces) and whether it is parenthesised
//   bytes 3-4    the number of terms, halved (big-endian, the low 11 bits)
//   the rest     the term (at most 32 bytes; none: "1")
#include "pl0/codegen.h"
#include "pl0/compiler.h"
#include "vm/include_files.h"
#include "vm/machine.h"
#include "vm/memory_map.h"

#include <array>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

namespace {

constexpr std::array<std::string_view, 8> kOps = {"+",     "-",    "*",         " mod ",
                                                  " and ", " or ", " and not ", " = "};
constexpr std::array<std::string_view, 4> kPlaces = {
    "var x, b; r: real;\nbegin x := @ end.", "var x, b; r: real;\nbegin if @ then x := 1 end.",
    "var x, b; r: real;\nbegin r := abs(@) end.",
    "var x, b; r: real;\nbegin while @ do x := 1; b := @ end."};

std::string expandChain(std::string_view in) {
    const auto byte = [&](std::size_t i) {
        return i < in.size() ? static_cast<unsigned char>(in[i]) : 0u;
    };
    std::vector<std::string_view> ops;
    for (std::size_t i = 0; i < kOps.size(); ++i)
        if (byte(1) & (1u << i)) ops.push_back(kOps[i]);
    if (ops.empty()) ops.assign(kOps.begin(), kOps.end());
    const std::string_view place = kPlaces[byte(2) % kPlaces.size()];
    const bool parenthesised = (byte(2) & 0x80) != 0;
    const std::size_t terms = (((byte(3) << 8 | byte(4)) & 0x7FFu) * 2u) + 1u;
    std::string term(in.size() > 5 ? in.substr(5, 32) : std::string_view("1"));
    if (parenthesised) term = "(" + term + ")";
    std::string chain;
    chain.reserve(terms * (term.size() + 9));
    for (std::size_t i = 0; i < terms; ++i) {
        if (i) chain += ops[i % ops.size()];
        chain += term;
    }
    std::string out;
    for (const char c : place)
        if (c == '@')
            out += chain;
        else
            out += c;
    return out;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string_view text(reinterpret_cast<const char*>(data), size);
    std::string expanded;
    if (!text.empty() && text.front() == '\x01') {
        expanded = expandChain(text);
        text = expanded;
    }
    // The math library from memory: a fuzz run touches no disk.
    static const ofs::vm::IncludeResolver resolver = ofs::vm::memoryIncludes(
        {{"lib/math.asm", "sqrt: ret\nsin: ret\ncos: ret\ntan: ret\natan: ret\n"
                          "asin: ret\nacos: ret\nexp: ret\nln: ret\n"
                          "atan2: ret\npow: ret\n"}});
    ofs::vm::AssembleOptions options;
    options.fileName = "fuzz.pl0";
    options.resolver = resolver;
    const ofs::pl0::Pl0Program built = ofs::pl0::build(text, options);
    if (built.compiled.ok() && !built.program.ok()) {
        const auto end = built.program.symbols.find(std::string(ofs::pl0::kEndLabel));
        const bool tooLarge =
            end != built.program.symbols.end() && end->second.value > ofs::vm::kTelemetryBase;
        if (!tooLarge) std::abort(); // generated code must assemble
    }
    if (!built.ok()) return 0;
    ofs::vm::Machine machine;
    machine.load(built.program.image);
    machine.run(20000);
    return 0;
}
