// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/debugger/breakpoints_model.h"

#include "ide/debugger/breakpoint_condition.h"
#include "ide/debugger/debug_session.h"
#include "ide/editor/code_editor.h"

#include <QColor>
#include <QFont>
#include <QGuiApplication>
#include <QLocale>
#include <QPalette>

#include <algorithm>

namespace ofs::ide {

namespace {

QString hex(quint32 address) {
    return QStringLiteral("0x%1").arg(address, 4, 16, QLatin1Char('0'));
}

QString fromStd(const std::string& s) {
    return QString::fromStdString(s);
}

} // namespace

BreakpointsModel::BreakpointsModel(QObject* parent) : QAbstractTableModel(parent) {}

void BreakpointsModel::setEditors(const QList<CodeEditor*>& editors) {
    editors_.clear();
    for (CodeEditor* e : editors)
        editors_.append(e);
    refreshLines();
}

void BreakpointsModel::refreshLines() {
    beginResetModel();
    lines_.clear();
    for (const QPointer<CodeEditor>& e : editors_) {
        if (!e) continue;
        QList<int> all = e->breakpointLines() + e->disabledBreakpointLines();
        std::sort(all.begin(), all.end());
        for (int line : all) {
            LineRow r{e, line, e->hasBreakpoint(line), e->breakpointCondition(line), {}};
            if (const auto a = DebugSession::addressForLine(e->program(), line)) r.address = *a;
            lines_.push_back(r);
        }
    }
    endResetModel();
}

bool BreakpointsModel::addMemoryWatch(const QString& text, QString* error) {
    ConditionError why;
    const auto watch = parseMemoryWatch(text.toStdString(), &why, program());
    if (!watch) {
        if (error) *error = fromStd(why.text());
        return false;
    }
    return addMemoryWatch(*watch, error);
}

bool BreakpointsModel::addMemoryWatch(const MemoryWatch& watch, QString* error) {
    if (const std::string why = validateMemoryWatch(watch); !why.empty()) {
        if (error) *error = fromStd(why);
        return false;
    }
    const int row = rowCount() - static_cast<int>(flight_.size());
    beginInsertRows({}, row, row);
    memory_.push_back({nextId_++, true, watch, 0});
    endInsertRows();
    emit watchpointsChanged();
    return true;
}

bool BreakpointsModel::addFlightWatch(const QString& text, QString* error) {
    ConditionError why;
    auto watch = parseFlightWatch(text.toStdString(), &why, program());
    if (!watch) {
        if (error) *error = fromStd(why.text());
        return false;
    }
    const int row = rowCount();
    beginInsertRows({}, row, row);
    flight_.push_back({nextId_++, true, std::move(*watch), 0});
    endInsertRows();
    emit watchpointsChanged();
    return true;
}

void BreakpointsModel::removeMemoryWatches() {
    if (memory_.empty()) return;
    const int first = static_cast<int>(lines_.size());
    beginRemoveRows({}, first, first + static_cast<int>(memory_.size()) - 1);
    memory_.clear();
    endRemoveRows();
    emit watchpointsChanged();
}

BreakpointsModel::Kind BreakpointsModel::kindAt(int row) const {
    if (row < static_cast<int>(lines_.size())) return Kind::Line;
    return memoryRow(row) < static_cast<int>(memory_.size()) ? Kind::Memory : Kind::Flight;
}

bool BreakpointsModel::isEnabled(int row) const {
    if (row < 0 || row >= rowCount()) return false;
    switch (kindAt(row)) {
    case Kind::Line:
        return lines_[static_cast<std::size_t>(row)].enabled;
    case Kind::Memory:
        return memory_[static_cast<std::size_t>(memoryRow(row))].enabled;
    case Kind::Flight:
        return flight_[static_cast<std::size_t>(flightRow(row))].enabled;
    }
    return false;
}

bool BreakpointsModel::setEnabled(int row, bool enabled) {
    if (row < 0 || row >= rowCount()) return false;
    switch (kindAt(row)) {
    case Kind::Line: {
        const LineRow& r = lines_[static_cast<std::size_t>(row)];
        if (r.editor) r.editor->setBreakpointEnabled(r.line, enabled); // the editor tells us
        return true;
    }
    case Kind::Memory:
        memory_[static_cast<std::size_t>(memoryRow(row))].enabled = enabled;
        break;
    case Kind::Flight:
        flight_[static_cast<std::size_t>(flightRow(row))].enabled = enabled;
        break;
    }
    changed(row);
    emit watchpointsChanged();
    return true;
}

bool BreakpointsModel::setConditionText(int row, const QString& text, QString* error) {
    if (row < 0 || row >= rowCount()) return false;
    const auto refuse = [&](const QString& why) {
        if (error) *error = why;
        emit editRefused(why);
        return false;
    };
    switch (kindAt(row)) {
    case Kind::Line: {
        const LineRow& r = lines_[static_cast<std::size_t>(row)];
        QString why;
        if (!text.trimmed().isEmpty() &&
            !parseBreakpointCondition(text, &why, r.editor ? &r.editor->program() : nullptr))
            return refuse(why);
        if (r.editor) r.editor->setBreakpointCondition(r.line, text);
        return true;
    }
    case Kind::Memory: {
        MemoryRow& r = memory_[static_cast<std::size_t>(memoryRow(row))];
        MemoryWatch w = r.watch;
        QString valueText = text.trimmed();
        if (valueText.startsWith(QLatin1String("=="))) valueText = valueText.mid(2).trimmed();
        if (valueText.isEmpty() || valueText == QLatin1String("any write")) {
            w.value.reset();
        } else {
            ConditionError why;
            const auto parsed = parseMemoryWatch(QStringLiteral("%1, %2 == %3")
                                                     .arg(w.address)
                                                     .arg(w.size)
                                                     .arg(valueText)
                                                     .toStdString(),
                                                 &why);
            if (!parsed) return refuse(fromStd(why.message));
            w.value = parsed->value;
        }
        r.watch = w;
        break;
    }
    case Kind::Flight: {
        ConditionError why;
        auto parsed = parseFlightWatch(text.toStdString(), &why, program());
        if (!parsed) return refuse(fromStd(why.text()));
        flight_[static_cast<std::size_t>(flightRow(row))].watch = std::move(*parsed);
        break;
    }
    }
    changed(row);
    emit watchpointsChanged();
    return true;
}

QString BreakpointsModel::conditionText(int row) const {
    return data(index(row, ConditionColumn), Qt::EditRole).toString();
}

void BreakpointsModel::removeEntry(int row) {
    if (row < 0 || row >= rowCount()) return;
    if (kindAt(row) == Kind::Line) {
        const LineRow& r = lines_[static_cast<std::size_t>(row)];
        if (r.editor) r.editor->setBreakpoint(r.line, false);
        return;
    }
    beginRemoveRows({}, row, row);
    if (kindAt(row) == Kind::Memory)
        memory_.erase(memory_.begin() + memoryRow(row));
    else
        flight_.erase(flight_.begin() + flightRow(row));
    endRemoveRows();
    emit watchpointsChanged();
}

int BreakpointsModel::hits(int row) const {
    return data(index(row, HitsColumn), Qt::EditRole).toInt();
}

std::optional<std::pair<CodeEditor*, int>> BreakpointsModel::lineAt(int row) const {
    if (row < 0 || row >= static_cast<int>(lines_.size())) return std::nullopt;
    const LineRow& r = lines_[static_cast<std::size_t>(row)];
    if (!r.editor) return std::nullopt;
    return std::pair<CodeEditor*, int>{r.editor.data(), r.line};
}

QList<MemoryWatchpoint> BreakpointsModel::activeMemoryWatches() const {
    QList<MemoryWatchpoint> out;
    for (const MemoryRow& r : memory_)
        if (r.enabled) out.append({r.id, r.watch});
    return out;
}

QList<FlightWatchpoint> BreakpointsModel::activeFlightWatches() const {
    QList<FlightWatchpoint> out;
    for (const FlightRow& r : flight_)
        if (r.enabled) out.append({r.id, r.watch});
    return out;
}

void BreakpointsModel::noteStop(const SimSnapshot& s, const CodeEditor* editor) {
    if (s.pauseReason == PauseReason::None) return;
    firedLine_ = {nullptr, 0};
    firedWatch_ = -1;
    if (s.pauseReason == PauseReason::Breakpoint) {
        for (const LineRow& r : lines_)
            if (r.editor == editor && r.enabled && r.address == s.registers.pc) {
                ++lineHits_[{editor, r.line}];
                firedLine_ = {editor, r.line};
            }
    } else if (s.pauseReason == PauseReason::Watchpoint) {
        for (MemoryRow& r : memory_)
            if (r.id == s.watchId) ++r.hits;
        firedWatch_ = s.watchId;
    } else if (s.pauseReason == PauseReason::FlightWatchpoint) {
        for (FlightRow& r : flight_)
            if (r.id == s.watchId) ++r.hits;
        firedWatch_ = s.watchId;
    }
    if (rowCount() > 0) emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
}

bool BreakpointsModel::firedAt(int row) const {
    switch (kindAt(row)) {
    case Kind::Line: {
        const LineRow& r = lines_[static_cast<std::size_t>(row)];
        return firedLine_.first && firedLine_.first == r.editor.data() &&
               firedLine_.second == r.line;
    }
    case Kind::Memory:
        return firedWatch_ >= 0 &&
               memory_[static_cast<std::size_t>(memoryRow(row))].id == firedWatch_;
    case Kind::Flight:
        return firedWatch_ >= 0 &&
               flight_[static_cast<std::size_t>(flightRow(row))].id == firedWatch_;
    }
    return false;
}

void BreakpointsModel::resetHits() {
    lineHits_.clear();
    firedLine_ = {nullptr, 0};
    firedWatch_ = -1;
    for (MemoryRow& r : memory_)
        r.hits = 0;
    for (FlightRow& r : flight_)
        r.hits = 0;
    if (rowCount() > 0) emit dataChanged(index(0, HitsColumn), index(rowCount() - 1, HitsColumn));
}

int BreakpointsModel::lineHits(const LineRow& r) const {
    return lineHits_.value({r.editor.data(), r.line});
}

void BreakpointsModel::changed(int row) {
    emit dataChanged(index(row, 0), index(row, ColumnCount - 1));
}

int BreakpointsModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(lines_.size() + memory_.size() + flight_.size());
}

int BreakpointsModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant BreakpointsModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) return {};
    const int row = index.row();
    QVariant value;
    switch (kindAt(row)) {
    case Kind::Line:
        value = lineData(lines_[static_cast<std::size_t>(row)], index.column(), role);
        break;
    case Kind::Memory:
        value = memoryData(memory_[static_cast<std::size_t>(memoryRow(row))], index.column(), role);
        break;
    case Kind::Flight:
        value = flightData(flight_[static_cast<std::size_t>(flightRow(row))], index.column(), role);
        break;
    }
    if (value.isValid()) return value;
    if (role == Qt::CheckStateRole && index.column() == KindColumn)
        return isEnabled(row) ? Qt::Checked : Qt::Unchecked;
    if (role == Qt::ForegroundRole && !isEnabled(row))
        return QGuiApplication::palette().color(QPalette::Disabled, QPalette::Text);
    if (role == Qt::FontRole && firedAt(row)) {
        QFont bold;
        bold.setBold(true);
        return bold;
    }
    return {};
}

QVariant BreakpointsModel::lineData(const LineRow& r, int column, int role) const {
    if (role == Qt::ToolTipRole)
        return tr("Stops before the instruction at this line runs%1; double-click goes there")
            .arg(r.condition.isEmpty() ? QString() : tr(", when %1 holds").arg(r.condition));
    if (role != Qt::DisplayRole && role != Qt::EditRole) return {};
    switch (column) {
    case KindColumn:
        return tr("Line");
    case LocationColumn:
        return QStringLiteral("%1:%2").arg(r.editor ? r.editor->displayName() : QString(),
                                           QString::number(r.line));
    case AddressColumn:
        return r.address ? hex(*r.address) : tr("no code");
    case ConditionColumn:
        return r.condition;
    case HitsColumn:
        return lineHits(r);
    }
    return {};
}

