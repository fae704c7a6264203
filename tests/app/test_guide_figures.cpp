// SPDX-License-Identifier: GPL-3.0-or-later
// The user guide's quoted figures against the build: a block of ofs-cli output the guide
// quotes, and a figure its prose gives, are marked with the command that makes them, and this
// test runs the command and looks for them in what it prints. A change that moves a figure
// fails here until the guide says the new one.
//   <!-- checked: ofs-cli ARGS -->            the fenced block after it: each line (but "…")
//   <!-- checked: ofs-cli ARGS :: TEXT -->    TEXT
// Lines are compared with runs of spaces made one, so a table's alignment may differ.
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QRegularExpression>
#include <QTest>

#include <map>

namespace {

QString squeezed(QString line) {
    return line.simplified();
}

struct Check {
    int line = 0; // in the guide, for the message
    QString args;
    QStringList expected;
};

QList<Check> checksIn(const QString& guide) {
    static const QRegularExpression marker(
        QStringLiteral(R"(<!-- checked: ofs-cli (.+?)(?: :: (.+?))? -->)"));
    const QStringList lines = guide.split(QLatin1Char('\n'));
    QList<Check> checks;
    for (int i = 0; i < lines.size(); ++i) {
        const QRegularExpressionMatch m = marker.match(lines[i]);
        if (!m.hasMatch()) continue;
        Check c{i + 1, m.captured(1), {}};
        if (m.hasCaptured(2) && !m.captured(2).isEmpty()) {
            c.expected << squeezed(m.captured(2));
        } else {
            int j = i + 1;
            while (j < lines.size() && !lines[j].startsWith(QStringLiteral("```")))
                ++j;
            for (++j; j < lines.size() && !lines[j].startsWith(QStringLiteral("```")); ++j)
                if (!lines[j].trimmed().isEmpty() && lines[j].trimmed() != QStringLiteral("…"))
                    c.expected << squeezed(lines[j]);
        }
        checks << c;
    }
    return checks;
}

} // namespace

class TestGuideFigures : public QObject {
    Q_OBJECT

    std::map<QString, QString> outputs_; // one run a command, however many checks name it

    QString outputOf(const QString& args) {
        if (const auto it = outputs_.find(args); it != outputs_.end()) return it->second;
        QProcess p;
        p.setWorkingDirectory(QStringLiteral(OFS_SOURCE_DIR));
        p.start(QStringLiteral(OFS_CLI_PATH), QProcess::splitCommand(args));
        p.waitForFinished(300000);
        QString out = QString::fromUtf8(p.readAllStandardOutput());
        QStringList squeezedLines;
        for (const QString& line : out.split(QLatin1Char('\n')))
            squeezedLines << squeezed(line);
        return outputs_[args] = squeezedLines.join(QLatin1Char('\n'));
    }

private slots:
    void theGuideMarksItsQuotedFigures() {
        QFile file(QStringLiteral(OFS_SOURCE_DIR "/docs/user-guide.md"));
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QList<Check> checks = checksIn(QString::fromUtf8(file.readAll()));
        // The summary of leo.asm, attitude_hold's, the ephemeris table and the prose figures.
        QVERIFY2(checks.size() >= 6, qPrintable(QString::number(checks.size())));
    }

    // The tour of the window lists what the Scenario box offers: every shipped preset.
    void theTourNamesEveryScenarioPreset() {
        QFile file(QStringLiteral(OFS_SOURCE_DIR "/docs/user-guide.md"));
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QString guide = QString::fromUtf8(file.readAll());
        const qsizetype from = guide.indexOf(QStringLiteral("## 3. A tour of the window"));
        const qsizetype to = guide.indexOf(QStringLiteral("\n## 4."), from);
        QVERIFY(from >= 0 && to > from);
        const QString tour = guide.mid(from, to - from);
        const QDir presets(QStringLiteral(OFS_SOURCE_DIR "/resources/scenarios"));
        const QStringList files = presets.entryList({QStringLiteral("*.json")}, QDir::Files);
        QVERIFY(!files.isEmpty());
        for (const QString& f : files) {
            const QString name = QFileInfo(f).completeBaseName();
            QVERIFY2(tour.contains(QLatin1Char('`') + name + QLatin1Char('`')), qPrintable(name));
        }
    }

    void everyQuotedFigureIsWhatTheBuildPrints() {
        QFile file(QStringLiteral(OFS_SOURCE_DIR "/docs/user-guide.md"));
        QVERIFY(file.open(QIODevice::ReadOnly));
        for (const Check& c : checksIn(QString::fromUtf8(file.readAll()))) {
            const QString out = outputOf(c.args);
            const QStringList outLines = out.split(QLatin1Char('\n'));
            for (const QString& expected : c.expected) {
                const bool found = expected.contains(QLatin1Char('\n'))
                                       ? out.contains(expected)
                                       : outLines.contains(expected) || out.contains(expected);
                QVERIFY2(found, qPrintable(QStringLiteral("docs/user-guide.md:%1: `ofs-cli %2` "
                                                          "does not print: %3")
                                               .arg(c.line)
                                               .arg(c.args, expected)));
            }
        }
    }
};

QTEST_GUILESS_MAIN(TestGuideFigures)
#include "test_guide_figures.moc"
