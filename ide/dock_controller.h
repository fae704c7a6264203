// SPDX-License-Identifier: GPL-3.0-or-later
// A dock's controller: what the window needs from a feature's docks. Each feature makes its
// docks and wires them to the shared objects in its own folder (`WindowContext` hands those in);
// window_docks.cpp, the one place a dock joins the window, makes the controller and puts its
// docks in the default layout. The window then lists them in the View menu, saves and restores
// them with the layout, and hands every controller the snapshots and the theme.
#pragma once

#include "ide/sim/sim_snapshot.h"
#include "ide/theme.h"

#include <QList>
#include <QString>

#include <functional>
#include <utility>

class QDockWidget;
class QMainWindow;

namespace ofs::ide {

class CodeEditor;
class DebugSession;
class EditorTabs;
class SimController;
class TimeTravelControls;

// The window's shared objects and the few things a dock asks of the window.
struct WindowContext {
    QMainWindow* window = nullptr;
    SimController* sim = nullptr;
    DebugSession* session = nullptr;
    EditorTabs* editors = nullptr;
    TimeTravelControls* timeTravel = nullptr;
    // A line in the status bar for `timeout_ms`.
    std::function<void(const QString& text, int timeout_ms)> showMessage;
    // Opens (or shows) a file's tab, with the status bar's note on it; null on failure.
    std::function<CodeEditor*(const QString& path)> openFile;
    // `editor`'s tab current, the Editor dock raised, the keys in it.
    std::function<void(CodeEditor* editor)> focusEditor;
    // The same with the cursor on `line` and `column` (both from 1) first.
    std::function<void(CodeEditor* editor, int line, int column)> showLine;
};

class DockController {
public:
    virtual ~DockController() = default;
    // Its docks, in the View menu's order.
    [[nodiscard]] virtual QList<QDockWidget*> docks() const = 0;
    virtual void setSnapshot(const SimSnapshot& /*snapshot*/) {}
    virtual void setTheme(Theme /*theme*/) {}
};

// The controller of a dock that shows the session's models and needs nothing more than,
// at most, the snapshots and the theme handed on.
class BasicDockController : public DockController {
public:
    using SnapshotHook = std::function<void(const SimSnapshot&)>;
    using ThemeHook = std::function<void(Theme)>;

    explicit BasicDockController(QDockWidget* dock, SnapshotHook onSnapshot = {},
                                 ThemeHook onTheme = {})
        : dock_(dock), onSnapshot_(std::move(onSnapshot)), onTheme_(std::move(onTheme)) {}

    [[nodiscard]] QList<QDockWidget*> docks() const override { return {dock_}; }
    void setSnapshot(const SimSnapshot& snapshot) override {
        if (onSnapshot_) onSnapshot_(snapshot);
    }
    void setTheme(Theme theme) override {
        if (onTheme_) onTheme_(theme);
    }

private:
    QDockWidget* dock_;
    SnapshotHook onSnapshot_;
    ThemeHook onTheme_;
};

} // namespace ofs::ide
