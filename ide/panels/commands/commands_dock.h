// SPDX-License-Identifier: GPL-3.0-or-later
// The Commands dock: the executed commands in the original design's wording, newest first, and the
// flight's events beside them.
#pragma once

#include <QDockWidget>

class QListView;
class QTabWidget;

namespace ofs::ide {

class LogModel;

class CommandsDock : public QDockWidget {
    Q_OBJECT
public:
    CommandsDock(LogModel* commands, LogModel* events, QWidget* parent = nullptr);
    QListView* commandsView() const { return commandsView_; }
    QListView* eventsView() const { return eventsView_; }
    QTabWidget* tabs() const { return tabs_; }

private:
    QTabWidget* tabs_;
    QListView* commandsView_;
    QListView* eventsView_;
};

} // namespace ofs::ide
