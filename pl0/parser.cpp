// SPDX-License-Identifier: GPL-3.0-or-later
#include "pl0/parser.h"

#include <algorithm>
#include <array>

namespace ofs::pl0 {

namespace {

constexpr std::array kKeywords = {"const", "var",   "procedure", "function", "begin", "end",
                                  "if",    "then",  "else",      "while",    "do",    "call",
                                  "odd",   "and",   "or",        "not",      "mod",   "return",
                                  "wait",  "until", "halt",      "integer",  "real"};

bool isKeyword(const std::string& s) {
    for (const char* k : kKeywords)
        if (s == k) return true;
    return false;
}

class Parser {
public:
    Parser(const std::vector<Token>& tokens, Diagnostics& diagnostics)
        : tokens_(tokens), diagnostics_(diagnostics) {}

    Program program() {
        Program p;
        p.block = block();
        if (!accept(".")) {
            if (!failed_)
                error(peek(), "the program must end with '.'", "put a '.' after the last 'end'");
        } else if (peek().kind != Token::Kind::End) {
            error(peek(), "text after the program's final '.'");
        }
        return p;
    }

private:
    // ---- tokens -------------------------------------------------------------------------
    const Token& peek(int ahead = 0) const {
        const std::size_t i = std::min(pos_ + static_cast<std::size_t>(ahead), tokens_.size() - 1);
        return tokens_[i];
    }
    bool at(std::string_view text) const {
        const Token& t = peek();
        return (t.kind == Token::Kind::Symbol || t.kind == Token::Kind::Name) && t.text == text;
    }
    bool accept(std::string_view text) {
        if (!at(text)) return false;
        ++pos_;
        return true;
    }
    const Token& next() {
        const Token& t = peek();
        if (pos_ < tokens_.size() - 1) ++pos_;
        return t;
    }
    bool expect(std::string_view text, std::string_view where) {
        if (accept(text)) return true;
        std::string hint;
        if (text == ";") hint = "statements and declarations are separated by ';'";
        if (text == ":=" && at("=")) hint = "assignment is ':=' ('=' compares)";
        if (text == "then" || text == "do")
            hint = "after the condition comes '" + std::string(text) + "'";
        error(peek(),
              "expected '" + std::string(text) + "' " + std::string(where) + ", found " +
                  describe(peek()),
              hint);
        return false;
    }
    static std::string describe(const Token& t) {
        if (t.kind == Token::Kind::End) return "the end of the file";
        if (t.kind == Token::Kind::String) return "a string";
        return "'" + t.text + "'";
    }
    void error(const Token& t, std::string message, std::string hint = {}) {
        // One error per place: later ones at the same token are consequences.
        if (failed_ && t.line == lastLine_ && t.column == lastColumn_) return;
        diagnostics_.error(t.line, t.column, t.length, std::move(message), std::move(hint));
        failed_ = true;
        lastLine_ = t.line;
        lastColumn_ = t.column;
    }
    static Position where(const Token& t) { return {t.line, t.column}; }

    // Skips to a token a statement or declaration can resume at.
    void synchronize() {
        while (peek().kind != Token::Kind::End && !at(";") && !at("end") && !at("."))
            next();
    }

    bool enter(const Token& t) {
        if (++depth_ <= kMaxNesting) return true;
        error(t, "nested too deeply (more than " + std::to_string(kMaxNesting) + " levels)",
              "split it into procedures or functions");
        return false;
    }
    void leave() { --depth_; }

    std::string name(std::string_view what) {
        const Token& t = peek();
        if (t.kind == Token::Kind::Name && !isKeyword(t.text)) {
            next();
            return t.text;
        }
        error(t, "expected " + std::string(what) + ", found " + describe(t),
              t.kind == Token::Kind::Name ? "'" + t.text + "' is a keyword" : std::string());
        return {};
    }

    // ---- declarations -------------------------------------------------------------------
    std::unique_ptr<Block> block() {
        auto b = std::make_unique<Block>();
        if (!enter(peek())) {
            synchronize();
            leave();
            return b;
        }
        if (accept("const")) constants(*b);
        if (accept("var")) variables(*b, Declaration::Kind::Variable);
        while (at("procedure") || at("function"))
            routine(*b);
        b->body = statement();
        leave();
        return b;
    }

