// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/panels/registers/registers_model.h"

#include <QFont>

#include <bit>
#include <cstdint>

namespace ofs::ide {

namespace {
QString hex(std::uint64_t value, int digits) {
    return QStringLiteral("0x") +
           QStringLiteral("%1").arg(value, digits, 16, QLatin1Char('0')).toUpper();
}
} // namespace

RegistersModel::RegistersModel(QObject* parent) : QAbstractTableModel(parent) {}

void RegistersModel::setRegisters(const vm::Registers& registers, bool markChanges) {
    std::bitset<kRowCount> changed;
    if (markChanges) {
        for (int i = 0; i < 16; ++i) {
            changed[static_cast<std::size_t>(i)] = registers.r[i] != regs_.r[i];
            // Bitwise, so a NaN that stays NaN is not "changed" and -0 vs 0 is.
            changed[static_cast<std::size_t>(kFloatRow + i)] =
                std::bit_cast<std::uint64_t>(registers.f[i]) !=
                std::bit_cast<std::uint64_t>(regs_.f[i]);
        }
        changed[kZfRow] = registers.zf != regs_.zf;
        changed[kCfRow] = registers.cf != regs_.cf;
        changed[kPcRow] = registers.pc != regs_.pc;
        changed[kSpRow] = registers.sp != regs_.sp;
    }
    regs_ = registers;
    changed_ = changed;
    emit dataChanged(index(0, 0), index(kRowCount - 1, ColumnCount - 1));
}

void RegistersModel::setTheme(Theme theme) {
    theme_ = theme;
    emit dataChanged(index(0, 0), index(kRowCount - 1, ColumnCount - 1));
}

int RegistersModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : kRowCount;
}
int RegistersModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QString RegistersModel::text(int row, int column) const {
    if (row < kFloatRow) {
        const std::uint32_t v = regs_.r[row];
        switch (column) {
        case NameColumn:
            return QStringLiteral("r%1").arg(row);
        case ValueColumn:
            return QString::number(v);
        case HexColumn:
            return hex(v, 8);
        case SignedColumn:
            return QString::number(static_cast<std::int32_t>(v));
        }
    } else if (row < kZfRow) {
        const double v = regs_.f[row - kFloatRow];
        switch (column) {
        case NameColumn:
            return QStringLiteral("f%1").arg(row - kFloatRow);
        case ValueColumn:
            return QString::number(v, 'g', 12);
        case HexColumn:
            return hex(std::bit_cast<std::uint64_t>(v), 16);
        case SignedColumn:
            return {};
        }
    } else if (row == kZfRow || row == kCfRow) {
        const bool v = row == kZfRow ? regs_.zf : regs_.cf;
        if (column == NameColumn)
            return row == kZfRow ? QStringLiteral("ZF") : QStringLiteral("CF");
        if (column == ValueColumn) return v ? QStringLiteral("1") : QStringLiteral("0");
    } else if (row == kPcRow) {
        if (column == NameColumn) return QStringLiteral("PC");
        if (column == ValueColumn) return QString::number(regs_.pc);
        if (column == HexColumn) return hex(regs_.pc, 4);
    } else if (row == kSpRow) {
        if (column == NameColumn) return QStringLiteral("SP");
        if (column == ValueColumn) return QString::number(regs_.sp);
        if (column == HexColumn) return hex(regs_.sp, 4);
        // How many bytes the stack holds: what a push or a call added, in the unit they use.
        if (column == SignedColumn && regs_.sp <= stackTop_)
            return tr("%n byte(s) used", nullptr, static_cast<int>(stackTop_ - regs_.sp));
    }
    return {};
}

QVariant RegistersModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= kRowCount) return {};
    const int row = index.row();
    switch (role) {
    case Qt::DisplayRole:
        return text(row, index.column());
    case Qt::TextAlignmentRole:
        return index.column() == NameColumn ? QVariant(Qt::AlignLeft | Qt::AlignVCenter)
                                            : QVariant(Qt::AlignRight | Qt::AlignVCenter);
    case Qt::BackgroundRole:
        if (changed_[static_cast<std::size_t>(row)]) return themeColors(theme_).changed;
        return {};
    case Qt::FontRole: {
        QFont font = monospaceFont(9);
        if (changed_[static_cast<std::size_t>(row)] || index.column() == NameColumn)
            font.setBold(true);
        return font;
    }
    case Qt::ToolTipRole:
        if (row < kFloatRow) return tr("32-bit integer register r%1").arg(row);
        if (row < kZfRow) return tr("64-bit floating-point register f%1").arg(row - kFloatRow);
        if (row == kZfRow) return tr("zero flag: the last cmp/fcmp found equal values");
        if (row == kCfRow) return tr("carry flag: the last cmp/fcmp found a < b");
        if (row == kPcRow) return tr("program counter: the address of the next instruction");
        return tr("stack pointer: the last value pushed; %1 when the stack is empty")
            .arg(vm::kStackTop);
    }
    return {};
}

QVariant RegistersModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    switch (section) {
    case NameColumn:
        return tr("Reg");
    case ValueColumn:
        return tr("Value");
    case HexColumn:
        return tr("Hex");
    case SignedColumn:
        return tr("Signed");
    }
    return {};
}

} // namespace ofs::ide
