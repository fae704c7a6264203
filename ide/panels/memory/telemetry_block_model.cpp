// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/panels/memory/telemetry_block_model.h"

#include "ide/sim/sim_snapshot.h"
#include "ide/theme.h"
#include "vm/memory_map.h"

#include <algorithm>
#include <vector>

namespace ofs::ide {

namespace {

// Telemetry entries in address order, as they lie in memory.
const std::vector<const vm::PredefinedName*>& telemetryNames() {
    static const std::vector<const vm::PredefinedName*> names = [] {
        std::vector<const vm::PredefinedName*> v;
        for (const vm::PredefinedName& p : vm::predefinedNames())
            if (p.kind == vm::PredefinedName::Kind::Telemetry) v.push_back(&p);
        std::sort(v.begin(), v.end(), [](auto* a, auto* b) { return a->value < b->value; });
        return v;
    }();
    return names;
}

QString str(std::string_view s) {
    return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

// The memory map spells units in ASCII; show them as the rest of the IDE does.
QString displayUnit(std::string_view unit) {
    QString u = str(unit);
    u.replace(QStringLiteral("^2"), QStringLiteral("²"));
    u.replace(QStringLiteral("^3"), QStringLiteral("³"));
    return u;
}

} // namespace

TelemetryBlockModel::TelemetryBlockModel(QObject* parent)
    : QAbstractTableModel(parent), memory_(static_cast<qsizetype>(vm::kMemorySize), '\0') {}

void TelemetryBlockModel::setMemory(const QByteArray& memory) {
    memory_ = memory;
    emit dataChanged(index(0, ValueColumn), index(rowCount() - 1, ValueColumn));
}

double TelemetryBlockModel::value(int row) const {
    return readMemoryDouble(memory_, telemetryNames().at(static_cast<std::size_t>(row))->value);
}

int TelemetryBlockModel::rowOf(const QString& name) const {
    const auto& names = telemetryNames();
    for (std::size_t i = 0; i < names.size(); ++i)
        if (str(names[i]->name) == name) return static_cast<int>(i);
    return -1;
}

int TelemetryBlockModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(telemetryNames().size());
}
int TelemetryBlockModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant TelemetryBlockModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) return {};
    const vm::PredefinedName* p = telemetryNames()[static_cast<std::size_t>(index.row())];
    if (role == Qt::ToolTipRole) return str(p->description);
    if (role == Qt::FontRole && index.column() != UnitColumn) return monospaceFont(9);
    if (role == Qt::TextAlignmentRole &&
        (index.column() == ValueColumn || index.column() == AddressColumn))
        return QVariant(Qt::AlignRight | Qt::AlignVCenter);
    if (role != Qt::DisplayRole) return {};
    switch (index.column()) {
    case NameColumn:
        return str(p->name);
    case AddressColumn:
        return QString::number(p->value);
    case ValueColumn:
        return QString::number(value(index.row()), 'g', 6);
    case UnitColumn:
        return displayUnit(p->unit);
    }
    return {};
}

QVariant TelemetryBlockModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    switch (section) {
    case NameColumn:
        return tr("Name");
    case AddressColumn:
        return tr("Address");
    case ValueColumn:
        return tr("Value");
    case UnitColumn:
        return tr("Unit");
    }
    return {};
}

} // namespace ofs::ide
