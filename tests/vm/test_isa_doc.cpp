// SPDX-License-Identifier: GPL-3.0-or-later
// docs/isa.md against the instruction table (one source of truth): every instruction is
// documented with the opcode, operands and size the table gives, the doc names no instruction the
// table lacks, and its examples and predefined names are real.
#include "vm/assembler.h"
#include "vm/isa.h"
#include "vm/memory_map.h"
#include "vm/telemetry_table.h"

#include <QFile>
#include <QRegularExpression>
#include <QStringList>
#include <QTest>

#include <map>

using namespace ofs::vm;

namespace {

struct DocRow {
    int opcode = -1;
    QString mnemonic;
    QStringList operands; // as written: "rD", "imm32", …; empty for "—"
    int size = 0;
    QString example;
    int lineNumber = 0;
};

QString readDoc() {
    QFile file(OFS_SOURCE_DIR "/docs/isa.md");
    if (!file.open(QIODevice::ReadOnly)) return {};
    return QString::fromUtf8(file.readAll());
}

QString unquote(QString cell) {
    cell = cell.trimmed();
    if (cell.startsWith('`') && cell.endsWith('`') && cell.size() >= 2)
        cell = cell.mid(1, cell.size() - 2);
    return cell;
}

// The instruction reference: table rows whose first cell is an opcode like 0x0B.
QList<DocRow> instructionRows(const QString& doc) {
    QList<DocRow> rows;
    static const QRegularExpression opcode("^0x[0-9A-Fa-f]{2}$");
    const QStringList lines = doc.split('\n');
    for (int i = 0; i < lines.size(); ++i) {
        const QString line = lines[i].trimmed();
        if (!line.startsWith('|')) continue;
        // Split on '|' not escaped as '\|' (the vor row's meaning contains one).
        QStringList cells;
        QString cell;
        for (int c = 1; c < line.size(); ++c) {
            if (line[c] == '|' && line[c - 1] != '\\') {
                cells << cell;
                cell.clear();
            } else {
                cell += line[c];
            }
        }
        if (cells.size() < 6 || !opcode.match(cells[0].trimmed()).hasMatch()) continue;
        DocRow row;
        row.opcode = cells[0].trimmed().mid(2).toInt(nullptr, 16);
        row.mnemonic = unquote(cells[1]);
        const QString operands = cells[2].trimmed();
        if (operands != QStringLiteral("—"))
            for (const QString& op : operands.split(','))
                row.operands << op.trimmed();
        row.size = cells[3].trimmed().toInt();
        row.example = unquote(cells[5]);
        row.lineNumber = i + 1;
        rows << row;
    }
    return rows;
}

// What a documented operand name stands for: rX, fX, imm32, double, label.
std::optional<OperandKind> kindOf(const QString& name) {
    static const QRegularExpression reg("^([rf])[A-Z]$");
    if (const auto m = reg.match(name); m.hasMatch())
        return m.captured(1) == "r" ? OperandKind::IntReg : OperandKind::FloatReg;
    if (name == "imm32") return OperandKind::Imm32;
    if (name == "double") return OperandKind::Float64;
    if (name == "label") return OperandKind::Address;
    return std::nullopt;
}

// Assembles an example, defining whatever labels it jumps to.
Program assembleExample(const QString& example) {
    std::string source = example.toStdString() + "\n";
    Program program = assemble(source);
    static const QRegularExpression undefined("^undefined label '(.+)'$");
    for (const Diagnostic& d : program.diagnostics)
        if (const auto m = undefined.match(QString::fromStdString(d.message)); m.hasMatch())
            source += m.captured(1).toStdString() + ":\n";
    return assemble(source);
}

// A row of the telemetry table in docs/isa.md: | address | `TM_NAME` | unit | meaning |.
struct TelemetryDocRow {
    QString address, name, unit, meaning;
    int lineNumber = 0;
};

// The rows of the "### Telemetry" section's table.
QList<TelemetryDocRow> telemetryRows(const QString& doc) {
    QList<TelemetryDocRow> rows;
    const QStringList lines = doc.split('\n');
    bool inSection = false;
    for (int i = 0; i < lines.size(); ++i) {
        const QString line = lines[i].trimmed();
        if (line.startsWith(QLatin1String("###"))) {
            inSection = line.startsWith(QLatin1String("### Telemetry"));
            continue;
        }
        if (!inSection || !line.startsWith('|')) continue;
        const QStringList cells = line.mid(1, line.size() - 2).split('|');
        if (cells.size() != 4 || !unquote(cells[1]).startsWith(QLatin1String("TM_"))) continue;
        TelemetryDocRow row;
        row.address = cells[0].trimmed();
        row.name = unquote(cells[1]);
        row.unit = cells[2].trimmed();
        if (row.unit == QStringLiteral("—")) row.unit.clear();
        row.meaning = cells[3].trimmed();
        row.lineNumber = i + 1;
        rows << row;
    }
    return rows;
}

struct TelemetryTableRow {
    const char* name;
    std::uint32_t address;
    const char* unit;
    const char* description;
};

constexpr TelemetryTableRow kTelemetryTable[] = {
#define OFS_TM_ROW(name, address, unit, desc, ...) {#name, address, unit, desc},
    OFS_TELEMETRY_TABLE(OFS_TM_ROW)
#undef OFS_TM_ROW
};

QString where(const DocRow& row) {
    return QString("docs/isa.md:%1: %2").arg(row.lineNumber).arg(row.mnemonic);
}

} // namespace

