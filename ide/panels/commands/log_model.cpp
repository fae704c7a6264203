// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/panels/commands/log_model.h"

#include "ide/theme.h"

namespace ofs::ide {

LogModel::LogModel(QObject* parent) : QAbstractListModel(parent) {}

void LogModel::append(const std::vector<LogLine>& lines) {
    if (lines.empty()) return;
    beginInsertRows({}, 0, static_cast<int>(lines.size()) - 1);
    lines_.insert(lines_.end(), lines.begin(), lines.end());
    endInsertRows();
}

void LogModel::clear() {
    beginResetModel();
    lines_.clear();
    endResetModel();
}

QString LogModel::text(int row) const {
    if (row < 0 || row >= rowCount()) return {};
    return lines_[lines_.size() - 1 - static_cast<std::size_t>(row)].text;
}

int LogModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(lines_.size());
}

QVariant LogModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid()) return {};
    if (role == Qt::DisplayRole || role == Qt::ToolTipRole) return text(index.row());
    if (role == Qt::FontRole) return monospaceFont(9);
    return {};
}

} // namespace ofs::ide
