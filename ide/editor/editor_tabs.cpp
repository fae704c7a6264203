// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/editor/editor_tabs.h"

#include "ide/editor/code_editor.h"
#include "ide/editor/file_io.h"
#include "ide/panels/programs/programs_model.h"
#include "pl0/compiler.h"

#include <QAbstractButton>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QSettings>
#include <QUuid>

#include <algorithm>

namespace ofs::ide {

namespace {
const QString kRecentKey = QStringLiteral("editor/recentFiles");
const QString kZoomKey = QStringLiteral("editor/zoom");
const char* const kRecoveryIdProperty = "ofsRecoveryId";
// What the file held when this editor last read or wrote it: a change notification showing
// the same text is our own save arriving late, not someone else's edit.
const char* const kDiskTextProperty = "ofsDiskText";

QString recoveryId(CodeEditor* editor) {
    QString id = editor->property(kRecoveryIdProperty).toString();
    if (id.isEmpty()) {
        id = QUuid::createUuid().toString(QUuid::WithoutBraces);
        editor->setProperty(kRecoveryIdProperty, id);
    }
    return id;
}
} // namespace

EditorTabs::EditorTabs(QWidget* parent) : QTabWidget(parent) {
    setObjectName(QStringLiteral("editorTabs"));
    setTabsClosable(true);
    setMovable(true);
    setDocumentMode(true);
    unsavedPrompt_ = [this](CodeEditor* editor) {
        const auto answer = QMessageBox::question(
            this, tr("Unsaved changes"),
            tr("%1 has unsaved changes. Save them before closing?").arg(editor->displayName()),
            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
        if (answer == QMessageBox::Save) return UnsavedChoice::Save;
        if (answer == QMessageBox::Discard) return UnsavedChoice::Discard;
        return UnsavedChoice::Cancel;
    };
    unsavedListPrompt_ = [this](const QList<CodeEditor*>& unsaved) {
        QStringList names;
        for (CodeEditor* e : unsaved)
            names << e->displayName();
        QMessageBox box(
            QMessageBox::Question, tr("Unsaved changes"),
            tr("%1 programs have unsaved changes. Save them before closing?").arg(unsaved.size()),
            QMessageBox::SaveAll | QMessageBox::Discard | QMessageBox::Cancel, this);
        box.setInformativeText(names.join(QLatin1Char('\n')));
        box.button(QMessageBox::Discard)->setText(tr("&Discard All"));
        box.setDefaultButton(QMessageBox::SaveAll);
        const int answer = box.exec();
        if (answer == QMessageBox::SaveAll) return UnsavedChoice::Save;
        if (answer == QMessageBox::Discard) return UnsavedChoice::Discard;
        return UnsavedChoice::Cancel;
    };
    savePathPrompt_ = [this](CodeEditor* editor) {
        // The user's own folder, never the shipped programs: a copy there keeps the original.
        QString suggested = editor->filePath();
        if (suggested.isEmpty() || isProtected(suggested))
            suggested = QDir(userFolder())
                            .filePath(editor->filePath().isEmpty()
                                          ? editor->displayName() + editor->languageSuffix()
                                          : QFileInfo(editor->filePath()).fileName());
        const QString assembly = tr("Assembly programs (*.asm)");
        const QString pl0 = tr("Flight PL/0 programs (*.pl0)");
        QString selected = editor->isPl0() ? pl0 : assembly;
        return QFileDialog::getSaveFileName(
            this, tr("Save program as"), suggested,
            (editor->isPl0() ? pl0 + ";;" + assembly : assembly + ";;" + pl0) +
                tr(";;All files (*)"),
            &selected);
    };
    errorReport_ = [this](const QString& message) {
        QMessageBox::warning(this, tr("Cannot save"), message);
    };
    reloadPrompt_ = [this](CodeEditor* editor) {
        return QMessageBox::question(
                   this, tr("File changed on disk"),
                   tr("%1 was changed by another program. Reload it and lose your "
                      "unsaved changes?")
                       .arg(editor->displayName()),
                   QMessageBox::Yes | QMessageBox::No, QMessageBox::No) == QMessageBox::Yes;
    };
    zoom_ = std::clamp(QSettings().value(kZoomKey, 0).toInt(), kMinZoom, kMaxZoom);
    connect(&watcher_, &QFileSystemWatcher::fileChanged, this, &EditorTabs::onFileChanged);
    connect(this, &QTabWidget::tabCloseRequested, this,
            [this](int index) { closeEditor(editorAt(index)); });
    connect(this, &QTabWidget::currentChanged, this,
            [this](int) { emit currentEditorChanged(currentEditor()); });
}

CodeEditor* EditorTabs::currentEditor() const {
    return qobject_cast<CodeEditor*>(currentWidget());
}

CodeEditor* EditorTabs::editorAt(int index) const {
    return qobject_cast<CodeEditor*>(widget(index));
}

QList<CodeEditor*> EditorTabs::editors() const {
    QList<CodeEditor*> result;
    for (int i = 0; i < count(); ++i)
        if (CodeEditor* e = editorAt(i)) result << e;
    return result;
}

CodeEditor* EditorTabs::editorForPath(const QString& path) const {
    const QString canonical = QFileInfo(path).absoluteFilePath();
    for (CodeEditor* e : editors())
        if (!e->filePath().isEmpty() && QFileInfo(e->filePath()).absoluteFilePath() == canonical)
            return e;
    return nullptr;
}

QString EditorTabs::userFolder() {
    const QString dir = ProgramsModel::userDir();
    QDir().mkpath(dir);
    return dir;
}

bool EditorTabs::isProtected(const QString& path) {
    const QFileInfo file(path);
    if (file.exists() && !file.isWritable()) return true;
    QStringList shipped{ProgramsModel::shippedDir()};
#ifdef OFS_IDE_PROGRAMS_DIR
    shipped << QStringLiteral(OFS_IDE_PROGRAMS_DIR);
#endif
    const QString folder = QFileInfo(file.absolutePath()).canonicalFilePath();
    for (const QString& dir : shipped)
        if (!dir.isEmpty() && !folder.isEmpty() && folder == QFileInfo(dir).canonicalFilePath())
            return true;
    return false;
}

void EditorTabs::setZoom(int zoom) {
    zoom_ = std::clamp(zoom, kMinZoom, kMaxZoom);
    for (CodeEditor* e : editors())
        if (e->SendScintilla(QsciScintillaBase::SCI_GETZOOM) != zoom_) e->zoomTo(zoom_);
    QSettings().setValue(kZoomKey, zoom_);
}

void EditorTabs::setThrustLimit_N(double limit) {
    thrustLimit_N_ = limit;
    for (CodeEditor* e : editors())
        e->setThrustLimit_N(limit);
}

CodeEditor* EditorTabs::addEditor(CodeEditor* editor) {
    editor->setTheme(theme_);
    editor->zoomTo(zoom_);
    // Ctrl+wheel zooms one editor in Scintilla: every tab follows, and the settings keep it.
    connect(editor, &QsciScintillaBase::SCN_ZOOM, this, [this, editor] {
        const int zoom = static_cast<int>(editor->SendScintilla(QsciScintillaBase::SCI_GETZOOM));
        if (zoom != zoom_) setZoom(zoom);
    });
    connect(editor, &QsciScintilla::modificationChanged, this,
            [this, editor] { updateTabTitle(editor); });
    connect(editor, &CodeEditor::assembled, this, [this, editor] { emit editorAssembled(editor); });
    connect(editor, &CodeEditor::breakpointsChanged, this,
            [this, editor] { emit editorBreakpointsChanged(editor); });
    editor->setThrustLimit_N(thrustLimit_N_);
    const int index = addTab(editor, QString());
    updateTabTitle(editor);
    setCurrentIndex(index);
    return editor;
}

CodeEditor* EditorTabs::newFile(const QString& name) {
    auto* editor = new CodeEditor;
    editor->setUntitledName(name.isEmpty() ? tr("untitled-%1").arg(++untitledCounter_) : name);
    return addEditor(editor);
}

CodeEditor* EditorTabs::openFile(const QString& path, QString* error) {
    if (CodeEditor* open = editorForPath(path)) {
        setCurrentWidget(open);
        return open;
    }
    QString text, why;
    if (!readTextFile(path, &text, &why)) {
        const QString message = tr("Cannot open %1: %2").arg(path, why);
        if (error) *error = message;
        emit fileError(message);
        return nullptr;
    }
    auto* editor = new CodeEditor;
    editor->setPl0(pl0::isPl0File(path.toStdString()));
    editor->setFilePath(QFileInfo(path).absoluteFilePath());
    editor->setText(text);
    editor->setModified(false);
    editor->assembleNow();
    editor->setProperty(kDiskTextProperty, text);
    addRecentFile(editor->filePath());
    watch(editor->filePath());
    return addEditor(editor);
}

bool EditorTabs::writeEditor(CodeEditor* editor, const QString& path) {
    QString why;
    editor->cancelList(); // a save ends the word being typed
    const QString text = editor->text();
    if (!saveFileAtomically(path, text.toUtf8(), &why)) {
        const QString message = tr("Cannot save %1: %2").arg(QDir::toNativeSeparators(path), why);
        emit fileError(message);
        errorReport_(message);
        return false;
    }
    editor->setFilePath(QFileInfo(path).absoluteFilePath());
    editor->setProperty(kDiskTextProperty, text);
    editor->setModified(false);
    updateTabTitle(editor);
    addRecentFile(editor->filePath());
    if (recovery_) recovery_->remove(recoveryId(editor));
    watch(editor->filePath());
    emit fileSaved(editor->filePath());
    return true;
}

bool EditorTabs::save(CodeEditor* editor) {
    if (!editor) return false;
    if (editor->filePath().isEmpty() || isProtected(editor->filePath())) return saveAs(editor);
    return writeEditor(editor, editor->filePath());
}

bool EditorTabs::saveAs(CodeEditor* editor, const QString& path) {
    if (!editor) return false;
    QString target = path.isEmpty() ? savePathPrompt_(editor) : path;
    if (target.isEmpty()) return false;
    // A name typed without an extension gets the tab's: a PL/0 program saved as "hello" is
    // hello.pl0, which opens again as PL/0.
    if (QFileInfo(target).suffix().isEmpty()) target += editor->languageSuffix();
    if (isProtected(target)) {
        errorReport_(
            tr("%1 is a program shipped with OFS (or a file you cannot write): save "
               "your version under another name, in %2.")
                .arg(QDir::toNativeSeparators(target), QDir::toNativeSeparators(userFolder())));
        return false;
    }
    return writeEditor(editor, target);
}

bool EditorTabs::closeEditor(CodeEditor* editor) {
    if (!editor) return true;
    if (editor->isModified()) {
        setCurrentWidget(editor);
        switch (unsavedPrompt_(editor)) {
        case UnsavedChoice::Cancel:
            return false;
        case UnsavedChoice::Save:
            if (!save(editor)) return false;
            break;
        case UnsavedChoice::Discard:
            break;
        }
    }
    removeEditor(editor);
    return true;
}

void EditorTabs::removeEditor(CodeEditor* editor) {
    if (recovery_) recovery_->remove(recoveryId(editor));
    if (!editor->filePath().isEmpty()) watcher_.removePath(editor->filePath());
    removeTab(indexOf(editor));
    editor->deleteLater();
}

bool EditorTabs::closeAll() {
    // Every answer comes before any tab goes: a Cancel leaves every tab (and its breakpoints).
    QList<CodeEditor*> unsaved;
    for (CodeEditor* e : editors())
        if (e->isModified()) unsaved << e;
    if (!unsaved.isEmpty()) {
        if (unsaved.size() == 1) setCurrentWidget(unsaved.front());
        const UnsavedChoice choice =
            unsaved.size() == 1 ? unsavedPrompt_(unsaved.front()) : unsavedListPrompt_(unsaved);
        if (choice == UnsavedChoice::Cancel) return false;
        if (choice == UnsavedChoice::Save)
            for (CodeEditor* e : unsaved)
                if (!save(e)) return false;
    }
    for (CodeEditor* e : editors())
        removeEditor(e);
    return true;
}

void EditorTabs::watch(const QString& path) {
    // A save by rename (QSaveFile) drops the old file from the watcher: watch the new one.
    if (!path.isEmpty() && !watcher_.files().contains(path)) watcher_.addPath(path);
}

void EditorTabs::onFileChanged(const QString& path) {
    CodeEditor* editor = editorForPath(path);
    if (!editor) return;
    if (!QFileInfo::exists(path)) return; // deleted or mid-rename: the text stays, unsaved
    watch(path);
    QString text;
    if (!readTextFile(path, &text) || text == editor->text() ||
        text == editor->property(kDiskTextProperty).toString())
        return; // nothing new, or our own save
    if (!editor->isModified()) {
        reload(editor);
        return;
    }
    if (reloadPrompt_(editor)) reload(editor);
}

bool EditorTabs::reload(CodeEditor* editor) {
    if (!editor || editor->filePath().isEmpty()) return false;
    QString text, why;
    if (!readTextFile(editor->filePath(), &text, &why)) {
        emit fileError(tr("Cannot reload %1: %2").arg(editor->filePath(), why));
        return false;
    }
    const QList<int> breakpoints = editor->breakpointLines();
    int line = 0, index = 0;
    editor->getCursorPosition(&line, &index);
    editor->setText(text);
    editor->setProperty(kDiskTextProperty, text);
    editor->setModified(false);
    for (int b : breakpoints)
        editor->setBreakpoint(b, true);
    editor->setCursorPosition(line, index);
    editor->assembleNow();
    updateTabTitle(editor);
    return true;
}

void EditorTabs::updateTabTitle(CodeEditor* editor) {
    const int index = indexOf(editor);
    if (index < 0) return;
    setTabText(index,
               editor->displayName() + (editor->isModified() ? QStringLiteral(" *") : QString()));
    QString tip = editor->filePath().isEmpty() ? editor->displayName() : editor->filePath();
    if (!editor->filePath().isEmpty() && isProtected(editor->filePath()))
        tip += tr("\nShipped with OFS: Save puts your version in %1")
                   .arg(QDir::toNativeSeparators(ProgramsModel::userDir()));
    setTabToolTip(index, tip);
}

QStringList EditorTabs::recentFiles() const {
    return QSettings().value(kRecentKey).toStringList();
}

void EditorTabs::addRecentFile(const QString& path) {
    QSettings settings;
    QStringList files = settings.value(kRecentKey).toStringList();
    files.removeAll(path);
    files.prepend(path);
    while (files.size() > kMaxRecentFiles)
        files.removeLast();
    settings.setValue(kRecentKey, files);
    emit recentFilesChanged();
}

void EditorTabs::setRecoveryStore(RecoveryStore* store) {
    recovery_ = store;
    recoveryTimer_.setInterval(kRecoveryIntervalMs);
    connect(&recoveryTimer_, &QTimer::timeout, this, &EditorTabs::saveRecoveryNow,
            Qt::UniqueConnection);
    if (store)
        recoveryTimer_.start();
    else
        recoveryTimer_.stop();
}

void EditorTabs::saveRecoveryNow() {
    if (!recovery_) return;
    for (CodeEditor* e : editors()) {
        if (e->isModified())
            recovery_->save(
                {recoveryId(e), e->filePath(), e->displayName(), e->text(), e->isPl0()});
        else
            recovery_->remove(recoveryId(e));
    }
}

void EditorTabs::recover(const QList<RecoveryStore::Entry>& entries) {
    for (const RecoveryStore::Entry& entry : entries) {
        auto* editor = new CodeEditor;
        editor->setPl0(entry.pl0 || pl0::isPl0File(entry.originalPath.toStdString()));
        if (!entry.originalPath.isEmpty())
            editor->setFilePath(entry.originalPath);
        else
            editor->setUntitledName(entry.untitledName.isEmpty()
                                        ? tr("recovered-%1").arg(++untitledCounter_)
                                        : entry.untitledName);
        editor->setText(entry.text);
        editor->setModified(true); // not on disk yet: the user decides
        editor->assembleNow();
        addEditor(editor);
    }
}

void EditorTabs::setTheme(Theme theme) {
    theme_ = theme;
    for (CodeEditor* e : editors())
        e->setTheme(theme);
}

} // namespace ofs::ide
