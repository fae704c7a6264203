// SPDX-License-Identifier: GPL-3.0-or-later
// Shared by the IDE's tests: settings kept out of the user's, and a window that debugs the VM
// alone (fast, deterministic, no engine needed).
#pragma once

#include "ide/main_window.h"
#include "ide/sim/sim_backend.h"

#include <QCoreApplication>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QWidget>

namespace ofs::ide::test {

inline void isolateSettings() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("OFS-tests"));
    // One settings file per test process: ctest runs the IDE suites side by side, and a shared
    // file let one suite's settings (the programs folder, say) leak into another's window.
    QCoreApplication::setApplicationName(
        QStringLiteral("ofs-tests-%1").arg(QCoreApplication::applicationPid()));
    // ... and the file in a folder of its own that goes when the process ends.
    static QTemporaryDir settingsDir;
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settingsDir.path());
    QSettings().clear();
}

// Shown, exposed and active, as a window is once the user has it in front: keys go to it.
inline bool showActive(QWidget& w) {
    w.show();
    if (!QTest::qWaitForWindowExposed(&w)) return false;
    w.activateWindow();
    return QTest::qWaitForWindowActive(&w);
}

inline MainWindow::Options vmWindowOptions(std::uint64_t clock_Hz = 100000) {
    MainWindow::Options options;
    options.restoreLayout = false;
    options.saveLayout = false;
    options.crashRecovery = false;
    options.backend = [clock_Hz] { return makeComputerOnlyBackend(clock_Hz); };
    return options;
}

} // namespace ofs::ide::test
