// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/panels/problems/problems_model.h"

#include <QApplication>
#include <QStyle>

#include <algorithm>

namespace ofs::ide {

ProblemsModel::ProblemsModel(QObject* parent) : QAbstractTableModel(parent) {}

void ProblemsModel::setDiagnostics(const QString& fileName,
                                   const std::vector<vm::Diagnostic>& diagnostics) {
    beginResetModel();
    fileName_ = fileName;
    diagnostics_ = diagnostics;
    // Errors first, then by position: what stops assembly is what the user fixes first.
    std::stable_sort(diagnostics_.begin(), diagnostics_.end(),
                     [](const vm::Diagnostic& a, const vm::Diagnostic& b) {
                         if (a.severity != b.severity)
                             return a.severity == vm::Diagnostic::Severity::Error;
                         return std::tie(a.line, a.column) < std::tie(b.line, b.column);
                     });
    endResetModel();
}

int ProblemsModel::errorCount() const {
    return static_cast<int>(
        std::count_if(diagnostics_.begin(), diagnostics_.end(),
                      [](const auto& d) { return d.severity == vm::Diagnostic::Severity::Error; }));
}

int ProblemsModel::warningCount() const {
    return static_cast<int>(diagnostics_.size()) - errorCount();
}

int ProblemsModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(diagnostics_.size());
}

int ProblemsModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant ProblemsModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) return {};
    const vm::Diagnostic& d = diagnostics_[static_cast<std::size_t>(index.row())];
    const bool error = d.severity == vm::Diagnostic::Severity::Error;
    if (role == LineRole) return d.line;
    if (role == ColumnRole) return d.column;
    if (role == FileRole) return QString::fromStdString(d.file);
    if (role == Qt::ToolTipRole)
        return QString::fromStdString(formatDiagnostic(fileName_.toStdString(), d));
    switch (index.column()) {
    case SeverityColumn:
        if (role == Qt::DisplayRole) return error ? tr("error") : tr("warning");
        if (role == Qt::DecorationRole)
            return QApplication::style()->standardIcon(error ? QStyle::SP_MessageBoxCritical
                                                             : QStyle::SP_MessageBoxWarning);
        break;
    case MessageColumn:
        if (role == Qt::DisplayRole) {
            QString text = QString::fromStdString(d.message);
            if (!d.hint.empty()) text += QStringLiteral(" — ") + QString::fromStdString(d.hint);
            if (!d.file.empty())
                text = QStringLiteral("%1:%2: ").arg(QString::fromStdString(d.file)).arg(d.line) +
                       text;
            return text;
        }
        break;
    case LineColumn:
        if (role == Qt::DisplayRole) return d.line;
        break;
    case ColumnColumn:
        if (role == Qt::DisplayRole) return d.column;
        break;
    }
    return {};
}

QVariant ProblemsModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    switch (section) {
    case SeverityColumn:
        return tr("Kind");
    case MessageColumn:
        return tr("Message");
    case LineColumn:
        return tr("Line");
    case ColumnColumn:
        return tr("Col");
    }
    return {};
}

} // namespace ofs::ide
