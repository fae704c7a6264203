// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/sim/line_targets.h"

#include "vm/isa.h"
#include "vm/memory_map.h"

#include <QPair>

#include <memory>

namespace ofs::ide {

QSet<quint32> nextLineTargets(const vm::Program& program, std::uint32_t pc) {
    const vm::SourceSpan* here = program.spanAt(pc);
    QSet<quint32> targets;
    if (!here) return targets;
    for (const vm::SourceSpan& s : program.spans)
        if (s.isCode && s.line > 0 && (s.file != here->file || s.line != here->line))
            targets.insert(s.address);
    return targets;
}

QSet<quint32> otherLineTargets(const vm::Program& program, const QList<quint32>& candidates,
                               std::uint32_t address) {
    const vm::SourceSpan* here = program.spanAt(address);
    const QSet<quint32> allowed(candidates.begin(), candidates.end());
    QSet<quint32> targets;
    for (const vm::SourceSpan& s : program.spans)
        if (s.isCode && s.line > 0 && (allowed.isEmpty() || allowed.contains(s.address)) &&
            (!here || s.file != here->file || s.line != here->line))
            targets.insert(s.address);
    return targets;
}

std::optional<std::uint32_t> stepOverTarget(const vm::Machine& machine) {
    const vm::Registers& regs = machine.registers();
    const auto callSize = static_cast<std::uint32_t>(
        vm::instructionByOpcode(static_cast<std::uint8_t>(vm::Opcode::Call))->size());
    if (machine.state() != vm::MachineState::Ready || regs.pc + callSize > vm::kMemorySize ||
        machine.memory()[regs.pc] != static_cast<std::uint8_t>(vm::Opcode::Call))
        return std::nullopt;
    return regs.pc + callSize;
}

LineEntrySearch lineEntrySearch(std::shared_ptr<const vm::Program> program,
                                const QList<quint32>& candidates, std::uint32_t sp) {
    LineEntrySearch search;
    QSet<quint32> lineStarts; // the first instruction of each line
    QSet<QPair<int, int>> seen;
    const QSet<quint32> allowed(candidates.begin(), candidates.end());
    for (const vm::SourceSpan& s : program->spans) {
        if (!s.isCode || s.line <= 0 || (!allowed.isEmpty() && !allowed.contains(s.address)))
            continue;
        search.addresses.push_back(s.address);
        if (!seen.contains({s.file, s.line})) lineStarts.insert(s.address);
        seen.insert({s.file, s.line});
    }
    struct Seen {
        std::uint64_t count = 0;
        const vm::SourceSpan* line = nullptr;
    };
    auto last = std::make_shared<Seen>();
    search.accept = [program = std::move(program), last, lineStarts, sp](const vm::Machine& m) {
        const std::uint64_t count = m.instructionCount();
        const vm::SourceSpan* span = program->spanAt(m.registers().pc);
        const bool known = last->line && count > last->count;
        const bool entry =
            known ? span && (span->file != last->line->file || span->line != last->line->line)
                  : lineStarts.contains(m.registers().pc);
        last->count = count;
        last->line = span;
        return entry && m.registers().sp >= sp;
    };
    return search;
}

} // namespace ofs::ide
