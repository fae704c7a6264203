// SPDX-License-Identifier: GPL-3.0-or-later
// The Breakpoints dock: line breakpoints, memory watchpoints and flight watchpoints in one
// table (BreakpointsModel). The checkbox disables, the Condition cell edits, Delete removes;
// double-clicking a line breakpoint goes to its line.
#pragma once

#include <QDockWidget>

#include <functional>
#include <optional>

class QLabel;
class QTableView;
class QToolButton;

namespace ofs::ide {

class BreakpointsModel;
class CodeEditor;

class BreakpointsDock : public QDockWidget {
    Q_OBJECT
public:
    explicit BreakpointsDock(BreakpointsModel* model, QWidget* parent = nullptr);
    QTableView* view() const { return view_; }
    // What the add buttons ask for, as dialogs; tests replace them.
    using TextPrompt =
        std::function<std::optional<QString>(const QString& title, const QString& label)>;
    void setTextPrompt(TextPrompt prompt) { prompt_ = std::move(prompt); }

    void addWatchpoint();
    void addFlightWatchpoint();
    void removeSelected();

signals:
    void lineActivated(ofs::ide::CodeEditor* editor, int line);

private:
    void configureColumns();
    void showMessage(const QString& text);
    std::optional<QString> ask(const QString& title, const QString& label);
    int selectedRow() const;

    BreakpointsModel* model_;
    QTableView* view_;
    QLabel* message_;
    QToolButton* removeButton_;
    TextPrompt prompt_;
};

} // namespace ofs::ide
