// SPDX-License-Identifier: GPL-3.0-or-later
// The one place a dock joins the window. Each feature's controller (its folder's
// `*_controller`, or a BasicDockController for a dock that only shows the session's models)
// is made here in the View menu's order, and its docks are put in the default layout: code on
// the left, the machine on the right, the flight below the 3D view in the centre. The window
// asks this for the docks (View menu, layout) and hands it the snapshots and the theme.
#pragma once

#include "ide/dock_controller.h"

#include <QObject>

#include <memory>
#include <utility>
#include <vector>

class QDockWidget;

namespace ofs::ide {

class BreakpointsController;
class EditorDock;
class MemoryDock;
class MissionController;
class Pl0DebugControls;
class PlotsController;
class ProblemsController;
class ProgramsController;
class RegistersDock;
class TelemetryDock;
class CommandsDock;
class ConsoleDock;

class WindowDocks : public QObject {
    Q_OBJECT
public:
    explicit WindowDocks(const WindowContext& context);
    ~WindowDocks() override;

    // Every dock, in the View menu's order.
    [[nodiscard]] QList<QDockWidget*> docks() const;
    void setSnapshot(const SimSnapshot& snapshot);
    void setTheme(Theme theme);
    // The default layout's sizes: proportions of the window, the 3D view's minimum width
    // `centreMin` kept in the middle.
    void applyDefaultSizes(int centreMin);
    // After restoring the default layout: the tabs in front that a first start shows.
    void raiseDefaultTabs();

    [[nodiscard]] EditorDock* editor() const { return editor_; }
    [[nodiscard]] ProblemsController* problems() const { return problems_; }
    [[nodiscard]] RegistersDock* registersDock() const { return registers_; }
    [[nodiscard]] MemoryDock* memoryDock() const { return memory_; }
    [[nodiscard]] TelemetryDock* telemetryDock() const { return telemetry_; }
    [[nodiscard]] PlotsController* plots() const { return plots_; }
    [[nodiscard]] CommandsDock* commandsDock() const { return commands_; }
    [[nodiscard]] ConsoleDock* consoleDock() const { return console_; }
    [[nodiscard]] ProgramsController* programs() const { return programs_; }
    [[nodiscard]] BreakpointsController* breakpoints() const { return breakpoints_; }
    [[nodiscard]] MissionController* missions() const { return missions_; }
    [[nodiscard]] Pl0DebugControls* pl0Debug() const { return pl0Debug_; }

private:
    template <typename Controller>
    Controller* add(Controller* controller) {
        controllers_.push_back(controller);
        return controller;
    }
    DockController* addBasic(std::unique_ptr<BasicDockController> controller);
    void placeDefault();
    void keepEditorWidthBeside(QDockWidget* beside);
    // The generated assembly's width when shown: its longest lines (an instruction and a label).
    static constexpr int kBesideColumns = 36;
    static constexpr int kBesideMinColumns = 24;
    void showBeside(QDockWidget* editor, QDockWidget* beside);
    [[nodiscard]] int editorWidthFor(int columns) const;
    [[nodiscard]] int editorColumnsPast80() const;
    [[nodiscard]] int widestMinimum(Qt::DockWidgetArea area) const;
    // The editor's and the right-hand column's widths before the assembly was shown.
    std::pair<int, int> widthsBefore_{0, 0};

    WindowContext context_;
    std::vector<DockController*> controllers_;
    std::vector<std::unique_ptr<BasicDockController>> basic_;
    EditorDock* editor_ = nullptr;
    ProblemsController* problems_ = nullptr;
    RegistersDock* registers_ = nullptr;
    MemoryDock* memory_ = nullptr;
    TelemetryDock* telemetry_ = nullptr;
    PlotsController* plots_ = nullptr;
    CommandsDock* commands_ = nullptr;
    ConsoleDock* console_ = nullptr;
    ProgramsController* programs_ = nullptr;
    BreakpointsController* breakpoints_ = nullptr;
    MissionController* missions_ = nullptr;
    Pl0DebugControls* pl0Debug_ = nullptr;
};

} // namespace ofs::ide
