// SPDX-License-Identifier: GPL-3.0-or-later
#include "pl0/checker.h"

#include "pl0/builtins.h"

#include <map>
#include <set>

namespace ofs::pl0 {

namespace {

bool numeric(Type t) {
    return t == Type::Integer || t == Type::Real;
}

int sizeOf(Type t) {
    return t == Type::Real ? 8 : 4;
}

std::string kindName(const Declaration& d) {
    switch (d.kind) {
    case Declaration::Kind::Constant:
        return "constant";
    case Declaration::Kind::Variable:
        return "variable";
    case Declaration::Kind::Parameter:
        return "parameter";
    case Declaration::Kind::Procedure:
        return "procedure";
    case Declaration::Kind::Function:
        return "function";
    }
    return {};
}

class Checker {
public:
    explicit Checker(Diagnostics& diagnostics) : diagnostics_(diagnostics) {}

    void program(Program& p) {
        if (!p.block) return;
        routine_ = nullptr;
        block(*p.block, 0, nullptr);
    }

private:
    struct Scope {
        std::map<std::string, Declaration*> names;
    };

    // ---- scopes -------------------------------------------------------------------------
    void declare(Declaration& d, int level) {
        d.level = level;
        Scope& scope = scopes_.back();
        if (const auto it = scope.names.find(d.name); it != scope.names.end()) {
            diagnostics_.error(d.at.line, d.at.column, static_cast<int>(d.name.size()),
                               "'" + d.name + "' is already declared in this block",
                               "the first is the " + kindName(*it->second) + " on line " +
                                   std::to_string(it->second->at.line));
            return;
        }
        scope.names[d.name] = &d;
    }

    Declaration* lookup(const std::string& name) {
        for (auto s = scopes_.rbegin(); s != scopes_.rend(); ++s)
            if (const auto it = s->names.find(name); it != s->names.end()) return it->second;
        return nullptr;
    }

    std::string nearest(const std::string& name) {
        std::vector<std::string> candidates;
        for (const Scope& s : scopes_)
            for (const auto& [n, d] : s.names)
                candidates.push_back(n);
        for (const Builtin& b : builtins())
            candidates.emplace_back(b.name);
        const std::string n = nearestName(name, candidates);
        return n.empty() ? std::string() : "did you mean '" + n + "'?";
    }

    std::string uniqueLabel(const std::string& prefix, const std::string& name) {
        std::string label = prefix + name;
        for (int k = 2; !labels_.insert(label).second; ++k)
            label = prefix + name + "." + std::to_string(k);
        return label;
    }

    // ---- blocks -------------------------------------------------------------------------
    // `level`: the level of the block's own names (0 the program's globals); `owner`: the
    // procedure or function whose body this is.
    void block(Block& b, int level, Declaration* owner) {
        scopes_.emplace_back();
        int frame = 0;
        if (owner) {
            // Parameters above the frame pointer: saved fp (0), return address (4), static
            // link (8), then the arguments, the last pushed lowest.
            int offset = 12;
            for (auto p = owner->parameters.rbegin(); p != owner->parameters.rend(); ++p) {
                (*p)->offset = offset;
                offset += sizeOf((*p)->type);
            }
            for (auto& p : owner->parameters)
                declare(*p, level);
        }
        for (auto& d : b.declarations) {
            declare(*d, level);
            if (d->kind == Declaration::Kind::Variable) {
                if (level == 0) {
                    d->label = uniqueLabel("v.", d->name);
                } else {
                    frame += sizeOf(d->type);
                    d->offset = -frame;
                }
            } else if (d->kind == Declaration::Kind::Procedure ||
                       d->kind == Declaration::Kind::Function) {
                d->label = uniqueLabel("p.", d->name);
                Declaration* saved = routine_;
                routine_ = d.get();
                if (d->block) block(*d->block, level + 1, d.get());
                routine_ = saved;
            }
        }
        b.frameBytes = frame;
        routine_ = owner;
        if (b.body) statement(*b.body);
        warnUnused(scopes_.back());
        scopes_.pop_back();
    }

