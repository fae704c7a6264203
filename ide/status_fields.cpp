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

namespace {
// "program sleeping until t = 3600.000 s", and whether the flight coasts on rails meanwhile.
QString sleepingText(const SimSnapshot& s) {
    return QObject::tr("program sleeping until t = %1 s").arg(s.wake_s, 0, 'f', 3) +
           (s.onRails ? QObject::tr(" (on rails)") : QString());
}
} // namespace

QString programStateText(const SimSnapshot& s, const LineOfAddress& lineOf) {
    const QString where = lineOf ? lineOf(s.registers.pc) : QString();
    const QString at = where.isEmpty() ? QString() : QObject::tr(" at %1").arg(where);
    // After a halt or a fault the rocket may fly on: then the flight's state is said too.
    const QString flight = s.runState == RunState::Running  ? QObject::tr(" · flight running")
                           : s.runState == RunState::Paused ? QObject::tr(" · flight paused")
                                                            : QString();
    switch (s.vmState) {
    case vm::MachineState::Faulted:
        return QObject::tr("program faulted%1").arg(at) + flight;
    case vm::MachineState::Halted:
        return QObject::tr("program halted") + flight;
    case vm::MachineState::Ready:
        break;
    }
    switch (s.runState) {
    case RunState::NoProgram:
        return QObject::tr("no program");
    case RunState::Stopped:
        return QObject::tr("program ready");
    case RunState::Running:
        if (s.sleeping) return sleepingText(s);
        return QObject::tr("program running");
    case RunState::Paused:
        if (s.sleeping) return sleepingText(s) + QObject::tr(" · flight paused");
        return QObject::tr("program paused%1").arg(at);
    case RunState::Finished:
        return QObject::tr("flight finished");
    }
    return {};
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
    vmLabel_->setText(programStateText(s, lineOf_));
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
