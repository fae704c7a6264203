// SPDX-License-Identifier: GPL-3.0-or-later
// The Registers dock: a table view of RegistersModel and, below it, the Call Stack: the return
// addresses on the VM's stack (CallStackModel), innermost first.
#pragma once

#include <QDockWidget>

class QLabel;
class QTableView;

namespace ofs::ide {

class CallStackModel;
class RegistersModel;

class RegistersDock : public QDockWidget {
    Q_OBJECT
public:
    RegistersDock(RegistersModel* model, CallStackModel* callStack, QWidget* parent = nullptr);
    QTableView* view() const { return view_; }
    QTableView* callStackView() const { return callStackView_; }

private:
    QTableView* view_;
    QTableView* callStackView_;
    QLabel* callStackTitle_;
};

} // namespace ofs::ide
