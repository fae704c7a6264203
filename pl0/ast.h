// SPDX-License-Identifier: GPL-3.0-or-later
// The typed syntax tree of a Flight PL/0 program. The parser builds it, the checker resolves
// every name and gives every expression its type, and the code generator walks it.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace ofs::pl0 {

enum class Type { Integer, Real, Boolean, None };
const char* typeName(Type type);

struct Position {
    int line = 0;   // 1-based
    int column = 0; // 1-based
};

struct Declaration;

struct Expression {
    enum class Kind {
        IntLiteral,
        RealLiteral,
        Name,   // a variable, constant or telemetry value
        Call,   // a function: declared or built in
        Unary,  // - + not odd
        Binary, // + - * / mod = # < <= > >= and or
        String, // "text": only as an argument of print
    };
    Kind kind = Kind::IntLiteral;
    Position at;
    std::string op;   // Unary and Binary: the operator as written, in lower case
    std::string name; // Name and Call; String: its bytes
    std::int64_t intValue = 0;
    double realValue = 0.0;
    std::vector<std::unique_ptr<Expression>> operands; // Unary 1, Binary 2, Call its arguments
    int height = 1; // the levels of the tree from here down (set by the parser, which bounds it)
    // Set by the checker.
    Type type = Type::None;
    const Declaration* declaration = nullptr; // a Name or Call that resolved to the program
    int builtin = -1;                         // a built-in function or telemetry value
};

struct Statement {
    enum class Kind { Assign, Call, Block, If, While, WaitUntil, Return, Halt, Empty };
    Kind kind = Kind::Empty;
    Position at;
    std::string name; // Assign: the variable; Call: the procedure
    std::vector<std::unique_ptr<Expression>>
        expressions;                              // Assign/If/While/Wait/Return: 1; Call: args
    std::vector<std::unique_ptr<Statement>> body; // Block; If: then [, else]; While: 1
    // Set by the checker.
    const Declaration* declaration = nullptr;
    int builtin = -1;
};

struct Block;

struct Declaration {
    enum class Kind { Constant, Variable, Parameter, Procedure, Function };
    Kind kind = Kind::Variable;
    Position at;
    std::string name;
    Type type = Type::Integer; // of a variable or constant; a function's result
    std::int64_t intValue = 0; // constants
    double realValue = 0.0;
    std::vector<std::unique_ptr<Declaration>> parameters; // procedures and functions
    std::unique_ptr<Block> block;                         // procedures and functions
    // Set by the checker / code generator.
    int level = 0;     // the body level the name is declared in: 0 the program's globals
    int offset = 0;    // variables in a frame: bytes from the frame pointer
    std::string label; // globals, procedures and functions: the assembly label
    bool used = false;
};

struct Block {
    std::vector<std::unique_ptr<Declaration>> declarations; // constants, variables, routines
    std::unique_ptr<Statement> body;
    int frameBytes = 0; // locals' size (set by the checker)
};

struct Program {
    std::unique_ptr<Block> block;
};

} // namespace ofs::pl0
