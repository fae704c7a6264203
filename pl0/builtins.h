// SPDX-License-Identifier: GPL-3.0-or-later
// What a Flight PL/0 program can use without declaring it: telemetry values (read-only), the
// math library's functions, the rocket's commands and print.
#pragma once

#include "pl0/ast.h"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace ofs::pl0 {

struct Builtin {
    enum class Kind {
        Telemetry,   // a real read from the telemetry block
        LibraryCall, // math.asm's routine: real arguments in f0.., the result in f0
        Abs,
        Min,
        Max,
        Trunc,
        Command,    // a procedure that puts one command on the bus
        AnyCommand, // cmd(code, value)
        Print,      // print(a, b, …): strings and numbers on the console, then the line ends
        Sleep,      // sleep(ms): the program waits that many milliseconds of simulated time
    };
    Kind kind;
    std::string_view name;
    int arity = 0;           // print: any number
    std::string_view target; // the telemetry or command name, or the library routine
    double scale = 1.0;      // telemetry: time is kept in milliseconds, read in seconds
};

std::span<const Builtin> builtins();
// The index into builtins() of `name` (lower case), or -1. `thrust` is both a telemetry value
// and a command: a statement asks for a procedure, an expression for a value.
int findBuiltin(std::string_view name);
int findBuiltinProcedure(std::string_view name);

} // namespace ofs::pl0
