// SPDX-License-Identifier: GPL-3.0-or-later
// The Console dock: what the flight computer printed (out, outi, outf; PL/0's print), each line
// with its simulated time, up to the present moment; it follows the newest line while the flight
// runs.
#pragma once

#include <QDockWidget>

class QTableView;

namespace ofs::ide {

class ConsoleModel;
struct SimSnapshot;

class ConsoleDock : public QDockWidget {
    Q_OBJECT
public:
    explicit ConsoleDock(QWidget* parent = nullptr);
    void setSnapshot(const SimSnapshot& snapshot);
    [[nodiscard]] ConsoleModel* model() const { return model_; }
    [[nodiscard]] QTableView* view() const { return view_; }

private:
    ConsoleModel* model_;
    QTableView* view_;
};

} // namespace ofs::ide