    void warnUnused(const Scope& scope) {
        for (const auto& [name, d] : scope.names)
            if (!d->used &&
                (d->kind == Declaration::Kind::Variable || d->kind == Declaration::Kind::Constant))
                diagnostics_.warning(d->at.line, d->at.column, static_cast<int>(name.size()),
                                     kindName(*d) + " '" + name + "' is never used");
    }

    // ---- statements ---------------------------------------------------------------------
    // True when the statement never finishes normally (return, halt): what follows is dead.
    bool statement(Statement& s) {
        switch (s.kind) {
        case Statement::Kind::Assign:
            assign(s);
            return false;
        case Statement::Kind::Call:
            call(s);
            return false;
        case Statement::Kind::Block: {
            bool ended = false;
            for (auto& inner : s.body) {
                if (ended && inner->kind != Statement::Kind::Empty) {
                    diagnostics_.warning(inner->at.line, inner->at.column, 1, "unreachable code",
                                         "it follows a return or halt");
                    ended = false; // once per block
                }
                ended |= statement(*inner);
            }
            return ended;
        }
        case Statement::Kind::If: {
            condition(*s.expressions[0], "if");
            const bool thenEnds = statement(*s.body[0]);
            const bool elseEnds = s.body.size() > 1 && statement(*s.body[1]);
            return thenEnds && elseEnds;
        }
        case Statement::Kind::While:
            condition(*s.expressions[0], "while");
            statement(*s.body[0]);
            return false;
        case Statement::Kind::WaitUntil:
            condition(*s.expressions[0], "wait until");
            return false;
        case Statement::Kind::Return:
            returnStatement(s);
            return true;
        case Statement::Kind::Halt:
            return true;
        case Statement::Kind::Empty:
            return false;
        }
        return false;
    }

    void condition(Expression& e, const char* where) {
        const Type t = expression(e);
        if (t != Type::Boolean && t != Type::None)
            diagnostics_.error(e.at.line, e.at.column, 1,
                               std::string("the condition of '") + where +
                                   "' must be true or false, not " + typeName(t),
                               "compare it, for example 'x # 0' or 'altitude > 100'");
    }

    void assign(Statement& s) {
        Expression& value = *s.expressions[0];
        const Type t = expression(value);
        Declaration* d = lookup(s.name);
        if (!d) {
            if (findBuiltin(s.name) >= 0)
                diagnostics_.error(
                    s.at.line, s.at.column, static_cast<int>(s.name.size()),
                    "'" + s.name + "' is read-only",
                    "telemetry and built-ins cannot be assigned; declare a variable");
            else
                diagnostics_.error(s.at.line, s.at.column, static_cast<int>(s.name.size()),
                                   "'" + s.name + "' is not declared", nearest(s.name));
            return;
        }
        if (d->kind != Declaration::Kind::Variable && d->kind != Declaration::Kind::Parameter) {
            diagnostics_.error(s.at.line, s.at.column, static_cast<int>(s.name.size()),
                               "cannot assign to " + kindName(*d) + " '" + s.name + "'",
                               "only variables and parameters can be assigned");
            return;
        }
        d->used = true;
        s.declaration = d;
        assignable(value, t, d->type, "'" + s.name + "'");
    }

    // An integer widens to a real; nothing else converts implicitly.
    void assignable(const Expression& value, Type from, Type to, const std::string& what) {
        if (from == Type::None || from == to || (from == Type::Integer && to == Type::Real)) return;
        std::string hint;
        if (from == Type::Real && to == Type::Integer) hint = "use trunc(...) to drop the fraction";
        diagnostics_.error(value.at.line, value.at.column, 1,
                           std::string("type mismatch: ") + what + " is " + typeName(to) +
                               ", the value is " + typeName(from),
                           hint);
    }

