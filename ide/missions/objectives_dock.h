// SPDX-License-Identifier: GPL-3.0-or-later
// The Mission dock: during a mission's flight, its objectives ticking as they are met (with
// the moment, a hold's progress bar, a deadline), what fails it, and after a failure a banner
// with the reason and the ways to try again from just before it: Step Back and Re-fly from
// Here (the debugger's time travel). Without a mission it says how to pick one.
#pragma once

#include "ide/sim/sim_snapshot.h"

#include <QDockWidget>

class QLabel;
class QPushButton;
class QTableView;
class QFrame;

namespace ofs::ide {

class ObjectivesModel;

class ObjectivesDock : public QDockWidget {
    Q_OBJECT
public:
    explicit ObjectivesDock(QWidget* parent = nullptr);

    void setSnapshot(const SimSnapshot& snapshot);

    [[nodiscard]] ObjectivesModel* model() const { return model_; }
    [[nodiscard]] QTableView* table() const { return table_; }
    [[nodiscard]] QLabel* statusLabel() const { return status_; }
    [[nodiscard]] QFrame* banner() const { return banner_; }
    [[nodiscard]] QLabel* bannerText() const { return bannerText_; }
    [[nodiscard]] QPushButton* stepBackButton() const { return stepBack_; }
    [[nodiscard]] QPushButton* reflyButton() const { return refly_; }
    [[nodiscard]] QPushButton* briefingButton() const { return briefing_; }
    [[nodiscard]] QPushButton* leaveButton() const { return leave_; }

signals:
    void stepBackRequested();
    void reflyRequested();
    void briefingRequested();
    void leaveRequested();

private:
    void showMission(const Mission* mission);
    void showStatus(const SimSnapshot& snapshot);

    ObjectivesModel* model_;
    QLabel* title_;
    QLabel* status_;
    QFrame* banner_;
    QLabel* bannerText_;
    QPushButton* stepBack_;
    QPushButton* refly_;
    QPushButton* briefing_;
    QPushButton* leave_;
    QTableView* table_;
    QLabel* failures_;
    QLabel* empty_;
    QWidget* body_;
};

} // namespace ofs::ide
