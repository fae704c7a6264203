// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/panels/commands/log_model.h"

#include "ide/theme.h"

#include <algorithm>

namespace ofs::ide {

LogModel::LogModel(QObject* parent) : QAbstractListModel(parent) {}

void LogModel::append(const std::vector<LogLine>& lines) {
    if (lines.empty()) return;
    lines_.insert(lines_.end(), lines.begin(), lines.end());
    setPresent(std::max(present_s_, lines.back().t_s));
}

void LogModel::clear() {
    beginResetModel();
    lines_.clear();
    shown_ = 0;
    present_s_ = 0;
    endResetModel();
}

void LogModel::setPresent(double t_s) {
    present_s_ = t_s;
    const auto end = std::upper_bound(lines_.begin(), lines_.end(), t_s,
                                      [](double t, const LogLine& l) { return t < l.t_s; });
    const auto shown = static_cast<std::size_t>(end - lines_.begin());
    // Rows count from the newest: the lines that come or go are rows 0 … n-1.
    if (shown > shown_) {
        beginInsertRows({}, 0, static_cast<int>(shown - shown_) - 1);
        shown_ = shown;
        endInsertRows();
    } else if (shown < shown_) {
        beginRemoveRows({}, 0, static_cast<int>(shown_ - shown) - 1);
        shown_ = shown;
        endRemoveRows();
    }
}

QString LogModel::text(int row) const {
    if (row < 0 || row >= rowCount()) return {};
    return lines_[shown_ - 1 - static_cast<std::size_t>(row)].text;
}

int LogModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(shown_);
}

QVariant LogModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid()) return {};
    if (role == Qt::DisplayRole || role == Qt::ToolTipRole) return text(index.row());
    if (role == Qt::FontRole) return monospaceFont(9);
    return {};
}

} // namespace ofs::ide
