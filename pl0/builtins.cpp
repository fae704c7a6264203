#include "pl0/builtins.h"

#include "vm/assembler_text.h"
#include "vm/memory_map.h"

#include <vector>

namespace ofs::pl0 {

namespace {

std::vector<Builtin> makeBuiltins() {
    using K = Builtin::Kind;
    // The names outlive the table: the telemetry ones are kept in a static list of strings.
    static std::vector<std::string> telemetryNames;
    std::vector<Builtin> out;
    out.push_back({K::Telemetry, "time", 0, "TM_TIMESTAMP", 1e-3});
    for (const vm::PredefinedName& p : vm::predefinedNames())
        if (p.kind == vm::PredefinedName::Kind::Telemetry && p.name != "TM_TIMESTAMP")
            telemetryNames.push_back(vm::text::toLower(p.name.substr(3)));
    std::size_t k = 0;
    for (const vm::PredefinedName& p : vm::predefinedNames())
        if (p.kind == vm::PredefinedName::Kind::Telemetry && p.name != "TM_TIMESTAMP")
            out.push_back({K::Telemetry, telemetryNames[k++], 0, p.name});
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
            (table[i].kind == Builtin::Kind::Command || table[i].kind == Builtin::Kind::AnyCommand))
            return static_cast<int>(i);
    return findBuiltin(name);
}

} // namespace ofs::pl0
