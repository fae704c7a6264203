// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/status_fields.h"

#include "ide/sim/sim_controller.h"
#include "ide/sim/sim_snapshot.h"
#include "ide/theme.h"

#include <QApplication>
#include <QLabel>
#include <QMainWindow>
#include <QProgressBar>
#include <QStatusBar>

namespace ofs::ide {

QString formatFlightTime(double t_s) {
    const int total = static_cast<int>(t_s);
    return QStringLiteral("T+%1:%2:%3")
        .arg(total / 3600, 2, 10, QLatin1Char('0'))
        .arg(total / 60 % 60, 2, 10, QLatin1Char('0'))
        .arg(t_s - total / 60 * 60, 6, 'f', 3, QLatin1Char('0'));
}

StatusFields::StatusFields(QMainWindow* window, SimController* sim)
    : QObject(window), timeLabel_(new QLabel), warpLabel_(new QLabel), vmLabel_(new QLabel),
      instructionsLabel_(new QLabel), backendLabel_(new QLabel), busyBar_(new QProgressBar) {
    QStatusBar* bar = window->statusBar();
    for (QLabel* l : {backendLabel_, timeLabel_, warpLabel_, vmLabel_, instructionsLabel_}) {
        l->setContentsMargins(6, 0, 6, 0);
        bar->addPermanentWidget(l);
    }
    timeLabel_->setFont(monospaceFont(9));
    // Saving or opening a long flight replays it; the bar and the busy cursor say it is working.
    busyBar_->setObjectName(QStringLiteral("busyIndicator"));
    busyBar_->setRange(0, 0);
    busyBar_->setMaximumWidth(120);
    busyBar_->setMaximumHeight(window->fontMetrics().height());
    busyBar_->hide();
    bar->insertPermanentWidget(0, busyBar_);
    connect(sim, &SimController::fileWorkStarted, this, [this, bar](const QString& what) {
        bar->showMessage(what);
        if (!busyBar_->isVisible()) QApplication::setOverrideCursor(Qt::BusyCursor);
        busyBar_->show();
    });
    connect(sim, &SimController::fileWorkFinished, this, [this] {
        if (!busyBar_->isVisible()) return;
        busyBar_->hide();
        QApplication::restoreOverrideCursor();
    });
}

void StatusFields::setSnapshot(const SimSnapshot& s) {
    timeLabel_->setText(formatFlightTime(s.t_s));
    warpLabel_->setText(warpText(s));
    // Two states in one line: the program's (ready/halted/fault) and the flight's. Naming each
    // keeps "halted" and "running" from reading as a contradiction.
    vmLabel_->setText(
        tr("program %1 · flight %2").arg(vmStateName(s.vmState), runStateName(s.runState)));
    instructionsLabel_->setText(tr("%L1 instructions").arg(s.instructions));
    backendLabel_->setText(s.backendName.isEmpty() ? QString()
                                                   : tr("scenario: %1").arg(s.backendName));
}

QString StatusFields::text() const {
    return QStringList{backendLabel_->text(), timeLabel_->text(), warpLabel_->text(),
                       vmLabel_->text(), instructionsLabel_->text()}
        .join(QStringLiteral(" | "));
}

QWidget* StatusFields::busyIndicator() const {
    return busyBar_;
}

} // namespace ofs::ide
