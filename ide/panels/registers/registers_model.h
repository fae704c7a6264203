// SPDX-License-Identifier: GPL-3.0-or-later
// r0–r15, f0–f15, ZF, CF, PC and SP as a table; what the last step changed is highlighted.
#pragma once

#include "ide/theme.h"
#include "vm/machine.h"

#include <QAbstractTableModel>

#include <bitset>

namespace ofs::ide {

class RegistersModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { NameColumn, ValueColumn, HexColumn, SignedColumn, ColumnCount };
    static constexpr int kFloatRow = 16;
    static constexpr int kZfRow = 32;
    static constexpr int kCfRow = 33;
    static constexpr int kPcRow = 34;
    static constexpr int kSpRow = 35;
    static constexpr int kRowCount = 36;

    explicit RegistersModel(QObject* parent = nullptr);

    // `markChanges` false (a fresh load): nothing is highlighted.
    void setRegisters(const vm::Registers& registers, bool markChanges = true);
    // The stack's top, for SP's "bytes used": the flight's telemetry base (a legacy
    // recording's is kLegacyTelemetryBase).
    void setStackTop(std::uint32_t top) { stackTop_ = top; }
    const vm::Registers& registers() const { return regs_; }
    bool isChanged(int row) const {
        return row >= 0 && row < kRowCount && changed_[static_cast<std::size_t>(row)];
    }
    void setTheme(Theme theme);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

private:
    QString text(int row, int column) const;

    vm::Registers regs_;
    std::uint32_t stackTop_ = vm::kStackTop;
    std::bitset<kRowCount> changed_;
    Theme theme_ = Theme::Light;
};

} // namespace ofs::ide