    void constants(Block& b) {
        do {
            auto d = std::make_unique<Declaration>();
            d->kind = Declaration::Kind::Constant;
            d->at = where(peek());
            d->name = name("a constant's name");
            if (!accept("=")) {
                expect("=", "after the constant's name");
                synchronize();
                break;
            }
            const bool negative = accept("-");
            if (!negative) accept("+");
            const Token& v = peek();
            if (v.kind == Token::Kind::Integer) {
                d->type = Type::Integer;
                d->intValue = negative ? -v.intValue : v.intValue;
                if (!negative && v.intValue > 2147483647)
                    error(v, "integer " + v.text + " does not fit in 32 bits",
                          std::string(kMaxIntegerHint));
                next();
            } else if (v.kind == Token::Kind::Real) {
                d->type = Type::Real;
                d->realValue = negative ? -v.realValue : v.realValue;
                next();
            } else {
                error(v, "a constant's value must be a number, found " + describe(v));
                synchronize();
            }
            if (!d->name.empty()) b.declarations.push_back(std::move(d));
        } while (accept(","));
        if (!expect(";", "after the constants")) synchronize(), accept(";");
    }

    Type typeName() {
        if (accept("integer")) return Type::Integer;
        if (accept("real")) return Type::Real;
        error(peek(), "expected a type ('integer' or 'real'), found " + describe(peek()));
        return Type::Integer;
    }

    // `a, b: real` — a group of names with one type (untyped: integer, as in PL/0).
    void nameGroup(std::vector<std::unique_ptr<Declaration>>& into, Declaration::Kind kind) {
        std::vector<std::unique_ptr<Declaration>> group;
        do {
            auto d = std::make_unique<Declaration>();
            d->kind = kind;
            d->at = where(peek());
            d->name = name(kind == Declaration::Kind::Parameter ? "a parameter's name"
                                                                : "a variable's name");
            if (d->name.empty()) break;
            group.push_back(std::move(d));
        } while (accept(","));
        Type type = Type::Integer;
        if (accept(":")) type = typeName();
        for (auto& d : group) {
            d->type = type;
            into.push_back(std::move(d));
        }
    }

    void variables(Block& b) { variables(b, Declaration::Kind::Variable); }
    void variables(Block& b, Declaration::Kind kind) {
        // `var a, b: real; n: integer;` — groups until something that is not a name.
        do {
            nameGroup(b.declarations, kind);
            if (!expect(";", "after the variables")) {
                synchronize();
                accept(";");
            }
        } while (peek().kind == Token::Kind::Name && !isKeyword(peek().text));
    }

    void routine(Block& b) {
        const bool function = at("function");
        next(); // procedure or function
        auto d = std::make_unique<Declaration>();
        d->kind = function ? Declaration::Kind::Function : Declaration::Kind::Procedure;
        d->at = where(peek());
        d->name = name(function ? "the function's name" : "the procedure's name");
        if (accept("(")) {
            if (!at(")")) {
                do
                    nameGroup(d->parameters, Declaration::Kind::Parameter);
                while (accept(";") || accept(","));
            }
            expect(")", "after the parameters");
        }
        if (function) {
            if (expect(":", "before the function's result type"))
                d->type = typeName();
            else
                d->type = Type::Real;
        } else {
            d->type = Type::None;
        }
        if (!expect(";", "after the heading")) synchronize(), accept(";");
        d->block = block();
        if (!expect(";", std::string("after the ") + (function ? "function" : "procedure"))) {
            synchronize();
            accept(";");
        }
        b.declarations.push_back(std::move(d));
    }

