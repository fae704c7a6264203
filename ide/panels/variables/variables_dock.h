// SPDX-License-Identifier: GPL-3.0-or-later
// The Variables dock: a Flight PL/0 program's variables (VariablesModel) and, below them, its
// call stack by PL/0 names; a click on a call shows that call's parameters and locals. The rows
// are the debugged program's, whatever tab is current (as a debugger shows its program's
// locals); a note above them says whose they are when another tab is current, and with no
// rows it speaks of the current tab (an assembly tab has no PL/0 variables).
#pragma once

#include <QDockWidget>

class QLabel;
class QListWidget;
class QTableView;

namespace ofs::ide {

class VariablesModel;

// The programs the dock is about, by their tabs' names (empty: none).
struct VariablesContext {
    QString debugged; // the program the debugger has loaded
    QString current;  // the current tab
    bool currentPl0 = false;
};

class VariablesDock : public QDockWidget {
    Q_OBJECT
public:
    explicit VariablesDock(VariablesModel* model, QWidget* parent = nullptr);
    QTableView* view() const { return view_; }
    QListWidget* callStackList() const { return calls_; }
    void setContext(const VariablesContext& context);
    // What the note above the rows says (empty: hidden).
    QString noteText() const;

private:
    void refreshCalls();
    void layOutRows();

    VariablesContext context_;
    VariablesModel* model_;
    QLabel* note_;
    QTableView* view_;
    QListWidget* calls_;
};

} // namespace ofs::ide
