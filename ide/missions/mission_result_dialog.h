// SPDX-License-Identifier: GPL-3.0-or-later
// The result of a mission passed: when, each objective's moment, each score with the personal
// best before this flight and whether this one beats it. Not modal: the flight stays there to
// be looked at; Next Mission opens the Missions window on the next rung of the ladder.
#pragma once

#include "engine/conditions/mission.h"
#include "engine/io/progress.h"

#include <QDialog>

#include <optional>
#include <vector>

class QPushButton;
class QTableWidget;

namespace ofs::ide {

class MissionResultDialog : public QDialog {
    Q_OBJECT
public:
    // `scores`: this flight's, one per mission.scores; `before`: the progress file's record
    // from before this pass (none: a first pass).
    MissionResultDialog(const Mission& mission, const MissionProgress& progress,
                        const std::vector<std::optional<double>>& scores,
                        const std::optional<MissionRecord>& before, bool hasNext,
                        QWidget* parent = nullptr);

    [[nodiscard]] QTableWidget* table() const { return table_; }
    [[nodiscard]] QPushButton* nextButton() const { return next_; }
    [[nodiscard]] QPushButton* closeButton() const { return close_; }

signals:
    void nextRequested();

private:
    QTableWidget* table_;
    QPushButton* next_;
    QPushButton* close_;
};

} // namespace ofs::ide
