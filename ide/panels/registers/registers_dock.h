// The Registers dock: a table view of RegistersModel.
#pragma once

#include <QDockWidget>

class QTableView;

namespace ofs::ide {

class RegistersModel;

class RegistersDock : public QDockWidget {
    Q_OBJECT
public:
    explicit RegistersDock(RegistersModel* model, QWidget* parent = nullptr);
    QTableView* view() const { return view_; }

private:
    QTableView* view_;
};

} // namespace ofs::ide