class TestIsaDoc : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        doc_ = readDoc();
        QVERIFY2(!doc_.isEmpty(), "docs/isa.md is missing");
        rows_ = instructionRows(doc_);
        QVERIFY2(!rows_.isEmpty(), "docs/isa.md has no instruction table");
    }

    void everyInstructionIsDocumentedOnce() {
        for (const InstructionInfo& info : instructions()) {
            int found = 0;
            for (const DocRow& row : rows_)
                found += row.mnemonic == QLatin1String(info.mnemonic.data(), info.mnemonic.size());
            QVERIFY2(found == 1,
                     qPrintable(QString("'%1' is documented %2 times")
                                    .arg(QLatin1String(info.mnemonic.data(), info.mnemonic.size()))
                                    .arg(found)));
        }
    }

    void docListsNoInstructionTheTableLacks() {
        for (const DocRow& row : rows_)
            QVERIFY2(instructionByMnemonic(row.mnemonic.toStdString()),
                     qPrintable(where(row) + " is not in the table"));
    }

    void documentedOpcodesMatchTheTable() {
        for (const DocRow& row : rows_) {
            const InstructionInfo* info = instructionByMnemonic(row.mnemonic.toStdString());
            if (!info) continue;
            QVERIFY2(row.opcode == static_cast<int>(info->opcode),
                     qPrintable(where(row) + ": wrong opcode"));
        }
    }

    void documentedOperandsMatchTheTable() {
        for (const DocRow& row : rows_) {
            const InstructionInfo* info = instructionByMnemonic(row.mnemonic.toStdString());
            if (!info) continue;
            QVERIFY2(row.operands.size() == info->operandCount,
                     qPrintable(where(row) + ": wrong operand count"));
            for (int i = 0; i < info->operandCount; ++i) {
                const auto kind = kindOf(row.operands[i]);
                QVERIFY2(kind,
                         qPrintable(where(row) + ": unknown operand name " + row.operands[i]));
                QVERIFY2(*kind == info->operands[static_cast<std::size_t>(i)],
                         qPrintable(where(row) + ": operand " + row.operands[i] +
                                    " disagrees with the table"));
            }
        }
    }

    void documentedSizesMatchTheTable() {
        for (const DocRow& row : rows_) {
            const InstructionInfo* info = instructionByMnemonic(row.mnemonic.toStdString());
            if (!info) continue;
            QVERIFY2(row.size == info->size(), qPrintable(where(row) + ": wrong size"));
        }
    }

    void everyExampleAssemblesToItsInstruction() {
        for (const DocRow& row : rows_) {
            const InstructionInfo* info = instructionByMnemonic(row.mnemonic.toStdString());
            if (!info) continue;
            const Program program = assembleExample(row.example);
            QVERIFY2(program.ok(),
                     qPrintable(where(row) + ": example does not assemble: " + row.example));
            QVERIFY2(!program.image.empty() &&
                         program.image[0] == static_cast<std::uint8_t>(info->opcode) &&
                         static_cast<int>(program.image.size()) == info->size(),
                     qPrintable(where(row) + ": example is another instruction: " + row.example));
        }
    }

    void everyCodeBlockAssembles() {
        static const QRegularExpression block("```asm\\n(.*?)```",
                                              QRegularExpression::DotMatchesEverythingOption);
        int blocks = 0;
        for (auto it = block.globalMatch(doc_); it.hasNext(); ++blocks) {
            const QString code = it.next().captured(1);
            const Program program = assemble(code.toStdString());
            std::string errors;
            for (const Diagnostic& d : program.diagnostics)
                errors += formatDiagnostic("example", d) + "\n";
            QVERIFY2(program.ok() && program.diagnostics.empty(),
                     (code.toStdString() + errors).c_str());
        }
        QVERIFY(blocks > 0);
    }

    void everyPredefinedNameIsDocumentedWithItsValue() {
        for (const PredefinedName& name : predefinedNames()) {
            const QString pattern = QString("\\|\\s*%1\\s*\\|\\s*`%2`\\s*\\|")
                                        .arg(name.value)
                                        .arg(QLatin1String(name.name.data(), name.name.size()));
            QVERIFY2(doc_.contains(QRegularExpression(pattern)),
                     qPrintable(QString("docs/isa.md lacks the row for %1 = %2")
                                    .arg(QLatin1String(name.name.data(), name.name.size()))
                                    .arg(name.value)));
        }
    }

    // The table's words lie in the block as whole doubles (8-aligned), each at its own address,
    // and each is a predefined name of the assembler.
    void theTelemetryTableIsWellFormed() {
        std::map<std::uint32_t, const char*> byAddress;
        for (const TelemetryTableRow& word : kTelemetryTable) {
            QVERIFY2(word.address >= kTelemetryBase && word.address + 8 <= kTelemetryEnd,
                     word.name);
            QVERIFY2(word.address % 8 == 0, word.name);
            QVERIFY2(byAddress.emplace(word.address, word.name).second, word.name);
            QVERIFY2(QByteArray(word.name).startsWith("TM_"), word.name);
            QVERIFY2(findPredefinedName(word.name), word.name);
        }
        QCOMPARE(byAddress.size(), std::size(kTelemetryTable));
    }

    // docs/isa.md's telemetry table is the table's rows: each once, with its address, unit and
    // meaning, and none the table lacks.
    void theTelemetryTableIsTheTable() {
        const QList<TelemetryDocRow> rows = telemetryRows(doc_);
        QVERIFY2(!rows.isEmpty(), "docs/isa.md has no telemetry table");
        for (const TelemetryTableRow& word : kTelemetryTable) {
            QList<TelemetryDocRow> found;
            for (const TelemetryDocRow& row : rows)
                if (row.name == QLatin1String(word.name)) found << row;
            QVERIFY2(found.size() == 1, qPrintable(QString("%1 is documented %2 times")
                                                       .arg(QLatin1String(word.name))
                                                       .arg(found.size())));
            const TelemetryDocRow& row = found.front();
            const QString at = QString("docs/isa.md:%1: %2: ").arg(row.lineNumber).arg(row.name);
            QVERIFY2(row.address == QString::number(word.address),
                     qPrintable(at + "address " + row.address));
            QVERIFY2(row.unit == QString::fromUtf8(word.unit), qPrintable(at + "unit " + row.unit));
            QVERIFY2(row.meaning == QString::fromUtf8(word.description),
                     qPrintable(at + "meaning '" + row.meaning + "' is not the table's '" +
                                QString::fromUtf8(word.description) + "'"));
        }
        for (const TelemetryDocRow& row : rows) {
            bool known = false;
            for (const TelemetryTableRow& word : kTelemetryTable)
                known = known || row.name == QLatin1String(word.name);
            QVERIFY2(known, qPrintable(QString("docs/isa.md:%1: %2 is not in the table")
                                           .arg(row.lineNumber)
                                           .arg(row.name)));
        }
    }

    void everyDirectiveIsDocumented() {
        for (const std::string_view directive : directiveNames())
            QVERIFY2(doc_.contains(QRegularExpression(
                         QString("\\|\\s*`%1[ `]")
                             .arg(QString::fromUtf8(directive.data(), directive.size())))),
                     qPrintable(QString("directive %1 has no row")
                                    .arg(QString::fromUtf8(directive.data(), directive.size()))));
    }

    void docExplainsTheDifferencesFromTheOriginalDesign() {
        QVERIFY(doc_.contains("Differences from the original design"));
    }

private:
    QString doc_;
    QList<DocRow> rows_;
};

QTEST_GUILESS_MAIN(TestIsaDoc)
#include "test_isa_doc.moc"
