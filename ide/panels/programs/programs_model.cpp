// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/panels/programs/programs_model.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QSettings>

namespace ofs::ide {

namespace {
const QString kUserDirKey = QStringLiteral("programs/userDir");
}

ProgramsModel::ProgramsModel(QObject* parent) : QStandardItemModel(parent) {
    setHorizontalHeaderLabels({tr("Program"), tr("Description")});
    refresh();
}

QString ProgramsModel::shippedDir() {
    QStringList candidates;
    if (qEnvironmentVariableIsSet("OFS_PROGRAMS_DIR"))
        candidates << qEnvironmentVariable("OFS_PROGRAMS_DIR");
    candidates << QCoreApplication::applicationDirPath() + QStringLiteral("/../share/ofs/programs");
#ifdef OFS_IDE_PROGRAMS_DIR
    candidates << QStringLiteral(OFS_IDE_PROGRAMS_DIR);
#endif
    for (const QString& c : candidates)
        if (QDir(c).exists()) return QDir(c).absolutePath();
    return {};
}

QString ProgramsModel::userDir() {
    return QSettings().value(kUserDirKey, QDir::home().filePath(QStringLiteral("OFS"))).toString();
}

void ProgramsModel::setUserDir(const QString& dir) {
    QSettings().setValue(kUserDirKey, dir);
}

QString ProgramsModel::describe(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return {};
    // The header comment's first line: `; name — what it does` in assembly, `{ name — … }` or
    // `// name — …` in Flight PL/0.
    QString first = QString::fromUtf8(f.readLine()).trimmed();
    if (first.startsWith(QLatin1Char(';')))
        first = first.mid(1).trimmed();
    else if (first.startsWith(QStringLiteral("//")))
        first = first.mid(2).trimmed();
    else if (first.startsWith(QLatin1Char('{')))
        first = first.mid(1).section(QLatin1Char('}'), 0, 0).trimmed();
    else
        return {};
    for (const QString& dash :
         {QStringLiteral(" — "), QStringLiteral(" - "), QStringLiteral(": ")}) {
        const int at = static_cast<int>(first.indexOf(dash));
        if (at >= 0) return first.mid(at + dash.size()).trimmed();
    }
    return first;
}

void ProgramsModel::refresh() {
    removeRows(0, rowCount());
    const auto addGroup = [this](const QString& title, const QString& dir) {
        auto* group = new QStandardItem(title);
        group->setEditable(false);
        group->setSelectable(false);
        group->setToolTip(dir);
        const QFileInfoList files =
            dir.isEmpty()
                ? QFileInfoList{}
                : QDir(dir).entryInfoList({QStringLiteral("*.asm"), QStringLiteral("*.pl0")},
                                          QDir::Files, QDir::Name);
        for (const QFileInfo& file : files) {
            auto* name = new QStandardItem(file.fileName());
            name->setData(file.absoluteFilePath(), PathRole);
            name->setToolTip(file.absoluteFilePath());
            name->setEditable(false);
            auto* description = new QStandardItem(describe(file.absoluteFilePath()));
            description->setData(file.absoluteFilePath(), PathRole);
            description->setEditable(false);
            group->appendRow({name, description});
        }
        if (files.isEmpty()) {
            auto* none = new QStandardItem(tr("(none yet: %1)").arg(QDir::toNativeSeparators(dir)));
            none->setEnabled(false);
            group->appendRow(none);
        }
        appendRow(group);
    };
    addGroup(tr("Shipped programs"), shippedDir());
    addGroup(tr("My programs"), userDir());
}

QModelIndex ProgramsModel::indexOf(const QString& fileName) const {
    for (int g = 0; g < rowCount(); ++g) {
        const QStandardItem* group = item(g);
        for (int r = 0; r < group->rowCount(); ++r)
            if (group->child(r)->text() == fileName) return group->child(r)->index();
    }
    return {};
}

QString ProgramsModel::pathOf(const QString& fileName) const {
    return indexOf(fileName).data(PathRole).toString();
}

} // namespace ofs::ide