    void call(Statement& s) {
        Declaration* d = lookup(s.name);
        const int b = d ? -1 : findBuiltinProcedure(s.name);
        const bool printing =
            b >= 0 && builtins()[static_cast<std::size_t>(b)].kind == Builtin::Kind::Print;
        for (auto& a : s.expressions)
            if (!printing || a->kind != Expression::Kind::String) expression(*a);
        const int len = static_cast<int>(s.name.size());
        if (printing) {
            s.builtin = b;
            printArguments(s.expressions);
            return;
        }
        if (b >= 0) {
            const Builtin& bi = builtins()[static_cast<std::size_t>(b)];
            if (bi.kind != Builtin::Kind::Command && bi.kind != Builtin::Kind::AnyCommand &&
                bi.kind != Builtin::Kind::Sleep) {
                diagnostics_.error(s.at.line, s.at.column, len,
                                   "'" + s.name + "' is a value, not a procedure",
                                   "use it in an expression, for example 'x := " + s.name +
                                       (bi.arity ? "(...)'" : "'"));
                return;
            }
            s.builtin = b;
            builtinArguments(s.name, bi, s.expressions, s.at);
            return;
        }
        if (!d) {
            diagnostics_.error(s.at.line, s.at.column, len, "'" + s.name + "' is not declared",
                               nearest(s.name));
            return;
        }
        d->used = true;
        if (d->kind != Declaration::Kind::Procedure) {
            diagnostics_.error(s.at.line, s.at.column, len,
                               "'" + s.name + "' is a " + kindName(*d) + ", not a procedure",
                               d->kind == Declaration::Kind::Function
                                   ? "use its value, for example 'x := " + s.name + "(...)'"
                                   : std::string());
            return;
        }
        s.declaration = d;
        userArguments(*d, s.expressions, s.at);
    }

    // print's arguments: strings (taken as they are) and numbers; a condition has no value.
    void printArguments(const std::vector<std::unique_ptr<Expression>>& args) {
        for (const auto& a : args)
            if (a->kind != Expression::Kind::String && a->type == Type::Boolean)
                diagnostics_.error(a->at.line, a->at.column, 1,
                                   "'print' takes strings and numbers, not boolean",
                                   "a condition has no value to print: if c then print(\"yes\") "
                                   "else print(\"no\")");
    }

    std::string signature(const Declaration& d) {
        std::string out = d.name + "(";
        for (std::size_t i = 0; i < d.parameters.size(); ++i)
            out += (i ? "; " : "") + d.parameters[i]->name + ": " + typeName(d.parameters[i]->type);
        out += ")";
        if (d.kind == Declaration::Kind::Function) out += std::string(": ") + typeName(d.type);
        return out;
    }

    void userArguments(const Declaration& d, std::vector<std::unique_ptr<Expression>>& args,
                       Position at) {
        if (args.size() != d.parameters.size()) {
            diagnostics_.error(at.line, at.column, static_cast<int>(d.name.size()),
                               "'" + d.name + "' takes " + std::to_string(d.parameters.size()) +
                                   " argument" + (d.parameters.size() == 1 ? "" : "s") + ", not " +
                                   std::to_string(args.size()),
                               "it is declared as " + signature(d));
            return;
        }
        for (std::size_t i = 0; i < args.size(); ++i)
            assignable(*args[i], args[i]->type, d.parameters[i]->type,
                       "parameter '" + d.parameters[i]->name + "' of " + d.name);
    }

    Type builtinArguments(const std::string& name, const Builtin& b,
                          std::vector<std::unique_ptr<Expression>>& args, Position at) {
        if (static_cast<int>(args.size()) != b.arity) {
            diagnostics_.error(at.line, at.column, static_cast<int>(name.size()),
                               "'" + name + "' takes " + std::to_string(b.arity) + " argument" +
                                   (b.arity == 1 ? "" : "s") + ", not " +
                                   std::to_string(args.size()));
            return Type::None;
        }
        for (auto& a : args)
            if (!numeric(a->type) && a->type != Type::None) {
                diagnostics_.error(a->at.line, a->at.column, 1,
                                   "'" + name + "' takes numbers, not " +
                                       std::string(typeName(a->type)));
                return Type::None;
            }
        switch (b.kind) {
        case Builtin::Kind::Abs:
            return args[0]->type;
        case Builtin::Kind::Min:
        case Builtin::Kind::Max:
            return args[0]->type == Type::Integer && args[1]->type == Type::Integer ? Type::Integer
                                                                                    : Type::Real;
        case Builtin::Kind::Trunc:
            return Type::Integer;
        case Builtin::Kind::AnyCommand:
            if (args[0]->type != Type::Integer)
                diagnostics_.error(args[0]->at.line, args[0]->at.column, 1,
                                   "type mismatch: the command code is integer, the value is " +
                                       std::string(typeName(args[0]->type)));
            return Type::None;
        case Builtin::Kind::Command:
        case Builtin::Kind::Sleep:
            return Type::None;
        default:
            return Type::Real;
        }
    }