    // ---- statements ---------------------------------------------------------------------
    std::unique_ptr<Statement> statement() {
        heightReported_ = false; // one "expression too long" per statement
        auto s = std::make_unique<Statement>();
        const Token& t = peek();
        s->at = where(t);
        if (!enter(t)) {
            synchronize();
            leave();
            return s;
        }
        if (t.kind == Token::Kind::Name && !isKeyword(t.text)) {
            s->name = next().text;
            if (accept(":=")) {
                s->kind = Statement::Kind::Assign;
                s->expressions.push_back(expression());
            } else if (at("(") || at(";") || at("end") || at(".") || at("else")) {
                // A procedure called without `call`: `thrust(0.3)`, `ascend`.
                s->kind = Statement::Kind::Call;
                arguments(s->expressions);
            } else {
                expect(":=", "after the variable's name");
                synchronize();
            }
        } else if (accept("call")) {
            s->kind = Statement::Kind::Call;
            s->name = name("the procedure's name");
            arguments(s->expressions);
        } else if (accept("begin")) {
            s->kind = Statement::Kind::Block;
            s->body.push_back(statement());
            while (accept(";"))
                s->body.push_back(statement());
            if (!accept("end")) {
                if (peek().kind == Token::Kind::Name && !isKeyword(peek().text))
                    error(peek(), "expected ';' or 'end', found " + describe(peek()),
                          "statements are separated by ';'");
                else
                    expect("end", "to close 'begin'");
                synchronize();
                accept("end");
            }
        } else if (accept("if")) {
            s->kind = Statement::Kind::If;
            s->expressions.push_back(expression());
            expect("then", "after the condition");
            s->body.push_back(statement());
            if (accept("else")) s->body.push_back(statement());
        } else if (accept("while")) {
            s->kind = Statement::Kind::While;
            s->expressions.push_back(expression());
            expect("do", "after the condition");
            s->body.push_back(statement());
        } else if (accept("wait")) {
            s->kind = Statement::Kind::WaitUntil;
            expect("until", "after 'wait'");
            s->expressions.push_back(expression());
        } else if (accept("return")) {
            s->kind = Statement::Kind::Return;
            if (!at(";") && !at("end") && !at(".") && !at("else"))
                s->expressions.push_back(expression());
        } else if (accept("halt")) {
            s->kind = Statement::Kind::Halt;
        } else {
            s->kind = Statement::Kind::Empty; // PL/0 allows an empty statement
        }
        leave();
        return s;
    }

    void arguments(std::vector<std::unique_ptr<Expression>>& into) {
        if (!accept("(")) return;
        if (!at(")")) {
            do
                into.push_back(expression());
            while (accept(","));
        }
        expect(")", "after the arguments");
    }

    // ---- expressions (lowest precedence first) ------------------------------------------
    std::unique_ptr<Expression> expression() {
        if (!enter(peek())) {
            synchronize();
            leave();
            return literal0();
        }
        auto e = orExpression();
        leave();
        return e;
    }

    std::unique_ptr<Expression> binary(const Token& op, std::unique_ptr<Expression> l,
                                       std::unique_ptr<Expression> r) {
        auto e = std::make_unique<Expression>();
        e->kind = Expression::Kind::Binary;
        e->at = where(op);
        e->op = op.text == "<>" ? "#" : op.text;
        e->operands.push_back(std::move(l));
        e->operands.push_back(std::move(r));
        return bounded(op, std::move(e));
    }

    // `e` with its height, or, past kMaxExpressionHeight, an error at `at` and a leaf in its
    // place: a chain of 60,000 terms is parsed to its end in a loop but never becomes a tree
    // deeper than the limit, which the passes over it (and its destructor) recurse through.
    std::unique_ptr<Expression> bounded(const Token& at, std::unique_ptr<Expression> e) {
        for (const auto& operand : e->operands)
            e->height = std::max(e->height, operand->height + 1);
        if (e->height <= kMaxExpressionHeight) return e;
        if (!heightReported_) {
            heightReported_ = true;
            error(at,
                  "expression too long: more than " + std::to_string(kMaxExpressionHeight) +
                      " levels of operators",
                  "split the expression with a variable: t := a + b + …; x := t + …");
        }
        auto leaf = std::make_unique<Expression>();
        leaf->kind = Expression::Kind::IntLiteral;
        leaf->at = e->at;
        return leaf;
    }

