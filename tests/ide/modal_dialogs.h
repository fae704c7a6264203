// SPDX-License-Identifier: GPL-3.0-or-later
// Answering the modal dialogs a real click or key opens: the code under test waits in exec(),
// so the answer comes from a timer that looks for the dialog once it is up.
#pragma once

#include <QApplication>
#include <QTimer>
#include <QWidget>

#include <functional>
#include <memory>

namespace ofs::ide::test {

// Calls `answer` with the next modal dialog that opens (within `timeout_ms`), on the event
// loop the dialog runs. Returns a flag that is true once it was answered.
inline std::shared_ptr<bool> answerNextDialog(std::function<void(QWidget*)> answer,
                                              int timeout_ms = 5000) {
    auto answered = std::make_shared<bool>(false);
    auto* timer = new QTimer;
    auto waited = std::make_shared<int>(0);
    timer->setInterval(10);
    QObject::connect(timer, &QTimer::timeout, [timer, answer, answered, waited, timeout_ms] {
        QWidget* dialog = QApplication::activeModalWidget();
        *waited += timer->interval();
        if (!dialog && *waited < timeout_ms) return;
        timer->stop();
        timer->deleteLater();
        if (!dialog) return;
        *answered = true;
        answer(dialog);
    });
    timer->start();
    return answered;
}

} // namespace ofs::ide::test
