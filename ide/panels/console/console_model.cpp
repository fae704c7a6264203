// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/panels/console/console_model.h"

#include "ide/theme.h"

#include <QFont>

#include <algorithm>

namespace ofs::ide {

ConsoleModel::ConsoleModel(QObject* parent) : QAbstractTableModel(parent) {}

void ConsoleModel::setSnapshot(const SimSnapshot& s) {
    const bool fresh = s.runState == RunState::Stopped && s.ticks == 0 && s.instructions == 0;
    if (fresh || s.historyRestarts || s.runState == RunState::NoProgram) known_.clear();
    known_.insert(known_.end(), s.newConsole.begin(), s.newConsole.end());
    const auto finished =
        static_cast<std::size_t>(std::min<std::uint64_t>(s.consoleLines, known_.size()));
    setShown(finished, s.consolePending, s.t_s);
}

void ConsoleModel::clear() {
    beginResetModel();
    known_.clear();
    finished_ = 0;
    pending_.clear();
    endResetModel();
}

void ConsoleModel::setShown(std::size_t finished, const QString& pending, double pending_s) {
    const int before = rowCount();
    const int after = static_cast<int>(finished) + (pending.isEmpty() ? 0 : 1);
    // Appending is the common case while running: insert the new rows; anything else resets.
    const bool appends = finished >= finished_ && pending_.isEmpty();
    const bool inserts = appends && after > before;
    if (inserts) beginInsertRows({}, before, after - 1);
    if (!appends) beginResetModel();
    finished_ = finished;
    pending_ = pending;
    pending_s_ = pending_s;
    if (inserts) endInsertRows();
    if (!appends) endResetModel();
}

QString ConsoleModel::text(int row) const {
    if (row < 0 || row >= rowCount()) return {};
    if (unfinished(row)) return pending_;
    return known_[static_cast<std::size_t>(row)].text;
}

double ConsoleModel::time_s(int row) const {
    if (row < 0 || row >= rowCount()) return 0.0;
    if (unfinished(row)) return pending_s_;
    return known_[static_cast<std::size_t>(row)].t_s;
}

bool ConsoleModel::unfinished(int row) const {
    return !pending_.isEmpty() && row == static_cast<int>(finished_);
}

int ConsoleModel::rowCount(const QModelIndex& parent) const {
    if (parent.isValid()) return 0;
    return static_cast<int>(finished_) + (pending_.isEmpty() ? 0 : 1);
}

int ConsoleModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant ConsoleModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid()) return {};
    const int row = index.row();
    if (role == Qt::DisplayRole || role == Qt::ToolTipRole) {
        if (index.column() == Time) return consoleTime(time_s(row));
        const QString shown = consoleText(text(row));
        return unfinished(row) && role == Qt::ToolTipRole
                   ? tr("%1 (not ended by a newline yet)").arg(shown)
                   : shown;
    }
    if (role == Qt::FontRole) {
        QFont font = monospaceFont(9);
        font.setItalic(unfinished(row));
        return font;
    }
    if (role == Qt::TextAlignmentRole && index.column() == Time)
        return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
    return {};
}

QVariant ConsoleModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    return section == Time ? tr("Time") : tr("Text");
}

QString consoleTime(double t_s) {
    return QStringLiteral("T+%1").arg(t_s, 0, 'f', 3);
}

QString consoleText(const QString& text) {
    QString out;
    out.reserve(text.size());
    for (const QChar c : text) {
        const char16_t u = c.unicode();
        if ((u < 0x20 && u != u'\t') || (u >= 0x7F && u <= 0x9F))
            out += QStringLiteral("\\x") +
                   QString::number(static_cast<int>(u), 16).toUpper().rightJustified(2, u'0');
        else
            out += c;
    }
    return out;
}

} // namespace ofs::ide
