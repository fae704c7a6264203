// SPDX-License-Identifier: GPL-3.0-or-later
// Edit ▸ Find / Replace: a bar under the editor tabs, as in Qt Creator. It searches the current
// editor with QScintilla's own find (findFirst/findNext), wraps around the file, and says when
// nothing matches. Escape closes it and gives the keys back to the editor.
#pragma once

#include <QPointer>
#include <QWidget>

class QCheckBox;
class QLabel;
class QLineEdit;

namespace ofs::ide {

class CodeEditor;

class FindBar : public QWidget {
    Q_OBJECT
public:
    explicit FindBar(QWidget* parent = nullptr);

    void setEditor(CodeEditor* editor);
    // Ctrl+F: the bar with the find field focused (holding the selection, if one word is
    // selected); Ctrl+H: with the replace field too.
    void showFind();
    void showReplace();
    // F3 / Shift+F3; false when there is nothing to find or no match.
    bool findNext();
    bool findPrevious();
    bool replaceOne();
    int replaceAll();

    QLineEdit* findField() const { return find_; }
    QLineEdit* replaceField() const { return replace_; }

protected:
    void keyPressEvent(QKeyEvent* event) override;

private:
    // From the selection's start when `incremental` (typing extends the match in place).
    bool find(bool forward, bool incremental = false);
    void showResult(bool found);
    void close();

    QPointer<CodeEditor> editor_;
    QLineEdit* find_;
    QLineEdit* replace_;
    QWidget* replaceRow_;
    QCheckBox* caseSensitive_;
    QCheckBox* wholeWords_;
    QLabel* status_;
};

} // namespace ofs::ide
