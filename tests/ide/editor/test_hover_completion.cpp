// SPDX-License-Identifier: GPL-3.0-or-later
// The editor's hover text and completion list as the functions they are (hover_text.h,
// completion.h): a program and a line in, text out; no editor widget.
#include "ide/editor/completion.h"
#include "ide/editor/hover_text.h"

#include "vm/assembler.h"
#include "vm/isa.h"
#include "vm/memory_map.h"

#include <QtTest>

#include <algorithm>

using namespace ofs;
using namespace ofs::ide;

namespace {

QString html(std::string_view s) {
    return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size())).toHtmlEscaped();
}

// The hover over the first occurrence of `word` on `line` (1-based) of `source`.
QString hoverOver(const QString& source, int line, const QString& word) {
    const vm::Program program = vm::assemble(source.toStdString());
    const QByteArray text = source.split(QLatin1Char('\n')).value(line - 1).toLatin1();
    const auto at = text.indexOf(word.toLatin1());
    if (at < 0) return QStringLiteral("(no %1 on line %2)").arg(word).arg(line);
    return hoverText(program, text, line, static_cast<int>(at) + 2);
}

bool sortedIgnoringCase(const QStringList& list) {
    return std::is_sorted(list.begin(), list.end(), [](const QString& a, const QString& b) {
        return a.compare(b, Qt::CaseInsensitive) < 0;
    });
}

} // namespace

class TestHoverCompletion : public QObject {
    Q_OBJECT
private slots:
    void hoverOnAMnemonicGivesItsTableDescriptionAndExample() {
        for (const char* mnemonic : {"fld", "fset", "st", "cmd", "halt"}) {
            const vm::InstructionInfo* info = vm::instructionByMnemonic(mnemonic);
            QVERIFY2(info, mnemonic);
            const QString source =
                QStringLiteral("        %1\n")
                    .arg(QString::fromUtf8(info->example.data(), info->example.size()));
            const QString text = hoverOver(source, 1, QString::fromLatin1(mnemonic));
            QVERIFY2(text.startsWith(QStringLiteral("<b>%1</b>").arg(mnemonic)), qPrintable(text));
            QVERIFY2(text.contains(html(info->description)), qPrintable(text));
            QVERIFY2(text.contains(html(info->example)), qPrintable(text));
        }
    }

    void hoverOnAMnemonicNamesItsOperandsWithTheDescriptionsLetters() {
        const QString text = hoverOver(QStringLiteral("        fld f0, r1\n"), 1, "fld");
        QVERIFY2(text.contains(QLatin1String("<b>fld</b> fD, rA")), qPrintable(text));
        QCOMPARE(operandSignature(*vm::instructionByMnemonic("fset")), QStringLiteral("fD, value"));
    }

