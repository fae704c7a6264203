// SPDX-License-Identifier: GPL-3.0-or-later
#include "pl0/debug_info.h"

#include "vm/isa.h"
#include "vm/memory_map.h"

#include <cctype>
#include <cstdio>
#include <cstring>

namespace ofs::pl0 {

namespace {

constexpr std::size_t kMaxFrames = 4096; // a runaway recursion overflows the stack long before

// The name as the student wrote it (`burnTo`, not the tree's `burnto`).
std::string written(const Declaration& d, const vm::SourceLines& lines) {
    const auto line = static_cast<std::size_t>(d.at.line - 1);
    const auto column = static_cast<std::size_t>(d.at.column - 1);
    if (d.at.line < 1 || d.at.column < 1 || line >= lines.size() ||
        column + d.name.size() > lines[line].size())
        return d.name;
    std::string text(lines[line].substr(column, d.name.size()));
    for (std::size_t i = 0; i < text.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(text[i])) != d.name[i]) return d.name;
    return text;
}

VariableInfo variable(const Declaration& d, VariableInfo::Kind kind, const vm::SourceLines& lines) {
    VariableInfo v;
    v.kind = kind;
    v.name = written(d, lines);
    v.type = d.type == Type::Real ? Type::Real : Type::Integer;
    v.line = d.at.line;
    v.label = d.label;
    v.offset = d.offset;
    return v;
}

std::string signature(const Declaration& d, const vm::SourceLines& lines) {
    std::string s = written(d, lines);
    if (!d.parameters.empty()) {
        s += "(";
        for (std::size_t i = 0; i < d.parameters.size(); ++i) {
            if (i) s += "; ";
            s += written(*d.parameters[i], lines) + ": " + typeName(d.parameters[i]->type);
        }
        s += ")";
    }
    if (d.kind == Declaration::Kind::Function) s += std::string(": ") + typeName(d.type);
    return s;
}

// The routines of `block` and, after each, those nested in it: the code generator's order.
void collect(const Block& block, DebugInfo& info, const vm::SourceLines& lines) {
    for (const auto& d : block.declarations) {
        info.names.push_back(written(*d, lines));
        if (d->kind != Declaration::Kind::Procedure && d->kind != Declaration::Kind::Function)
            continue;
        RoutineInfo r;
        r.name = written(*d, lines);
        r.function = d->kind == Declaration::Kind::Function;
        r.result = r.function ? d->type : Type::None;
        r.line = d->at.line;
        r.label = d->label;
        r.signature = signature(*d, lines);
        for (const auto& p : d->parameters) {
            r.parameters.push_back(variable(*p, VariableInfo::Kind::Parameter, lines));
            info.names.push_back(r.parameters.back().name);
        }
        if (d->block)
            for (const auto& local : d->block->declarations)
                if (local->kind == Declaration::Kind::Variable)
                    r.locals.push_back(variable(*local, VariableInfo::Kind::Local, lines));
        info.routines.push_back(std::move(r));
        if (d->block) collect(*d->block, info, lines);
    }
}

std::uint32_t wordAt(std::span<const std::uint8_t> memory, std::uint32_t address) {
    std::uint32_t v = 0;
    if (address + 4 <= memory.size()) std::memcpy(&v, memory.data() + address, 4);
    return v;
}

// The address after the instruction at `address`.
std::optional<std::uint32_t> next(const vm::Program& program, std::uint32_t address) {
    const vm::SourceSpan* span = program.spanAt(address);
    if (!span || !span->isCode || span->address != address) return std::nullopt;
    return address + span->size;
}

std::optional<std::uint32_t> skip(const vm::Program& program, std::uint32_t address, int count) {
    std::optional<std::uint32_t> at = address;
    for (int i = 0; i < count && at; ++i)
        at = next(program, *at);
    return at;
}

// The program's own code (not the library's): the main program or a routine.
bool ownCode(const vm::Program& program, std::uint32_t pc) {
    const vm::SourceSpan* span = program.spanAt(pc);
    return span && span->isCode && span->file == 0;
}

// `back` is the address after a `call` in the program's own code.
bool isReturnAddress(const vm::Program& program, std::span<const std::uint8_t> memory,
                     std::uint32_t back) {
    const auto callSize = static_cast<std::uint32_t>(
        vm::instructionByOpcode(static_cast<std::uint8_t>(vm::Opcode::Call))->size());
    if (back < callSize || back > program.image.size()) return false;
    const vm::SourceSpan* span = program.spanAt(back - callSize);
    return span && span->isCode && span->file == 0 && span->address == back - callSize &&
           memory[back - callSize] == static_cast<std::uint8_t>(vm::Opcode::Call);
}

bool onStack(std::uint32_t fp) {
    return fp >= 4 && fp + 12 <= vm::kStackTop;
}

} // namespace

