// SPDX-License-Identifier: GPL-3.0-or-later
// Help ▸ User Guide, Instruction Reference and Flight PL/0 Reference: docs/user-guide.md,
// docs/isa.md and docs/pl0.md,
// rendered from Markdown in the app (compiled in as Qt resources, so they are there in every
// build). F1 on a word in the editor opens its entry in the reference.
#pragma once

#include <QWidget>

class QTabWidget;
class QTextBrowser;

namespace ofs::ide {

class HelpWindow : public QWidget {
    Q_OBJECT
public:
    enum class Page { Guide = 0, Reference = 1, Language = 2 };

    explicit HelpWindow(QWidget* parent = nullptr);

    void showPage(Page page);
    // The reference's entry for `word` (a mnemonic, a directive, a TM_ or CMD_ name): its row,
    // selected and scrolled to the top. False (the page still shows) when it has none.
    bool showEntry(const QString& word);
    QTextBrowser* browser(Page page) const;

    // The Markdown of a page as compiled in.
    static QString markdown(Page page);
    // "## 13. The 3D view" -> "13-the-3d-view", as the guide's own links spell anchors.
    static QString anchorFor(const QString& heading);

private:
    QTabWidget* tabs_;
    QTextBrowser* guide_;
    QTextBrowser* reference_;
    QTextBrowser* language_; // docs/pl0.md
};

// The About box's text: the version, the commit it was built from and its date.
QString aboutText();

} // namespace ofs::ide