    void returnStatement(Statement& s) {
        Type t = Type::None;
        if (!s.expressions.empty()) t = expression(*s.expressions[0]);
        if (!routine_) {
            diagnostics_.error(s.at.line, s.at.column, 6, "'return' outside a function",
                               "the main program ends with its last statement (or 'halt')");
            return;
        }
        if (routine_->kind == Declaration::Kind::Procedure) {
            if (!s.expressions.empty())
                diagnostics_.error(s.at.line, s.at.column, 6,
                                   "procedure '" + routine_->name + "' returns no value",
                                   "declare it as a function to return a value");
            return;
        }
        if (s.expressions.empty()) {
            diagnostics_.error(s.at.line, s.at.column, 6,
                               "function '" + routine_->name + "' must return a " +
                                   typeName(routine_->type));
            return;
        }
        assignable(*s.expressions[0], t, routine_->type, "the result of " + routine_->name);
    }

    // ---- expressions --------------------------------------------------------------------
    Type expression(Expression& e) {
        e.type = infer(e);
        return e.type;
    }

    Type infer(Expression& e) {
        switch (e.kind) {
        case Expression::Kind::IntLiteral:
            return Type::Integer;
        case Expression::Kind::RealLiteral:
            return Type::Real;
        case Expression::Kind::Name:
            return name(e);
        case Expression::Kind::Call:
            return callExpression(e);
        case Expression::Kind::Unary:
            return unaryType(e);
        case Expression::Kind::Binary:
            return binaryType(e);
        case Expression::Kind::String:
            diagnostics_.error(e.at.line, e.at.column, 1, "a string can only be printed",
                               "strings have no value in an expression; print one with "
                               "print(\"text\", x)");
            return Type::None;
        }
        return Type::None;
    }

    Type name(Expression& e) {
        const int len = static_cast<int>(e.name.size());
        if (Declaration* d = lookup(e.name)) {
            d->used = true;
            if (d->kind == Declaration::Kind::Procedure || d->kind == Declaration::Kind::Function) {
                diagnostics_.error(e.at.line, e.at.column, len,
                                   "'" + e.name + "' is a " + kindName(*d) + ", not a value",
                                   d->kind == Declaration::Kind::Function
                                       ? "call it with its arguments: " + signature(*d)
                                       : std::string());
                return Type::None;
            }
            e.declaration = d;
            return d->type;
        }
        const int b = findBuiltin(e.name);
        if (b >= 0 && builtins()[static_cast<std::size_t>(b)].kind == Builtin::Kind::Telemetry) {
            e.builtin = b;
            return Type::Real;
        }
        if (b >= 0) {
            diagnostics_.error(e.at.line, e.at.column, len, "'" + e.name + "' needs its arguments",
                               "for example " + e.name + "(x)");
            return Type::None;
        }
        diagnostics_.error(e.at.line, e.at.column, len, "'" + e.name + "' is not declared",
                           nearest(e.name));
        return Type::None;
    }

