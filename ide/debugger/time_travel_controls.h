// SPDX-License-Identifier: GPL-3.0-or-later
// Time travel in the window: the debugger's backward actions (Step Back Shift+F11, Step Back
// Tick Shift+F10, Reverse Continue Ctrl+Shift+F5, Re-fly from Here Ctrl+Shift+R) and the
// timeline slider (the window's Timeline toolbar), from the launch to the furthest moment known.
// Dragging the slider jumps, at most every 50 ms while it moves and once more where it is let
// go. Also File ▸ Save Flight… and Open Flight… (.ofsflight recordings). The main window adds
// the actions to its menus and toolbar and hands in snapshots.
#pragma once

#include "ide/sim/sim_snapshot.h"

#include <QObject>
#include <QTimer>

class QAction;
class QLabel;
class QSlider;
class QWidget;

namespace ofs::ide {

class CodeEditor;
class DebugSession;
class EditorTabs;

class TimelineSlider : public QObject {
    Q_OBJECT
public:
    static constexpr int kStepsPerSecond = 10; // the history's rate
    static constexpr int kThrottleMs = 50;

    explicit TimelineSlider(QObject* parent = nullptr);
    QWidget* widget() const { return widget_; }
    QSlider* slider() const { return slider_; }
    void setSnapshot(const SimSnapshot& snapshot);

signals:
    void jumpRequested(double t_s);

private:
    void moved(int value);
    void flush();

    QWidget* widget_;
    QSlider* slider_;
    QLabel* label_;
    QTimer throttle_;
    int pending_ = -1;
};

class TimeTravelControls : public QObject {
    Q_OBJECT
public:
    // `window` parents the file dialogs; Open Flight puts the recorded program in a new tab.
    TimeTravelControls(DebugSession* session, EditorTabs* editors, QWidget* window);

    QAction* stepBackAction() const { return stepBack_; }
    QAction* stepBackTickAction() const { return stepBackTick_; }
    QAction* reverseContinueAction() const { return reverseContinue_; }
    QAction* reflyAction() const { return refly_; }
    QAction* saveFlightAction() const { return saveFlight_; }
    QAction* openFlightAction() const { return openFlight_; }
    // What the two actions do once they have a path (the tests call these directly).
    void saveFlight(const QString& path);
    bool openFlight(const QString& path);
    TimelineSlider* timeline() const { return timeline_; }

    void setSnapshot(const SimSnapshot& snapshot);

private:
    DebugSession* session_;
    EditorTabs* editors_;
    QWidget* window_;
    QAction* stepBack_;
    QAction* stepBackTick_;
    QAction* reverseContinue_;
    QAction* refly_;
    QAction* saveFlight_;
    QAction* openFlight_;
    TimelineSlider* timeline_;
};

} // namespace ofs::ide
