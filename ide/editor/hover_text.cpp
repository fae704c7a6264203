// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/editor/hover_text.h"

#include "ide/editor/asm_lexer.h"
#include "vm/isa.h"
#include "vm/memory_map.h"

#include <QObject>
#include <QRegularExpression>
#include <QStringList>

#include <string_view>

namespace ofs::ide {

namespace {

QString htmlEscape(std::string_view s) {
    return QString::fromUtf8(s.data(), s.size()).toHtmlEscaped();
}

} // namespace

// The letters of each register kind are taken in the order they first appear; an operand the
// description names no letter for keeps its kind's name (rN, fN, value, label|address).
QString operandSignature(const vm::InstructionInfo& info) {
    const QString description =
        QString::fromUtf8(info.description.data(), static_cast<qsizetype>(info.description.size()));
    QStringList intRoles, floatRoles;
    static const QRegularExpression role(QStringLiteral("\\b([rf])([A-Z])\\b"));
    for (auto it = role.globalMatch(description); it.hasNext();) {
        const QString name = it.next().captured(0);
        QStringList& roles = name.startsWith(QLatin1Char('r')) ? intRoles : floatRoles;
        if (!roles.contains(name)) roles << name;
    }
    const bool namesValue = description.contains(QLatin1String("value"));
    QStringList parts;
    int nextInt = 0, nextFloat = 0;
    for (int i = 0; i < info.operandCount; ++i) {
        const vm::OperandKind kind = info.operands[i];
        if (kind == vm::OperandKind::IntReg && nextInt < intRoles.size()) {
            parts << intRoles[nextInt++];
        } else if (kind == vm::OperandKind::FloatReg && nextFloat < floatRoles.size()) {
            parts << floatRoles[nextFloat++];
        } else if ((kind == vm::OperandKind::Imm32 || kind == vm::OperandKind::Float64) &&
                   namesValue) {
            parts << QStringLiteral("value");
        } else {
            const auto name = vm::operandKindName(kind);
            parts << QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size()));
        }
    }
    return parts.join(QStringLiteral(", "));
}

QString hoverText(const vm::Program& program, const QByteArray& lineText, int line, int column,
                  bool pl0) {

    QStringList problems;
    for (const vm::Diagnostic& d : program.diagnostics) {
        if (d.line != line) continue;
        const bool covers =
            d.endColumn > d.column ? (column >= d.column && column < d.endColumn) : true;
        if (!covers) continue;
        QString text = (d.severity == vm::Diagnostic::Severity::Error ? QObject::tr("error: ")
                                                                      : QObject::tr("warning: ")) +
                       QString::fromStdString(d.message);
        if (!d.hint.empty())
            text += QStringLiteral(" (") + QString::fromStdString(d.hint) + QLatin1Char(')');
        problems << text.toHtmlEscaped();
    }
    if (!problems.isEmpty()) return problems.join(QStringLiteral("<br>"));
    if (pl0) return {}; // the hover help below is the assembly language's

    for (const AsmLexer::Token& t : AsmLexer::tokenizeLine(lineText)) {
        if (column - 1 < t.start || column - 1 >= t.start + t.length) continue;
        const QByteArray word = lineText.mid(t.start, t.length);
        const std::string_view name(word.constData(), word.size());
        switch (t.style) {
        case AsmLexer::Mnemonic:
            if (const vm::InstructionInfo* info = vm::instructionByMnemonic(name)) {
                return QStringLiteral("<b>%1</b> %2<br>%3<br><i>e.g.</i> <code>%4</code>")
                    .arg(htmlEscape(info->mnemonic), operandSignature(*info).toHtmlEscaped(),
                         htmlEscape(info->description), htmlEscape(info->example));
            }
            break;
        case AsmLexer::Predefined:
            if (const vm::PredefinedName* p = vm::findPredefinedName(name)) {
                if (p->kind == vm::PredefinedName::Kind::Telemetry) {
                    const QString unit =
                        p->unit.empty() ? QObject::tr("no unit") : htmlEscape(p->unit);
                    return QObject::tr(
                               "<b>%1</b>: telemetry at address %2 (0x%3), a double in %4<br>%5")
                        .arg(htmlEscape(p->name))
                        .arg(p->value)
                        .arg(p->value, 4, 16, QLatin1Char('0'))
                        .arg(unit, htmlEscape(p->description));
                }
                return QObject::tr("<b>%1</b> = %2: command code<br>%3")
                    .arg(htmlEscape(p->name))
                    .arg(p->value)
                    .arg(htmlEscape(p->description));
            }
            break;
        case AsmLexer::Register:
            return word.toLower().startsWith('f')
                       ? QObject::tr("<b>%1</b>: 64-bit floating-point register")
                             .arg(QString::fromLatin1(word))
                       : QObject::tr("<b>%1</b>: 32-bit integer register")
                             .arg(QString::fromLatin1(word));
        case AsmLexer::Label:
        case AsmLexer::Identifier: {
            QByteArray symbolName = word;
            if (symbolName.endsWith(':')) symbolName.chop(1);
            const auto it = program.symbols.find(symbolName.toStdString());
            if (it == program.symbols.end()) break;
            if (it->second.kind == vm::Symbol::Kind::Constant)
                return QObject::tr("<b>%1</b>: constant = %2 (line %3)")
                    .arg(QString::fromLatin1(symbolName))
                    .arg(it->second.value)
                    .arg(it->second.line);
            return QObject::tr("<b>%1</b>: label at address %2 (0x%3), line %4")
                .arg(QString::fromLatin1(symbolName))
                .arg(it->second.value)
                .arg(it->second.value, 4, 16, QLatin1Char('0'))
                .arg(it->second.line);
        }
        default:
            break;
        }
    }
    return {};
}

} // namespace ofs::ide
