// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/editor/completion.h"

#include "ide/editor/pl0_lexer.h"
#include "pl0/compiler.h"
#include "pl0/lexer.h"
#include "vm/isa.h"
#include "vm/memory_map.h"

#include <algorithm>
#include <cctype>

namespace ofs::ide {

QStringList assemblyNames(const vm::Program& program) {
    QStringList all;
    for (const vm::InstructionInfo& info : vm::instructions())
        all << QString::fromUtf8(info.mnemonic.data(), info.mnemonic.size());
    for (const char* d : {"db", "dw", "dd", "byte", "equ", "org"})
        all << QString::fromLatin1(d);
    for (int i = 0; i < 16; ++i)
        all << QStringLiteral("r%1").arg(i) << QStringLiteral("f%1").arg(i);
    for (const vm::PredefinedName& p : vm::predefinedNames())
        all << QString::fromUtf8(p.name.data(), p.name.size());
    for (const auto& [name, symbol] : program.symbols)
        all << QString::fromStdString(name);
    return all;
}

QStringList pl0Names(const std::string& source) {
    return Pl0Lexer::words() + declaredPl0Names(source);
}

QStringList declaredPl0Names(const std::string& source) {
    pl0::Diagnostics ignored;
    const std::vector<pl0::Token> tokens = pl0::tokenize(source, ignored);
    enum class Section { None, Const, Var, Parameters } section = Section::None;
    QStringList names;
    const QStringList lines = QString::fromStdString(source).split(QLatin1Char('\n'));
    // As written: the tokens keep names in lower case.
    const auto spelt = [&](const pl0::Token& t) {
        const QString line = lines.value(t.line - 1);
        const QString text = line.mid(t.column - 1, t.length);
        return text.compare(QString::fromStdString(t.text), Qt::CaseInsensitive) == 0
                   ? text
                   : QString::fromStdString(t.text);
    };
    const auto isName = [](const pl0::Token& t) { return t.kind == pl0::Token::Kind::Name; };
    for (std::size_t i = 0; i < tokens.size(); ++i) {
        const pl0::Token& t = tokens[i];
        const pl0::Token* next = i + 1 < tokens.size() ? &tokens[i + 1] : nullptr;
        if (isName(t) && (t.text == "procedure" || t.text == "function")) {
            if (next && isName(*next)) names << spelt(*next);
            section = Section::None;
            if (i + 2 < tokens.size() && tokens[i + 2].text == "(") section = Section::Parameters;
            i += 1;
            continue;
        }
        if (isName(t) && t.text == "const")
            section = Section::Const;
        else if (isName(t) && t.text == "var")
            section = Section::Var;
        else if (isName(t) && t.text == "begin")
            section = Section::None;
        else if (t.text == ")" && section == Section::Parameters)
            section = Section::None;
        else if (isName(t) && section != Section::None && next &&
                 (next->text == "," || next->text == ":" ||
                  (section == Section::Const && next->text == "=") ||
                  (section == Section::Var && next->text == ";")))
            names << spelt(t);
    }
    names.removeDuplicates();
    const QStringList reserved = Pl0Lexer::words();
    names.removeIf([&](const QString& n) { return reserved.contains(n, Qt::CaseInsensitive); });
    return names;
}

QStringList completions(const QStringList& names, const QString& prefix) {
    QStringList result;
    for (const QString& word : names)
        if (word.startsWith(prefix, Qt::CaseInsensitive) &&
            word.compare(prefix, Qt::CaseInsensitive) != 0)
            result << word;
    std::sort(result.begin(), result.end(), [](const QString& a, const QString& b) {
        return a.compare(b, Qt::CaseInsensitive) < 0;
    });
    result.erase(std::unique(result.begin(), result.end()), result.end());
    return result;
}

bool isCompleteWord(const QStringList& names, const QString& word) {
    if (word.isEmpty()) return false;
    return std::any_of(names.begin(), names.end(), [&word](const QString& name) {
        return name.compare(word, Qt::CaseInsensitive) == 0;
    });
}

QString completionPrefix(const QByteArray& before, bool pl0) {
    if (pl0 ? before.contains("//") || before.lastIndexOf('{') > before.lastIndexOf('}')
            : before.contains(';'))
        return {};
    int i = static_cast<int>(before.size());
    while (i > 0) {
        const char c = before[i - 1];
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || (c == '.' && !pl0))) break;
        --i;
    }
    return QString::fromLatin1(before.mid(i));
}

} // namespace ofs::ide
