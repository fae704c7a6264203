// SPDX-License-Identifier: GPL-3.0-or-later
// The Missions window (Missions ▸ Missions…, Ctrl+Shift+M): the ladder with a done mark and the
// best scores of each mission passed, the selected mission's briefing rendered, its hints
// unlocked one at a time ("Show a Hint", remembered per mission), and Start, which asks for
// the mission to be flown (MissionController does it).
#pragma once

#include "ide/missions/mission_catalog.h"

#include <QWidget>

class QLabel;
class QPushButton;
class QTextBrowser;
class QTreeWidget;

namespace ofs::ide {

class MissionsWindow : public QWidget {
    Q_OBJECT
public:
    enum Column { NumberColumn, TitleColumn, DoneColumn, BestColumn, kColumnCount };

    MissionsWindow(const MissionCatalog* catalog, QWidget* parent = nullptr);

    // The done marks and best scores, read again from the progress file.
    void refreshProgress();
    void select(const QString& id);
    [[nodiscard]] QString selectedId() const;

    [[nodiscard]] QTreeWidget* ladder() const { return ladder_; }
    [[nodiscard]] QTextBrowser* briefing() const { return briefing_; }
    [[nodiscard]] QTextBrowser* hints() const { return hints_; }
    [[nodiscard]] QPushButton* hintButton() const { return hintButton_; }
    [[nodiscard]] QPushButton* startButton() const { return startButton_; }

signals:
    void startRequested(const QString& id);

private:
    void showSelected();
    void showHints(const Mission& mission);
    void showNextHint();
    [[nodiscard]] int hintsShown(const QString& id) const;

    const MissionCatalog* catalog_;
    QTreeWidget* ladder_;
    QTextBrowser* briefing_;
    QTextBrowser* hints_;
    QPushButton* hintButton_;
    QPushButton* startButton_;
    QLabel* progressNote_;
};

} // namespace ofs::ide
