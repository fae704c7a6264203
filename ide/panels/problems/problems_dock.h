// SPDX-License-Identifier: GPL-3.0-or-later
// The Problems dock: the current file's diagnostics; activating one jumps to its line.
#pragma once

#include <QDockWidget>

class QTableView;
class QLabel;

namespace ofs::ide {

class ProblemsModel;

class ProblemsDock : public QDockWidget {
    Q_OBJECT
public:
    explicit ProblemsDock(ProblemsModel* model, QWidget* parent = nullptr);
    QTableView* view() const { return view_; }

signals:
    // `file` is empty for a problem in the current file, else the included file it is in.
    void problemActivated(const QString& file, int line, int column);

private:
    void updateTitle();
    void configureColumns();

    ProblemsModel* model_;
    QTableView* view_;
};

} // namespace ofs::ide
