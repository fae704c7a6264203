// SPDX-License-Identifier: GPL-3.0-or-later
#include "vm/memory_map.h"

namespace ofs::vm {

namespace {

constexpr PredefinedName kNames[] = {
#define OFS_TM_ENTRY(name, address, unit, desc, ...)                                               \
    {PredefinedName::Kind::Telemetry, #name, address, unit, desc},
    OFS_TELEMETRY_TABLE(OFS_TM_ENTRY)
#undef OFS_TM_ENTRY
#define OFS_CMD_ENTRY(name, code, desc) {PredefinedName::Kind::Command, #name, code, "", desc},
        OFS_COMMAND_TABLE(OFS_CMD_ENTRY)
#undef OFS_CMD_ENTRY
};

} // namespace

std::span<const PredefinedName> predefinedNames() {
    return kNames;
}

const PredefinedName* findPredefinedName(std::string_view name) {
    for (const auto& entry : kNames)
        if (entry.name == name) return &entry;
    return nullptr;
}

const PredefinedName* telemetryAt(std::uint32_t address) {
    for (const auto& entry : kNames)
        if (entry.kind == PredefinedName::Kind::Telemetry && address >= entry.value &&
            address < entry.value + 8)
            return &entry;
    return nullptr;
}

} // namespace ofs::vm
