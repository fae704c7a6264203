// SPDX-License-Identifier: GPL-3.0-or-later
// The programs a user can load: the shipped ones (programs/) and the user's own folder, each
// with the first line of its header comment as a description.
#pragma once

#include <QStandardItemModel>

namespace ofs::ide {

class ProgramsModel : public QStandardItemModel {
    Q_OBJECT
public:
    enum Role { PathRole = Qt::UserRole + 1 };

    explicit ProgramsModel(QObject* parent = nullptr);

    // The shipped programs: $OFS_PROGRAMS_DIR, an installed share/ofs/programs, or the source
    // tree's programs/, the first that exists.
    static QString shippedDir();
    // The user's folder (~/OFS by default, kept in QSettings).
    static QString userDir();
    static void setUserDir(const QString& dir);
    // "; ballistic.asm — a sounding-rocket flight." gives "a sounding-rocket flight."
    static QString describe(const QString& path);

    void refresh();
    // Path of the first program named `fileName`, or empty.
    QString pathOf(const QString& fileName) const;
    // The first row named `fileName` (the shipped programs come first); invalid if none.
    QModelIndex indexOf(const QString& fileName) const;
};

} // namespace ofs::ide
