// SPDX-License-Identifier: GPL-3.0-or-later
// The assembler's errors and warnings for the current file, as a table.
#pragma once

#include "vm/program.h"

#include <QAbstractTableModel>

#include <vector>

namespace ofs::ide {

class ProblemsModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { SeverityColumn, MessageColumn, LineColumn, ColumnColumn, ColumnCount };
    // FileRole: the included file the problem is in; empty for the file itself.
    enum Role { LineRole = Qt::UserRole + 1, ColumnRole, FileRole };

    explicit ProblemsModel(QObject* parent = nullptr);

    void setDiagnostics(const QString& fileName, const std::vector<vm::Diagnostic>& diagnostics);
    const vm::Diagnostic& diagnostic(int row) const {
        return diagnostics_.at(static_cast<std::size_t>(row));
    }
    int errorCount() const;
    int warningCount() const;

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

private:
    QString fileName_;
    std::vector<vm::Diagnostic> diagnostics_;
};

} // namespace ofs::ide
