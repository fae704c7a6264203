// SPDX-License-Identifier: GPL-3.0-or-later
// The code generator's output and its operand stack (internal to pl0/codegen.cpp): assembly
// lines with the PL/0 line each came from, labels, the PL/0 line comments, and the expression
// temporaries in registers, spilled to the machine's stack (oldest first) when they run out.
#pragma once

#include "pl0/ast.h"
#include "vm/assembler_text.h"
#include "vm/source_lines.h"

#include <cassert>
#include <optional>
#include <string>
#include <vector>

namespace ofs::pl0::codegen {

constexpr int kIntTemps = 13;  // r0-r12
constexpr int kRealTemps = 15; // f0-f14

inline std::string r(int n) {
    return "r" + std::to_string(n);
}
inline std::string f(int n) {
    return "f" + std::to_string(n);
}

// One value on the code generator's operand stack.
struct Operand {
    Type type = Type::Integer; // Boolean values are integers 0 or 1
    int reg = -1;
    bool spilled = false; // on the machine stack (all operands below it are too)
    bool isReal() const { return type == Type::Real; }
};

inline bool isComparison(const std::string& op) {
    return op == "=" || op == "#" || op == "<" || op == "<=" || op == ">" || op == ">=";
}

class Emitter {
public:
    explicit Emitter(const vm::SourceLines& sourceLines) : source_(sourceLines) {}

protected:
    // ---- output -------------------------------------------------------------------------
    void line(const std::string& text) {
        out_.push_back("        " + text);
        map_.push_back(sourceLine_);
    }
    void label(const std::string& name) {
        out_.push_back(name + ":");
        map_.push_back(sourceLine_);
    }
    void comment(const std::string& text) {
        out_.push_back("; " + text);
        map_.push_back(0);
    }
    std::string newLabel(const char* what) {
        return "pl0." + std::string(what) + "." + std::to_string(++labels_);
    }

    // The PL/0 line every following instruction belongs to, announced once as a comment.
    void at(Position p) {
        if (p.line <= 0) return;
        sourceLine_ = p.line;
        if (p.line != commented_) {
            commented_ = p.line;
            const std::string text = p.line <= static_cast<int>(source_.size())
                                         ? std::string(vm::text::trim(source_[p.line - 1]))
                                         : "";
            comment(std::to_string(p.line) + ": " + text);
        }
    }

    // ---- registers ----------------------------------------------------------------------
    int allocate(bool real, bool maySpill = true) {
        for (;;) {
            bool* used = real ? realUsed_ : intUsed_;
            const int n = real ? kRealTemps : kIntTemps;
            for (int i = 0; i < n; ++i)
                if (!used[i]) {
                    used[i] = true;
                    return i;
                }
            if (!maySpill || !spillOldest()) throw std::logic_error("pl0: out of registers");
        }
    }
    void release(const Operand& o) {
        if (o.spilled || o.reg < 0) return;
        (o.isReal() ? realUsed_ : intUsed_)[o.reg] = false;
    }
    std::string name(const Operand& o) const { return o.isReal() ? f(o.reg) : r(o.reg); }

    // Pushes the oldest operand still in a register; false when there is none.
    bool spillOldest() {
        for (Operand& o : stack_)
            if (!o.spilled) {
                line((o.isReal() ? "fpush " : "push ") + name(o));
                release(o);
                o.spilled = true;
                o.reg = -1;
                return true;
            }
        return false;
    }
    void spillAll() {
        while (spillOldest()) {
        }
    }
    // Brings operand `i` back into a register. Only the newest spilled operand is on top of
    // the machine stack, and at most one operand above it holds a register, so no spill.
    void unspill(std::size_t i) {
        Operand& o = stack_[i];
        if (!o.spilled) return;
        assert(i + 1 == stack_.size() || !stack_[i + 1].spilled);
        o.reg = allocate(o.isReal(), false);
        o.spilled = false;
        line((o.isReal() ? "fpop " : "pop ") + name(o));
    }
    Operand& top(int fromTop = 0) {
        return stack_[stack_.size() - 1 - static_cast<std::size_t>(fromTop)];
    }
    void ensureTop() { unspill(stack_.size() - 1); }
    void ensureTopTwo() {
        unspill(stack_.size() - 1);
        unspill(stack_.size() - 2);
    }
    Operand pop() {
        Operand o = stack_.back();
        stack_.pop_back();
        release(o);
        return o;
    }
    void push(Type type, int reg) { stack_.push_back(Operand{type, reg, false}); }

    // An integer operand (in a register) becomes a real: exact, through the bits of 2^52 + x.
    void widen(int fromTop) {
        Operand& o = top(fromTop);
        if (o.type != Type::Integer) return;
        const int fr = allocate(true);
        line("set r15, 0x80000000");
        line("vxor " + r(o.reg) + ", r15");
        line("set r13, pl0.cvt");
        line("st r13, " + r(o.reg));
        line("set r15, 0x43300000");
        line("set r13, pl0.cvt_hi");
        line("st r13, r15");
        line("set r13, pl0.cvt");
        line("fld " + f(fr) + ", r13");
        line("fset f15, 4503601774854144.0    ; 2^52 + 2^31");
        line("fsub " + f(fr) + ", f15");
        intUsed_[o.reg] = false;
        o.type = Type::Real;
        o.reg = fr;
        usesConversion_ = true;
    }
    void widenTo(Type wanted) {
        if (wanted == Type::Real) widen(0);
    }

    // An integer the compiler knows: a literal, an integer constant, or - or + of one, with
    // the value the generated code would compute (wrapping around at 32 bits).
    static std::optional<std::int32_t> knownInteger(const Expression& e) {
        if (e.type != Type::Integer) return std::nullopt;
        if (e.kind == Expression::Kind::IntLiteral) return static_cast<std::int32_t>(e.intValue);
        if (e.kind == Expression::Kind::Name && e.declaration &&
            e.declaration->kind == Declaration::Kind::Constant)
            return static_cast<std::int32_t>(e.declaration->intValue);
        if (e.kind != Expression::Kind::Unary || (e.op != "-" && e.op != "+")) return std::nullopt;
        const std::optional<std::int32_t> v = knownInteger(*e.operands[0]);
        if (!v || e.op == "+") return v;
        return static_cast<std::int32_t>(0u - static_cast<std::uint32_t>(*v));
    }

    // `e`'s value, as a `wanted` where it is an integer the compiler knows and a real is
    // wanted: one fset, not the eleven instructions of widen() (the conversion is exact, so
    // the value is the same).
    const vm::SourceLines& source_;
    std::vector<std::string> out_;
    std::vector<int> map_;
    std::vector<Operand> stack_;
    bool intUsed_[kIntTemps] = {};
    bool realUsed_[kRealTemps] = {};
    int labels_ = 0;
    int sourceLine_ = 0;
    int commented_ = 0;
    int level_ = 0;
    const Declaration* routine_ = nullptr;
    bool usesConversion_ = false, usesTrunc_ = false, usesMath_ = false;
};

} // namespace ofs::pl0::codegen
