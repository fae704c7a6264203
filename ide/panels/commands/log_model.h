// SPDX-License-Identifier: GPL-3.0-or-later
// A timestamped log (the executed commands, the flight's events), newest first, cut at the
// present: after going back in time the lines of the known future are kept (they come back as
// the flight flies on) but not shown, as the list said at that moment.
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
    // The flight's present: lines after it are hidden until it reaches them again.
    void setPresent(double t_s);
    // Row 0 is the newest line shown.
    QString text(int row) const;

    int rowCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;

private:
    std::vector<LogLine> lines_; // oldest first (in time order); rows are reversed
    std::size_t shown_ = 0;      // lines_[0, shown_) are at or before the present
    double present_s_ = 0;
};

} // namespace ofs::ide
