// SPDX-License-Identifier: GPL-3.0-or-later
// The Problems dock in the window: it follows the current tab's diagnostics, a problem
// activated opens its file (an included one too) at its line, and a failed assembly shows it.
#pragma once

#include "ide/dock_controller.h"

#include <QObject>

namespace ofs::ide {

class CodeEditor;
class ProblemsDock;
class ProblemsModel;

class ProblemsController : public QObject, public DockController {
    Q_OBJECT
public:
    explicit ProblemsController(const WindowContext& context);

    [[nodiscard]] QList<QDockWidget*> docks() const override;
    [[nodiscard]] ProblemsDock* dock() const { return dock_; }
    [[nodiscard]] ProblemsModel* model() const { return model_; }

private:
    void showDiagnostics(CodeEditor* editor);

    WindowContext context_;
    ProblemsModel* model_;
    ProblemsDock* dock_;
};

} // namespace ofs::ide
