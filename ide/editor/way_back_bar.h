// SPDX-License-Identifier: GPL-3.0-or-later
// The bar above the editor tabs while stepping has followed execution into an included file's
// tab: where execution is and where it was called from ("In math.asm, called from leo.asm
// line 42"), and a button back to the program's own tab. It hides when that tab is left.
#pragma once

#include <QPointer>
#include <QWidget>

class QLabel;
class QPushButton;

namespace ofs::ide {

class CodeEditor;

class WayBackBar : public QWidget {
    Q_OBJECT
public:
    explicit WayBackBar(QWidget* parent = nullptr);

    // Execution shows in `from`, a tab other than the program's `back`; `text` says where.
    // A null `back` hides the bar.
    void offer(ofs::ide::CodeEditor* from, ofs::ide::CodeEditor* back, const QString& text);
    // The tab shown changed: the bar belongs to the tab it was offered for.
    void currentEditorChanged(ofs::ide::CodeEditor* editor);

    [[nodiscard]] CodeEditor* back() const { return back_; }
    [[nodiscard]] QString text() const;

signals:
    void backRequested(ofs::ide::CodeEditor* editor);

private:
    QLabel* text_;
    QPushButton* button_;
    QPointer<CodeEditor> from_;
    QPointer<CodeEditor> back_;
};

} // namespace ofs::ide
