// SPDX-License-Identifier: GPL-3.0-or-later
// The Telemetry dock: a table view of TelemetryModel.
#pragma once

#include <QDockWidget>

class QTableView;

namespace ofs::ide {

class TelemetryModel;

class TelemetryDock : public QDockWidget {
    Q_OBJECT
public:
    explicit TelemetryDock(TelemetryModel* model, QWidget* parent = nullptr);
    QTableView* view() const { return view_; }
    // Pixels the view lacks to show the rows down to Period without scrolling (negative: to
    // spare).
    int missingHeight() const;

private:
    QTableView* view_;
};

} // namespace ofs::ide