    Type callExpression(Expression& e) {
        for (auto& a : e.operands)
            expression(*a);
        const int len = static_cast<int>(e.name.size());
        if (Declaration* d = lookup(e.name)) {
            d->used = true;
            if (d->kind != Declaration::Kind::Function) {
                diagnostics_.error(e.at.line, e.at.column, len,
                                   "'" + e.name + "' is a " + kindName(*d) +
                                       (d->kind == Declaration::Kind::Procedure
                                            ? " and has no value"
                                            : ", it cannot be called"),
                                   d->kind == Declaration::Kind::Procedure
                                       ? "call it as a statement: call " + e.name
                                       : std::string());
                return Type::None;
            }
            e.declaration = d;
            userArguments(*d, e.operands, e.at);
            return d->type;
        }
        const int b = findBuiltin(e.name);
        if (b < 0) {
            diagnostics_.error(e.at.line, e.at.column, len, "'" + e.name + "' is not declared",
                               nearest(e.name));
            return Type::None;
        }
        const Builtin& bi = builtins()[static_cast<std::size_t>(b)];
        if (bi.kind == Builtin::Kind::Telemetry || bi.kind == Builtin::Kind::Command ||
            bi.kind == Builtin::Kind::AnyCommand || bi.kind == Builtin::Kind::Print ||
            bi.kind == Builtin::Kind::Sleep) {
            diagnostics_.error(e.at.line, e.at.column, len,
                               bi.kind == Builtin::Kind::Telemetry
                                   ? "'" + e.name + "' is a telemetry value, not a function"
                                   : "'" + e.name + "' is a procedure and has no value",
                               bi.kind == Builtin::Kind::Telemetry
                                   ? "write it without parentheses"
                                   : "write it as a statement: " + e.name + "(...)");
            return Type::None;
        }
        e.builtin = b;
        return builtinArguments(e.name, bi, e.operands, e.at);
    }

    Type unaryType(Expression& e) {
        const Type t = expression(*e.operands[0]);
        if (t == Type::None) return t;
        if (e.op == "not") {
            if (t == Type::Boolean) return t;
            mismatch(e, "'not' needs true or false", t);
            return Type::None;
        }
        if (e.op == "odd") {
            if (t == Type::Integer) return Type::Boolean;
            mismatch(e, "'odd' needs an integer", t);
            return Type::None;
        }
        if (numeric(t)) return t;
        mismatch(e, "'" + e.op + "' needs a number", t);
        return Type::None;
    }

    void mismatch(const Expression& e, const std::string& what, Type found) {
        diagnostics_.error(e.at.line, e.at.column, static_cast<int>(e.op.size()),
                           "type mismatch: " + what + ", not " + typeName(found));
    }

    Type binaryType(Expression& e) {
        const Type l = expression(*e.operands[0]);
        const Type r = expression(*e.operands[1]);
        if (l == Type::None || r == Type::None) return Type::None;
        const std::string& op = e.op;
        const auto bad = [&](const std::string& needs) {
            diagnostics_.error(e.at.line, e.at.column, static_cast<int>(op.size()),
                               "type mismatch: '" + op + "' " + needs + ", not " + typeName(l) +
                                   " and " + typeName(r));
            return Type::None;
        };
        if (op == "and" || op == "or")
            return l == Type::Boolean && r == Type::Boolean
                       ? Type::Boolean
                       : bad("needs true or false on both sides");
        if (!numeric(l) || !numeric(r)) return bad("needs numbers");
        if (op == "=" || op == "#" || op == "<" || op == "<=" || op == ">" || op == ">=")
            return Type::Boolean;
        if (op == "mod")
            return l == Type::Integer && r == Type::Integer ? Type::Integer : bad("needs integers");
        return l == Type::Integer && r == Type::Integer ? Type::Integer : Type::Real;
    }

    Diagnostics& diagnostics_;
    std::vector<Scope> scopes_;
    std::set<std::string> labels_;
    Declaration* routine_ = nullptr;
};

} // namespace

const char* typeName(Type type) {
    switch (type) {
    case Type::Integer:
        return "integer";
    case Type::Real:
        return "real";
    case Type::Boolean:
        return "boolean";
    case Type::None:
        return "nothing";
    }
    return "";
}

void check(Program& program, Diagnostics& diagnostics) {
    Checker(diagnostics).program(program);
}

} // namespace ofs::pl0
