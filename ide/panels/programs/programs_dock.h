// SPDX-License-Identifier: GPL-3.0-or-later
// The Programs dock: the shipped and the user's programs; double-click loads one.
#pragma once

#include <QDockWidget>

class QTreeView;

namespace ofs::ide {

class ProgramsModel;

class ProgramsDock : public QDockWidget {
    Q_OBJECT
public:
    explicit ProgramsDock(ProgramsModel* model, QWidget* parent = nullptr);
    QTreeView* view() const { return view_; }

signals:
    void programActivated(const QString& path);

private:
    QTreeView* view_;
};

} // namespace ofs::ide
