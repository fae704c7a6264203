// SPDX-License-Identifier: GPL-3.0-or-later
// The Call Stack view's rows: each frame on the VM's stack (ide/debugger/call_stack.h),
// innermost first, with the subroutine's label and where it returns to.
#pragma once

#include "ide/debugger/call_stack.h"

#include <QAbstractTableModel>

#include <memory>

namespace ofs::pl0 {
struct Pl0Program;
}

namespace ofs::ide {

class CallStackModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { RoutineColumn, ReturnColumn, SlotColumn, ColumnCount };

    explicit CallStackModel(QObject* parent = nullptr);

    // `top`: the stack's top, the flight's telemetry base.
    void setStack(std::shared_ptr<const vm::Program> program, std::span<const std::uint8_t> memory,
                  std::uint32_t sp, std::uint32_t top = vm::kStackTop);
    void clear();
    // A Flight PL/0 program's routines are named as in its source ("fact(n: integer)").
    void setPl0Program(std::shared_ptr<const pl0::Pl0Program> program);
    const std::vector<CallFrame>& frames() const { return frames_; }

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

private:
    // "sqrt", "loop+4", or the bare address: where `address` is in the program's labels.
    QString place(std::uint32_t address) const;
    // "leo.asm:42" for the line of `address`.
    QString lineOf(std::uint32_t address) const;

    std::shared_ptr<const vm::Program> program_;
    std::vector<CallFrame> frames_;
    std::shared_ptr<const pl0::Pl0Program> pl0_;
};

} // namespace ofs::ide
