// SPDX-License-Identifier: GPL-3.0-or-later
// The lines the flight computer printed, oldest first, with their times: the known flight's
// lines, of which those printed by the present moment are shown (after a jump back, fewer), and
// the line being printed, if any, last.
#pragma once

#include "ide/sim/sim_snapshot.h"

#include <QAbstractTableModel>

#include <vector>

namespace ofs::ide {

class ConsoleModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { Time, Text, ColumnCount };

    explicit ConsoleModel(QObject* parent = nullptr);
    // A snapshot's new lines, and how far the present has come; a fresh flight or a new
    // branch starts over.
    void setSnapshot(const SimSnapshot& snapshot);
    void clear();
    // The lines shown, the unfinished one included.
    [[nodiscard]] int shownLines() const { return rowCount(); }
    [[nodiscard]] QString text(int row) const;
    [[nodiscard]] double time_s(int row) const;
    [[nodiscard]] bool unfinished(int row) const;

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

private:
    void setShown(std::size_t finished, const QString& pending, double pending_s);

    std::vector<LogLine> known_; // the known flight's lines, oldest first
    std::size_t finished_ = 0;   // of them, those printed by the present moment
    QString pending_;            // printed since the present's last newline
    double pending_s_ = 0.0;
};

// "T+12.345" for a line's time, and a line's text with its control bytes shown as \xHH.
QString consoleTime(double t_s);
QString consoleText(const QString& text);

} // namespace ofs::ide
