// SPDX-License-Identifier: GPL-3.0-or-later
#include "pl0/builtins.h"

#include "vm/telemetry_table.h"

#include <string_view>
#include <vector>

namespace ofs::pl0 {

namespace {

std::vector<Builtin> makeBuiltins() {
    using K = Builtin::Kind;
    std::vector<Builtin> out;
    out.push_back({K::Telemetry, "time", 0, "TM_TIMESTAMP", 1e-3});
    // Every other word by its condition name (vm/telemetry_table.h): altitude reads TM_ALTITUDE.
#define OFS_TM_BUILTIN(name, address, unit, desc, readout, conversion, condition, ...)             \
    if (std::string_view(#name) != "TM_TIMESTAMP")                                                 \
        out.push_back({K::Telemetry, condition, 0, #name});
    OFS_TELEMETRY_TABLE(OFS_TM_BUILTIN)
#undef OFS_TM_BUILTIN
    for (std::string_view f : {"sqrt", "sin", "cos", "tan", "atan", "asin", "acos", "exp", "ln"})
        out.push_back({K::LibraryCall, f, 1, f});
    out.push_back({K::LibraryCall, "atan2", 2, "atan2"});
    out.push_back({K::LibraryCall, "pow", 2, "pow"});
    out.push_back({K::Abs, "abs", 1, {}});
    out.push_back({K::Min, "min", 2, {}});
    out.push_back({K::Max, "max", 2, {}});
    out.push_back({K::Trunc, "trunc", 1, {}});
    out.push_back({K::Command, "thrust", 1, "CMD_THRUST"});
    out.push_back({K::Command, "rotate_x", 1, "CMD_ROT_X"});
    out.push_back({K::Command, "rotate_y", 1, "CMD_ROT_Y"});
    out.push_back({K::Command, "rotate_z", 1, "CMD_ROT_Z"});
    out.push_back({K::Command, "gyro_x", 1, "CMD_GYRO_X"});
    out.push_back({K::Command, "gyro_y", 1, "CMD_GYRO_Y"});
    out.push_back({K::Command, "gyro_z", 1, "CMD_GYRO_Z"});
    out.push_back({K::AnyCommand, "cmd", 2, {}});
    out.push_back({K::Print, "print", -1, {}});
    out.push_back({K::Sleep, "sleep", 1, {}});
    return out;
}

} // namespace

std::span<const Builtin> builtins() {
    static const std::vector<Builtin> table = makeBuiltins();
    return table;
}

int findBuiltin(std::string_view name) {
    const auto table = builtins();
    for (std::size_t i = 0; i < table.size(); ++i)
        if (table[i].name == name) return static_cast<int>(i);
    return -1;
}

int findBuiltinProcedure(std::string_view name) {
    const auto table = builtins();
    for (std::size_t i = 0; i < table.size(); ++i)
        if (table[i].name == name &&
            (table[i].kind == Builtin::Kind::Command ||
             table[i].kind == Builtin::Kind::AnyCommand || table[i].kind == Builtin::Kind::Print ||
             table[i].kind == Builtin::Kind::Sleep))
            return static_cast<int>(i);
    return findBuiltin(name);
}

} // namespace ofs::pl0
