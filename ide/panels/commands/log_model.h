// SPDX-License-Identifier: GPL-3.0-or-later
// A timestamped log (the executed commands, the flight's events), newest first.
#pragma once

#include "ide/sim/sim_snapshot.h"

#include <QAbstractListModel>

#include <vector>

namespace ofs::ide {

class LogModel : public QAbstractListModel {
    Q_OBJECT
public:
    explicit LogModel(QObject* parent = nullptr);
    void append(const std::vector<LogLine>& lines);
    void clear();
    // Row 0 is the newest line.
    QString text(int row) const;

    int rowCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;

private:
    std::vector<LogLine> lines_; // oldest first; rows are reversed
};

} // namespace ofs::ide
