// SPDX-License-Identifier: GPL-3.0-or-later
// The status bar's permanent fields: the scenario, the flight's clock, the warp, the
// program's and the flight's states, the instruction count; and the busy bar shown while a
// flight is saved or opened (a replay that can take seconds).
#pragma once

#include <QObject>
#include <QString>

class QLabel;
class QMainWindow;
class QProgressBar;
class QWidget;

namespace ofs::ide {

class SimController;
struct SimSnapshot;

// T+hh:mm:ss.sss
QString formatFlightTime(double t_s);

class StatusFields : public QObject {
    Q_OBJECT
public:
    StatusFields(QMainWindow* window, SimController* sim);

    void setSnapshot(const SimSnapshot& snapshot);
    // The fields joined by " | ", for tests.
    [[nodiscard]] QString text() const;
    [[nodiscard]] QWidget* busyIndicator() const;

private:
    QLabel* timeLabel_;
    QLabel* warpLabel_;
    QLabel* vmLabel_;
    QLabel* instructionsLabel_;
    QLabel* backendLabel_;
    QProgressBar* busyBar_;
};

} // namespace ofs::ide
