// SPDX-License-Identifier: GPL-3.0-or-later
// The Variables dock's rows: a Flight PL/0 program's globals and one frame's parameters and
// locals (the innermost unless another is picked in the dock's call stack), each with its
// type and value, read from the snapshot's memory through the compiler's debug info
// (pl0/debug_info.h). A value the last step changed is highlighted, as in the Registers dock.
#pragma once

#include "ide/theme.h"
#include "pl0/debug_info.h"

#include <QAbstractTableModel>
#include <QByteArray>
#include <QHash>

#include <memory>

namespace ofs::pl0 {
struct Pl0Program;
}

namespace ofs::ide {

class VariablesModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { NameColumn, TypeColumn, ValueColumn, ColumnCount };

    explicit VariablesModel(QObject* parent = nullptr);

    // `program` null (an assembly program): no rows. `markChanges` false (a fresh load):
    // nothing is highlighted.
    void setState(std::shared_ptr<const pl0::Pl0Program> program, const QByteArray& memory,
                  const vm::Registers& registers, bool markChanges = true);
    void clear();
    void setTheme(Theme theme);
    bool hasProgram() const { return program_ != nullptr; }

    // The calls the program is in, innermost first (the last is the main program), and the
    // one whose variables are shown.
    const std::vector<pl0::FrameInfo>& frames() const { return frames_; }
    // "fact(n: integer): integer, line 6" for frame `index`.
    QString frameText(int index) const;
    int selectedFrame() const { return selected_; }
    void selectFrame(int index);

    // For a variable's row: is it what the last step changed; and the row of `name` (the
    // selected frame's before the globals), -1 if none.
    bool isChanged(int row) const;
    int rowOf(const QString& name) const;
    bool isHeader(int row) const;

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

signals:
    void framesChanged();

private:
    struct Row {
        QString name, type, value, tip;
        QString key; // the variable in its frame: what a change is compared by
        bool header = false;
        bool changed = false;
    };
    void rebuild(bool markChanges);
    void addVariables(const std::vector<pl0::VariableInfo>& vars, const pl0::FrameInfo& frame,
                      const QString& scope, const QString& what);

    std::shared_ptr<const pl0::Pl0Program> program_;
    QByteArray memory_;
    std::vector<pl0::FrameInfo> frames_;
    int selected_ = 0;
    std::vector<Row> rows_;
    QHash<QString, QString> previous_; // key -> value at the previous state
    Theme theme_ = Theme::Light;
};

} // namespace ofs::ide
