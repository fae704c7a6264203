// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/help/help_window.h"

#include "engine/io/recording.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QScrollBar>
#include <QTabWidget>
#include <QTextBlock>
#include <QTextBrowser>
#include <QTextCursor>
#include <QTextDocument>
#include <QTextTable>
#include <QVBoxLayout>

#ifndef OFS_GIT_DATE
#define OFS_GIT_DATE ""
#endif

// Q_INIT_RESOURCE must be used outside any namespace; a static library's resources are not
// registered unless something asks.
static void initHelpResources() {
    Q_INIT_RESOURCE(help);
}

namespace ofs::ide {

namespace {

// Where the guide's pictures are (docs/images): the source tree, or an installed share/ofs/docs.
QStringList docsFolders() {
    QStringList folders;
    folders << QCoreApplication::applicationDirPath() + QStringLiteral("/../share/ofs/docs");
#ifdef OFS_SOURCE_DOCS_DIR
    folders << QStringLiteral(OFS_SOURCE_DOCS_DIR);
#endif
    QStringList found;
    for (const QString& f : folders)
        if (QDir(f).exists()) found << QDir(f).absolutePath();
    return found;
}

// Every heading becomes an anchor (the Markdown importer names none), so the guide's links
// between its sections (#13-the-3d-view) work.
void addHeadingAnchors(QTextDocument* document) {
    for (QTextBlock b = document->begin(); b.isValid(); b = b.next()) {
        if (b.blockFormat().headingLevel() == 0) continue;
        QTextCursor c(b);
        c.select(QTextCursor::BlockUnderCursor);
        QTextCharFormat anchor;
        anchor.setAnchor(true);
        anchor.setAnchorNames({HelpWindow::anchorFor(b.text())});
        c.mergeCharFormat(anchor);
    }
}

QTextBrowser* makeBrowser(HelpWindow::Page page) {
    auto* browser = new QTextBrowser;
    browser->setObjectName(page == HelpWindow::Page::Guide ? QStringLiteral("guideBrowser")
                           : page == HelpWindow::Page::Reference
                               ? QStringLiteral("referenceBrowser")
                               : QStringLiteral("languageBrowser"));
    browser->setOpenExternalLinks(true);
    browser->setSearchPaths(docsFolders());
    browser->setMarkdown(HelpWindow::markdown(page));
    addHeadingAnchors(browser->document());
    return browser;
}

} // namespace

HelpWindow::HelpWindow(QWidget* parent)
    : QWidget(parent, Qt::Window), tabs_(new QTabWidget), guide_(makeBrowser(Page::Guide)),
      reference_(makeBrowser(Page::Reference)), language_(makeBrowser(Page::Language)) {
    setObjectName(QStringLiteral("helpWindow"));
    setWindowTitle(tr("OFS Help"));
    tabs_->addTab(guide_, tr("User Guide"));
    tabs_->addTab(reference_, tr("Instruction Reference"));
    tabs_->addTab(language_, tr("Flight PL/0 Reference"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(tabs_);
    resize(900, 800);
}

QString HelpWindow::markdown(Page page) {
    static const bool registered = (initHelpResources(), true);
    (void)registered;
    QFile file(page == Page::Guide       ? QStringLiteral(":/ofs/help/user-guide.md")
               : page == Page::Reference ? QStringLiteral(":/ofs/help/isa.md")
                                         : QStringLiteral(":/ofs/help/pl0.md"));
    if (!file.open(QIODevice::ReadOnly)) return tr("The help text is missing from this build.");
    return QString::fromUtf8(file.readAll());
}

QString HelpWindow::anchorFor(const QString& heading) {
    QString slug = heading.trimmed().toLower();
    static const QRegularExpression drop(QStringLiteral("[^\\w\\- ]"));
    slug.remove(drop);
    slug.replace(QLatin1Char(' '), QLatin1Char('-'));
    return slug;
}

QTextBrowser* HelpWindow::browser(Page page) const {
    return page == Page::Guide ? guide_ : page == Page::Reference ? reference_ : language_;
}

void HelpWindow::showPage(Page page) {
    tabs_->setCurrentIndex(static_cast<int>(page));
    show();
    raise();
    activateWindow();
}

bool HelpWindow::showEntry(const QString& word) {
    showPage(Page::Reference);
    if (word.isEmpty()) return false;
    // The entry is the table row whose first named cell is the word: "fld", "db TEXT",
    // "TM_ALTITUDE".
    QTextDocument* document = reference_->document();
    for (QTextBlock b = document->begin(); b.isValid(); b = b.next()) {
        const QString text = b.text().trimmed();
        const bool names = text.compare(word, Qt::CaseInsensitive) == 0 ||
                           text.startsWith(word + QLatin1Char(' '), Qt::CaseInsensitive);
        QTextCursor c(b);
        if (!names || !c.currentTable()) continue;
        c.movePosition(QTextCursor::EndOfBlock, QTextCursor::KeepAnchor);
        reference_->setTextCursor(c);
        // The row at the top of the page, a line of the table above it.
        QScrollBar* bar = reference_->verticalScrollBar();
        bar->setValue(bar->value() + reference_->cursorRect().top() -
                      2 * reference_->fontMetrics().height());
        return true;
    }
    return false;
}

QString aboutText() {
    const std::string_view build = buildVersion();
    const QString date = QStringLiteral(OFS_GIT_DATE);
    return QCoreApplication::translate(
               "ofs::ide::HelpWindow",
               "<b>OFS — Orbital Flight Simulator</b><p>Fly a rocket by programming its "
               "on-board computer in assembly.</p><p>Version %1%2<br>Qt %3</p>")
        .arg(QString::fromUtf8(build.data(), static_cast<qsizetype>(build.size())).toHtmlEscaped(),
             date.isEmpty()
                 ? QString()
                 : QCoreApplication::translate("ofs::ide::HelpWindow", ", committed %1").arg(date),
             QString::fromLatin1(qVersion()));
}

} // namespace ofs::ide