    void hoverOnATelemetryNameGivesItsAddressAndUnit() {
        const vm::PredefinedName* altitude = vm::findPredefinedName("TM_ALTITUDE");
        QVERIFY(altitude);
        const QString text =
            hoverOver(QStringLiteral("        set r3, TM_ALTITUDE\n"), 1, "TM_ALTITUDE");
        QVERIFY2(text.contains(QStringLiteral("address %1 (0x%2)")
                                   .arg(altitude->value)
                                   .arg(altitude->value, 4, 16, QLatin1Char('0'))),
                 qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("a double in %1").arg(html(altitude->unit))),
                 qPrintable(text));
        QVERIFY2(text.contains(html(altitude->description)), qPrintable(text));
    }

    void hoverOnACommandNameGivesItsCode() {
        const vm::PredefinedName* thrust = vm::findPredefinedName("CMD_THRUST");
        QVERIFY(thrust);
        const QString text =
            hoverOver(QStringLiteral("        set r0, CMD_THRUST\n"), 1, "CMD_THRUST");
        QVERIFY2(text.contains(QStringLiteral("= %1: command code").arg(thrust->value)),
                 qPrintable(text));
    }

    void hoverOnALabelGivesItsAddressAndLine() {
        const QString source = QStringLiteral("        set r1, 0\nloop:   jmp loop\n");
        const vm::Program program = vm::assemble(source.toStdString());
        QVERIFY(program.ok());
        const std::uint32_t address = program.symbols.at("loop").value;
        const QString expected = QStringLiteral("<b>loop</b>: label at address %1 (0x%2), line 2")
                                     .arg(address)
                                     .arg(address, 4, 16, QLatin1Char('0'));
        // On the definition and on a use alike.
        QCOMPARE(hoverOver(source, 2, "loop:"), expected);
        const QByteArray line = "loop:   jmp loop";
        QCOMPARE(hoverText(program, line, 2, static_cast<int>(line.lastIndexOf("loop")) + 1),
                 expected);
    }

    void hoverOnAConstantGivesItsValue() {
        const QString source = QStringLiteral("        equ limit, 42\n        set r1, limit\n");
        const QString text = hoverOver(source, 2, "limit");
        QVERIFY2(text.contains(QLatin1String("constant = 42 (line 1)")), qPrintable(text));
    }

    void hoverOnARegisterGivesItsKind() {
        const QString source = QStringLiteral("        fld f0, r1\n");
        QVERIFY(hoverOver(source, 1, "f0").contains(QLatin1String("64-bit floating-point")));
        QVERIFY(hoverOver(source, 1, "r1").contains(QLatin1String("32-bit integer")));
    }

    void hoverOnAProblemShowsTheProblemFirst() {
        const QString source = QStringLiteral("        jmp nowhere\n");
        const vm::Program program = vm::assemble(source.toStdString());
        QVERIFY(!program.diagnostics.empty());
        const vm::Diagnostic& d = program.diagnostics.front();
        const QString text = hoverText(program, "        jmp nowhere", d.line, d.column);
        QVERIFY2(text.startsWith(QLatin1String("error: ")), qPrintable(text));
    }

    void hoverOverNothingKnownIsEmpty() {
        const QString source = QStringLiteral("        halt ; the end\n");
        QVERIFY(hoverOver(source, 1, "the").isEmpty());
        // Flight PL/0: only the problems, no assembly help.
        const vm::Program none;
        QVERIFY(hoverText(none, "halt", 1, 2, true).isEmpty());
    }

    void completionAfterAPrefixListsMnemonicsInOrder() {
        const QStringList names = assemblyNames(vm::Program{});
        const QStringList list = completions(names, QStringLiteral("fs"));
        QVERIFY2(list.contains(QStringLiteral("fset")) && list.contains(QStringLiteral("fst")),
                 qPrintable(list.join(' ')));
        QVERIFY(sortedIgnoringCase(list));
        for (const QString& w : list)
            QVERIFY2(w.startsWith(QLatin1String("fs")), qPrintable(w));
        // Every instruction starting with the prefix, none left out.
        int expected = 0;
        for (const vm::InstructionInfo& info : vm::instructions())
            expected += info.mnemonic.starts_with("fs") ? 1 : 0;
        QCOMPARE(list.size(), expected);
    }

    void theConsoleInstructionsAndPrintAreOfferedAndExplained() {
        // The editor reads the instruction table and PL/0's built-ins: nothing of its own to add.
        const QStringList list = completions(assemblyNames(vm::Program{}), QStringLiteral("ou"));
        QCOMPARE(list, (QStringList{"out", "outf", "outi"}));
        for (const char* mnemonic : {"out", "outi", "outf"}) {
            const vm::InstructionInfo* info = vm::instructionByMnemonic(mnemonic);
            QVERIFY2(info, mnemonic);
            const QString text =
                hoverOver(QStringLiteral("        %1\n")
                              .arg(QString::fromUtf8(info->example.data(), info->example.size())),
                          1, QString::fromLatin1(mnemonic));
            QVERIFY2(text.contains(QStringLiteral("console")), qPrintable(text));
        }
        QVERIFY(completions(pl0Names("begin end."), QStringLiteral("pri"))
                    .contains(QStringLiteral("print")));
    }

    void completionAfterAPrefixListsRegistersInOrder() {
        const QStringList list = completions(assemblyNames(vm::Program{}), QStringLiteral("r1"));
        QCOMPARE(list, (QStringList{"r10", "r11", "r12", "r13", "r14", "r15"}));
    }

    void completionAfterAPrefixListsTelemetryNamesInOrder() {
        const QStringList list = completions(assemblyNames(vm::Program{}), QStringLiteral("tm_"));
        QStringList expected;
        for (const vm::PredefinedName& p : vm::predefinedNames())
            if (p.kind == vm::PredefinedName::Kind::Telemetry)
                expected << QString::fromUtf8(p.name.data(), static_cast<qsizetype>(p.name.size()));
        std::sort(expected.begin(), expected.end(), [](const QString& a, const QString& b) {
            return a.compare(b, Qt::CaseInsensitive) < 0;
        });
        QCOMPARE(list, expected);
        QVERIFY(list.contains(QStringLiteral("TM_ALTITUDE")));
    }

    void completionOffersTheProgramsOwnLabels() {
        const vm::Program program = vm::assemble("liftoff: halt\n");
        const QStringList list = completions(assemblyNames(program), QStringLiteral("lif"));
        QCOMPARE(list, QStringList{QStringLiteral("liftoff")});
    }

    void aCompleteWordIsNotOfferedAgain() {
        const QStringList names = assemblyNames(vm::Program{});
        QVERIFY(isCompleteWord(names, QStringLiteral("FCMP")));
        QVERIFY(isCompleteWord(names, QStringLiteral("f1")));
        QVERIFY(!isCompleteWord(names, QStringLiteral("fcm")));
        QVERIFY(!completions(names, QStringLiteral("fcmp")).contains(QStringLiteral("fcmp")));
    }

    void pl0CompletionOffersTheDeclaredNames() {
        const std::string source = "const Limit = 3;\nvar h, zetaKm: real;\n"
                                   "procedure climb(rate: real);\nbegin end;\nbegin\n  ze";
        const QStringList declared = declaredPl0Names(source);
        for (const char* name : {"Limit", "h", "zetaKm", "climb", "rate"})
            QVERIFY2(declared.contains(QString::fromLatin1(name)), name);
        QVERIFY(!declared.contains(QStringLiteral("real")));
        QCOMPARE(completions(pl0Names(source), QStringLiteral("ze")),
                 QStringList{QStringLiteral("zetaKm")});
    }

    void thePrefixIsTheWordBeforeTheCursorOutsideComments() {
        QCOMPARE(completionPrefix("        set r1, TM_AL", false), QStringLiteral("TM_AL"));
        QCOMPARE(completionPrefix("        halt ; fs", false), QString());
        QCOMPARE(completionPrefix("  x := al", true), QStringLiteral("al"));
        QCOMPARE(completionPrefix("  x := 1 // al", true), QString());
        QCOMPARE(completionPrefix("  { al", true), QString());
        QCOMPARE(completionPrefix("end.", true), QString());
    }
};

QTEST_GUILESS_MAIN(TestHoverCompletion)
#include "test_hover_completion.moc"