const RoutineInfo* DebugInfo::routineAt(std::uint32_t pc) const {
    if (!located) return nullptr;
    for (const RoutineInfo& r : routines)
        if (r.contains(pc)) return &r;
    return nullptr;
}

DebugInfo collectDebugInfo(const Program& program, const vm::SourceLines& sourceLines) {
    DebugInfo info;
    if (!program.block) return info;
    for (const auto& d : program.block->declarations)
        if (d->kind == Declaration::Kind::Variable)
            info.globals.push_back(variable(*d, VariableInfo::Kind::Global, sourceLines));
    collect(*program.block, info, sourceLines);
    return info;
}

void locate(DebugInfo& info, const vm::Program& program) {
    info.located = false;
    const auto address = [&](const std::string& label) -> std::optional<std::uint32_t> {
        const auto it = program.symbols.find(label);
        if (it == program.symbols.end() || it->second.kind != vm::Symbol::Kind::Label)
            return std::nullopt;
        return static_cast<std::uint32_t>(it->second.value);
    };
    for (VariableInfo& g : info.globals) {
        const auto a = address(g.label);
        if (!a) return;
        g.address = *a;
    }
    for (RoutineInfo& r : info.routines) {
        const auto entry = address(r.label), body = address(r.label + ".body"),
                   exit = address(r.label + ".exit");
        if (!entry || !body || !exit) return;
        const auto frameReady = skip(program, *entry, 2), ret = skip(program, *exit, 2);
        const auto end = ret ? next(program, *ret) : std::nullopt;
        if (!frameReady || !end) return;
        r.entry = *entry;
        r.frameReady = *frameReady;
        r.body = *body;
        r.exit = *exit;
        r.ret = *ret;
        r.end = *end;
    }
    info.located = true;
}

std::vector<FrameInfo> frames(const DebugInfo& info, const vm::Program& program,
                              std::span<const std::uint8_t> memory, const vm::Registers& regs) {
    std::vector<FrameInfo> out;
    if (!info.located || memory.size() < vm::kMemorySize) return out;
    std::uint32_t pc = regs.pc;
    std::uint32_t fp = regs.r[14]; // the innermost frame's, or its caller's (see below)
    if (!ownCode(program, pc)) {
        // In the library: it keeps r14, and the call it runs for is the nearest return
        // address into the program's own code on the stack.
        std::uint32_t slot = regs.sp;
        while (slot + 4 <= vm::kStackTop && !isReturnAddress(program, memory, wordAt(memory, slot)))
            slot += 4;
        if (slot + 4 > vm::kStackTop) return out;
        pc = wordAt(memory, slot);
    }
    for (bool innermost = true; out.size() < kMaxFrames; innermost = false) {
        const RoutineInfo* r = info.routineAt(pc);
        if (!r) {
            out.push_back(FrameInfo{nullptr, pc, 0, false});
            return out;
        }
        // Outside its prologue and epilogue r14 is the routine's frame pointer; inside them it
        // is still (or again) the caller's, and the frame is where sp says it will be.
        std::uint32_t own = fp, caller = 0;
        if (innermost && pc < r->frameReady) {
            own = pc == r->entry ? regs.sp - 4 : regs.sp;
            caller = fp;
        } else if (innermost && pc >= r->ret) {
            own = regs.sp - 4;
            caller = fp;
        } else {
            if (!onStack(own)) return {};
            caller = wordAt(memory, own);
        }
        if (!onStack(own)) return {};
        out.push_back(FrameInfo{r, pc, own, true});
        pc = wordAt(memory, own + 4);
        fp = caller;
        if (!ownCode(program, pc)) return {};
    }
    return {};
}

std::optional<std::uint32_t> addressOf(const VariableInfo& v, const FrameInfo& frame) {
    const std::uint32_t size = v.type == Type::Real ? 8 : 4;
    std::int64_t at = v.address;
    if (v.kind != VariableInfo::Kind::Global) {
        if (!frame.hasFrame) return std::nullopt;
        at = static_cast<std::int64_t>(frame.fp) + v.offset;
    }
    if (at < 0 || at + size > vm::kMemorySize) return std::nullopt;
    return static_cast<std::uint32_t>(at);
}

std::string formatValue(const VariableInfo& v, const FrameInfo& frame,
                        std::span<const std::uint8_t> memory) {
    const auto at = addressOf(v, frame);
    const std::uint32_t size = v.type == Type::Real ? 8 : 4;
    if (!at || *at + size > memory.size()) return "?";
    if (v.type == Type::Real) {
        double d = 0;
        std::memcpy(&d, memory.data() + *at, 8);
        char text[40];
        std::snprintf(text, sizeof text, "%.10g", d);
        return text;
    }
    return std::to_string(static_cast<std::int32_t>(wordAt(memory, *at)));
}

} // namespace ofs::pl0
