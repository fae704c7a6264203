// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/flight/thrust_check.h"

#include "engine/physics/units.h"
#include "vm/isa.h"
#include "vm/memory_map.h"
#include "vm/operand_decoder.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <set>
#include <sstream>

namespace ofs {

namespace {

std::string figure(double value) {
    std::ostringstream text;
    text << value; // "30", "0.5": as a student writes them
    return text.str();
}

} // namespace

double greatestMaxThrust_N(const RocketSpec& rocket) {
    double greatest = 0.0;
    for (const StageSpec& stage : rocket.stages)
        greatest = std::max(greatest, stage.maxThrust_N);
    return greatest;
}

std::vector<vm::Diagnostic> thrustLimitWarnings(const vm::Program& program, double maxThrust_N) {
    std::vector<vm::Diagnostic> warnings;
    if (!(maxThrust_N > 0.0)) return warnings;
    const double max_MN = maxThrust_N / kNewtonsPerMN;
    std::set<std::int64_t> labels; // where a jump may land: what was known is known no more
    for (const auto& [name, symbol] : program.symbols)
        if (symbol.kind == vm::Symbol::Kind::Label) labels.insert(symbol.value);
    std::array<std::optional<std::uint32_t>, vm::kRegisterCount> ints;
    std::array<std::optional<double>, vm::kRegisterCount> floats;
    const auto forget = [&] {
        ints.fill(std::nullopt);
        floats.fill(std::nullopt);
    };
    std::uint32_t next = 0; // where straight code would go on
    for (const vm::SourceSpan& span : program.spans) {
        if (span.address != next || labels.count(span.address) != 0 || !span.isCode) forget();
        next = span.address + span.size;
        if (!span.isCode || span.address >= program.image.size()) continue;
        // The VM's own reading of the bytes (vm/operand_decoder.h), so the check and the run
        // agree about every operand.
        const vm::DecodedInstruction d = vm::decodeInstruction(program.image.data() + span.address,
                                                               program.image.size() - span.address);
        if (!d.ok() || static_cast<std::uint32_t>(d.size) != span.size) {
            forget();
            continue;
        }
        const std::uint8_t a = d.registers[0];
        switch (d.info->opcode) {
        case vm::Opcode::Set:
            ints[a] = d.word;
            break;
        case vm::Opcode::Fset:
            floats[a] = d.value;
            break;
        case vm::Opcode::Cmd: {
            const std::uint8_t b = d.registers[1];
            const bool thrust = ints[a] == static_cast<std::uint32_t>(vm::CommandCode::CMD_THRUST);
            if (thrust && floats[b] && *floats[b] > max_MN) {
                vm::Diagnostic d;
                d.severity = vm::Diagnostic::Severity::Warning;
                d.line = span.line;
                d.column = span.column;
                d.endColumn = span.endColumn;
                if (span.file != 0) d.file = program.fileNameOf(span.file);
                d.message = "thrust " + figure(*floats[b]) +
                            " MN is above the rocket's maximum of " + figure(max_MN) +
                            " MN: it will be clamped to " + figure(max_MN) + " MN";
                d.hint = "the scenario's rocket gives at most " + figure(max_MN) + " MN";
                warnings.push_back(std::move(d));
            }
            break; // a cmd writes no register
        }
        default:
            forget();
        }
    }
    return warnings;
}

} // namespace ofs
