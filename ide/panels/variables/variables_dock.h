// SPDX-License-Identifier: GPL-3.0-or-later
// The Variables dock: a Flight PL/0 program's variables (VariablesModel) and, below them, its
// call stack by PL/0 names; a click on a call shows that call's parameters and locals.
#pragma once

#include <QDockWidget>

class QLabel;
class QListWidget;
class QTableView;

namespace ofs::ide {

class VariablesModel;

class VariablesDock : public QDockWidget {
    Q_OBJECT
public:
    explicit VariablesDock(VariablesModel* model, QWidget* parent = nullptr);
    QTableView* view() const { return view_; }
    QListWidget* callStackList() const { return calls_; }

private:
    void refreshCalls();
    void layOutRows();

    VariablesModel* model_;
    QLabel* note_;
    QTableView* view_;
    QListWidget* calls_;
};

} // namespace ofs::ide
