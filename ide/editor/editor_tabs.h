// SPDX-License-Identifier: GPL-3.0-or-later
// The open source files, one CodeEditor per tab: new, open, save, save as, close with a prompt
// for unsaved changes, and the recent-files list.
//
// The questions it asks the user (save changes? where to?) go through replaceable functions so
// tests can answer them without a modal dialog.
#pragma once

#include "ide/editor/recovery_store.h"
#include "ide/theme.h"

#include <QFileSystemWatcher>
#include <QTabWidget>
#include <QTimer>

#include <functional>

namespace ofs::ide {

class CodeEditor;

enum class UnsavedChoice { Save, Discard, Cancel };

class EditorTabs : public QTabWidget {
    Q_OBJECT
public:
    using UnsavedPrompt = std::function<UnsavedChoice(CodeEditor*)>;
    // Closing several tabs with unsaved changes (quitting): one question for all of them,
    // Save All / Discard All / Cancel.
    using UnsavedListPrompt = std::function<UnsavedChoice(const QList<CodeEditor*>&)>;
    using SavePathPrompt = std::function<QString(CodeEditor*)>; // empty: the user cancelled
    // The file changed on disk while the editor has unsaved changes: reload (and lose them)?
    using ReloadPrompt = std::function<bool(CodeEditor*)>;
    // A save that failed: the user must see it (a dialog), not only a status-bar line.
    using ErrorReport = std::function<void(const QString& message)>;
    static constexpr int kMaxRecentFiles = 10;
    static constexpr int kMinZoom = -8, kMaxZoom = 20; // Scintilla's points added to the font

    explicit EditorTabs(QWidget* parent = nullptr);

    void setUnsavedPrompt(UnsavedPrompt prompt) { unsavedPrompt_ = std::move(prompt); }
    void setUnsavedListPrompt(UnsavedListPrompt prompt) { unsavedListPrompt_ = std::move(prompt); }
    void setSavePathPrompt(SavePathPrompt prompt) { savePathPrompt_ = std::move(prompt); }
    void setReloadPrompt(ReloadPrompt prompt) { reloadPrompt_ = std::move(prompt); }
    void setErrorReport(ErrorReport report) { errorReport_ = std::move(report); }

    // Where Save As starts: the user's folder (~/OFS), made if it is missing.
    static QString userFolder();
    // A program shipped with OFS (or a file this user cannot write): Save on it saves a copy
    // in the user's folder instead (Save As), never over the original.
    static bool isProtected(const QString& path);

    CodeEditor* currentEditor() const;
    CodeEditor* editorAt(int index) const;
    QList<CodeEditor*> editors() const;
    // The scenario's rocket's greatest thrust for every tab's thrust check, now and to come
    // (CodeEditor::setThrustLimit_N).
    void setThrustLimit_N(double limit);
    CodeEditor* editorForPath(const QString& path) const;

    // An untitled editor; `name` (e.g. a recording's program) instead of "untitled-N".
    CodeEditor* newFile(const QString& name = {});
    // Opens `path` in a new tab, or shows the tab that already has it. nullptr on failure.
    CodeEditor* openFile(const QString& path, QString* error = nullptr);
    bool save(CodeEditor* editor);
    // An empty `path` asks the user through the SavePathPrompt.
    bool saveAs(CodeEditor* editor, const QString& path = {});
    // False when the user cancelled (the tab stays).
    bool closeEditor(CodeEditor* editor);
    // Asks once (one tab unsaved: about it; more: the list), then closes every tab. False when
    // the user cancelled or a save failed: then no tab was closed.
    bool closeAll();
    // Reads the file again; with unsaved changes only if the ReloadPrompt agrees.
    bool reload(CodeEditor* editor);

    QStringList recentFiles() const;

    // Crash recovery: modified buffers are written to `store` every kRecoveryIntervalMs.
    static constexpr int kRecoveryIntervalMs = 5000;
    void setRecoveryStore(RecoveryStore* store);
    void saveRecoveryNow();
    // Reopens recovered buffers as modified editors (saving writes to their original file).
    void recover(const QList<RecoveryStore::Entry>& entries);
    void setTheme(Theme theme);
    // The editors' zoom (Edit ▸ Zoom In/Out/Reset and Ctrl+wheel), the same in every tab and
    // kept in the settings: classroom projectors need big text.
    void setZoom(int zoom);
    int zoom() const { return zoom_; }

signals:
    void currentEditorChanged(ofs::ide::CodeEditor* editor);
    void editorAssembled(ofs::ide::CodeEditor* editor);
    void editorBreakpointsChanged(ofs::ide::CodeEditor* editor);
    void recentFilesChanged();
    void fileError(const QString& message);
    void fileSaved(const QString& path);

private:
    double thrustLimit_N_ = 0;
    // Closes the tab without asking.
    void removeEditor(CodeEditor* editor);
    CodeEditor* addEditor(CodeEditor* editor);
    void updateTabTitle(CodeEditor* editor);
    void addRecentFile(const QString& path);
    bool writeEditor(CodeEditor* editor, const QString& path);
    void watch(const QString& path);
    void onFileChanged(const QString& path);

    UnsavedPrompt unsavedPrompt_;
    UnsavedListPrompt unsavedListPrompt_;
    SavePathPrompt savePathPrompt_;
    ReloadPrompt reloadPrompt_;
    ErrorReport errorReport_;
    int zoom_ = 0;
    QFileSystemWatcher watcher_;
    Theme theme_ = Theme::Light;
    int untitledCounter_ = 0;
    RecoveryStore* recovery_ = nullptr;
    QTimer recoveryTimer_;
};

} // namespace ofs::ide
