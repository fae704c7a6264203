// SPDX-License-Identifier: GPL-3.0-or-later
// The status bar's permanent fields: the scenario, the flight's clock, the warp, the
// program's and the flight's states, the instruction count; and the busy bar shown while a
// flight is saved or opened (a replay that can take seconds).
#pragma once

#include <QObject>
#include <QString>

#include <cstdint>
#include <functional>

class QLabel;
class QMainWindow;
class QProgressBar;
class QWidget;

namespace ofs::ide {

class SimController;
struct SimSnapshot;

// T+hh:mm:ss.sss
QString formatFlightTime(double t_s);

// Where the program is, for the status bar: "line 12", "line 3 of math.asm"; empty when the
// address maps to no line.
using LineOfAddress = std::function<QString(std::uint32_t address)>;

// The program's state in words: "running", "paused at line 12", "halted · flight running",
// "faulted at line 3", "ready" (loaded, at T+0), "no program".
QString programStateText(const SimSnapshot& snapshot, const LineOfAddress& lineOf);

class StatusFields : public QObject {
    Q_OBJECT
public:
    StatusFields(QMainWindow* window, SimController* sim);

    void setSnapshot(const SimSnapshot& snapshot);
    void setLineOfAddress(LineOfAddress lineOf) { lineOf_ = std::move(lineOf); }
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
    LineOfAddress lineOf_;
};

} // namespace ofs::ide
