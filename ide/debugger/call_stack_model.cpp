// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/debugger/call_stack_model.h"

#include "ide/theme.h"
#include "pl0/compiler.h"

#include <QFileInfo>

namespace ofs::ide {

namespace {
QString hex4(std::uint32_t v) {
    return QStringLiteral("0x") + QStringLiteral("%1").arg(v, 4, 16, QLatin1Char('0')).toUpper();
}
} // namespace

CallStackModel::CallStackModel(QObject* parent) : QAbstractTableModel(parent) {}

void CallStackModel::setStack(std::shared_ptr<const vm::Program> program,
                              std::span<const std::uint8_t> memory, std::uint32_t sp,
                              std::uint32_t top) {
    std::vector<CallFrame> frames =
        program ? callStack(*program, memory, sp, top) : std::vector<CallFrame>{};
    const bool same = program == program_ && frames.size() == frames_.size();
    program_ = std::move(program);
    if (same) {
        frames_ = std::move(frames);
        if (!frames_.empty()) emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
        return;
    }
    beginResetModel();
    frames_ = std::move(frames);
    endResetModel();
}

void CallStackModel::setPl0Program(std::shared_ptr<const pl0::Pl0Program> program) {
    pl0_ = std::move(program);
}

void CallStackModel::clear() {
    beginResetModel();
    frames_.clear();
    endResetModel();
}

int CallStackModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(frames_.size());
}

int CallStackModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QString CallStackModel::place(std::uint32_t address) const {
    if (!program_) return hex4(address);
    if (pl0_)
        for (const pl0::RoutineInfo& r : pl0_->compiled.debug.routines)
            if (pl0_->compiled.debug.located && r.entry == address)
                return QString::fromStdString(r.signature);
    if (const auto label = program_->labelAt(address)) return QString::fromStdString(*label);
    // The nearest label before it, and how far past it.
    const std::pair<const std::string, vm::Symbol>* best = nullptr;
    for (const auto& entry : program_->symbols)
        if (entry.second.kind == vm::Symbol::Kind::Label && entry.second.value <= address &&
            (!best || entry.second.value > best->second.value))
            best = &entry;
    if (!best) return hex4(address);
    return QStringLiteral("%1+%2")
        .arg(QString::fromStdString(best->first))
        .arg(address - static_cast<std::uint32_t>(best->second.value));
}

QString CallStackModel::lineOf(std::uint32_t address) const {
    const vm::SourceSpan* span = program_ ? program_->spanAt(address) : nullptr;
    if (!span) return {};
    const QString file =
        QFileInfo(QString::fromStdString(program_->fileNameOf(span->file))).fileName();
    return file.isEmpty() ? tr("line %1").arg(span->line)
                          : QStringLiteral("%1:%2").arg(file).arg(span->line);
}

QVariant CallStackModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) return {};
    const CallFrame& f = frames_[static_cast<std::size_t>(index.row())];
    if (role == Qt::DisplayRole) {
        switch (index.column()) {
        case RoutineColumn:
            return place(f.target);
        case ReturnColumn: {
            const QString line = lineOf(f.callAddress);
            return place(f.returnAddress) +
                   (line.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(line));
        }
        case SlotColumn:
            return hex4(f.slot);
        }
    }
    if (role == Qt::ToolTipRole)
        return tr("%1 was called at %2 and returns to %3; its return address is at %4 on the "
                  "stack")
            .arg(place(f.target), hex4(f.callAddress), hex4(f.returnAddress), hex4(f.slot));
    if (role == Qt::FontRole) return monospaceFont(9);
    return {};
}

QVariant CallStackModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    switch (section) {
    case RoutineColumn:
        return tr("Subroutine");
    case ReturnColumn:
        return tr("Returns to");
    case SlotColumn:
        return tr("At");
    }
    return {};
}

} // namespace ofs::ide