    std::unique_ptr<Expression> orExpression() {
        auto e = andExpression();
        while (at("or")) {
            const Token& op = next();
            e = binary(op, std::move(e), andExpression());
        }
        return e;
    }
    std::unique_ptr<Expression> andExpression() {
        auto e = notExpression();
        while (at("and")) {
            const Token& op = next();
            e = binary(op, std::move(e), notExpression());
        }
        return e;
    }
    std::unique_ptr<Expression> notExpression() {
        if (at("not")) {
            const Token& op = next();
            if (!enter(op)) {
                leave();
                return literal0();
            }
            auto e = unary(op, notExpression());
            leave();
            return e;
        }
        return relation();
    }
    std::unique_ptr<Expression> relation() {
        if (at("odd")) {
            const Token& op = next();
            return unary(op, additive());
        }
        auto e = additive();
        for (const char* rel : {"=", "#", "<>", "<", "<=", ">", ">="})
            if (at(rel)) {
                const Token& op = next();
                return binary(op, std::move(e), additive());
            }
        return e;
    }
    std::unique_ptr<Expression> additive() {
        auto e = term();
        while (at("+") || at("-")) {
            const Token& op = next();
            e = binary(op, std::move(e), term());
        }
        return e;
    }
    std::unique_ptr<Expression> term() {
        auto e = factor();
        while (at("*") || at("/") || at("mod")) {
            const Token& op = next();
            e = binary(op, std::move(e), factor());
        }
        return e;
    }
    std::unique_ptr<Expression> unary(const Token& op, std::unique_ptr<Expression> operand) {
        auto e = std::make_unique<Expression>();
        e->kind = Expression::Kind::Unary;
        e->at = where(op);
        e->op = op.text;
        e->operands.push_back(std::move(operand));
        return bounded(op, std::move(e));
    }
    std::unique_ptr<Expression> literal0() {
        auto e = std::make_unique<Expression>();
        e->kind = Expression::Kind::IntLiteral;
        e->at = where(peek());
        return e;
    }
    // `negated`: right after a unary '-', where 2147483648 may stand (for -2147483648).
    std::unique_ptr<Expression> factor(bool negated = false) {
        const Token& t = peek();
        if (at("-") || at("+")) {
            next();
            if (!enter(t)) {
                leave();
                return literal0();
            }
            auto e = unary(t, factor(t.text == "-"));
            leave();
            return e;
        }
        auto e = std::make_unique<Expression>();
        e->at = where(t);
        if (t.kind == Token::Kind::Integer) {
            e->kind = Expression::Kind::IntLiteral;
            e->intValue = t.intValue;
            if (!negated && t.intValue > 2147483647)
                error(t, "integer " + t.text + " does not fit in 32 bits",
                      std::string(kMaxIntegerHint));
            next();
        } else if (t.kind == Token::Kind::Real) {
            e->kind = Expression::Kind::RealLiteral;
            e->realValue = t.realValue;
            next();
        } else if (t.kind == Token::Kind::String) {
            e->kind = Expression::Kind::String; // the checker allows it in print only
            e->name = next().text;
        } else if (t.kind == Token::Kind::Name && !isKeyword(t.text)) {
            e->name = next().text;
            if (at("(")) {
                e->kind = Expression::Kind::Call;
                arguments(e->operands);
                e = bounded(t, std::move(e));
            } else {
                e->kind = Expression::Kind::Name;
            }
        } else if (accept("(")) {
            e = expression();
            expect(")", "to close '('");
        } else {
            error(t, "expected a value, found " + describe(t));
            e->kind = Expression::Kind::IntLiteral;
            if (t.kind != Token::Kind::End && !at(";") && !at("end") && !at(".")) next();
        }
        return e;
    }

    const std::vector<Token>& tokens_;
    Diagnostics& diagnostics_;
    std::size_t pos_ = 0;
    int depth_ = 0;
    bool failed_ = false;
    bool heightReported_ = false;
    int lastLine_ = 0, lastColumn_ = 0;
};

} // namespace

Program parse(const std::vector<Token>& tokens, Diagnostics& diagnostics) {
    return Parser(tokens, diagnostics).program();
}

} // namespace ofs::pl0