QVariant BreakpointsModel::memoryData(const MemoryRow& r, int column, int role) const {
    if (role == Qt::ToolTipRole)
        return tr("Stops after the program writes into these bytes; a value (byte for 1 byte, "
                  "int32 for 4, double for 8) stops only once the bytes hold it");
    if (role != Qt::DisplayRole && role != Qt::EditRole) return {};
    switch (column) {
    case KindColumn:
        return tr("Memory");
    case LocationColumn:
        return r.watch.size == 1 ? tr("1 byte") : tr("%1 bytes").arg(r.watch.size);
    case AddressColumn:
        return hex(r.watch.address);
    case ConditionColumn:
        if (role == Qt::EditRole)
            return r.watch.value
                       ? QString::number(*r.watch.value, 'g', QLocale::FloatingPointShortest)
                       : QString();
        return fromStd(describeMemoryWatchValue(r.watch));
    case HitsColumn:
        return r.hits;
    }
    return {};
}

QVariant BreakpointsModel::flightData(const FlightRow& r, int column, int role) const {
    if (role == Qt::ToolTipRole)
        return tr("Checked after every tick: stops when %1").arg(fromStd(r.watch.describe()));
    if (role != Qt::DisplayRole && role != Qt::EditRole) return {};
    switch (column) {
    case KindColumn:
        return tr("Flight");
    case LocationColumn:
        return QString();
    case AddressColumn:
        return QString();
    case ConditionColumn:
        return fromStd(r.watch.text);
    case HitsColumn:
        return r.hits;
    }
    return {};
}

bool BreakpointsModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (!index.isValid()) return false;
    if (role == Qt::CheckStateRole && index.column() == KindColumn)
        return setEnabled(index.row(), value.toInt() == Qt::Checked);
    if (role == Qt::EditRole && index.column() == ConditionColumn)
        return setConditionText(index.row(), value.toString());
    return false;
}

Qt::ItemFlags BreakpointsModel::flags(const QModelIndex& index) const {
    Qt::ItemFlags f = QAbstractTableModel::flags(index);
    if (!index.isValid()) return f;
    if (index.column() == KindColumn) f |= Qt::ItemIsUserCheckable;
    if (index.column() == ConditionColumn) f |= Qt::ItemIsEditable;
    return f;
}

QVariant BreakpointsModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    switch (section) {
    case KindColumn:
        return tr("Kind");
    case LocationColumn:
        return tr("Where");
    case AddressColumn:
        return tr("Address");
    case ConditionColumn:
        return tr("Condition");
    case HitsColumn:
        return tr("Hits");
    }
    return {};
}

} // namespace ofs::ide
