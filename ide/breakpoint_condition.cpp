#include "ide/breakpoint_condition.h"

#include "vm/memory_map.h"

#include <QRegularExpression>

namespace ofs::ide {

bool BreakpointCondition::holds(const vm::Machine& machine) const {
    double left = 0;
    switch (source) {
    case Source::IntRegister:
        left = static_cast<std::int32_t>(machine.registers().r[reg]);
        break;
    case Source::FloatRegister:
        left = machine.registers().f[reg];
        break;
    case Source::Telemetry:
        left = machine.readDouble(address) * scale;
        break;
    }
    switch (op) {
    case Op::Less:
        return left < value;
    case Op::LessEqual:
        return left <= value;
    case Op::Greater:
        return left > value;
    case Op::GreaterEqual:
        return left >= value;
    case Op::Equal:
        return left == value;
    case Op::NotEqual:
        return left != value;
    }
    return true;
}

std::optional<BreakpointCondition> parseBreakpointCondition(const QString& text, QString* error) {
    static const QRegularExpression form(
        QStringLiteral(R"(^\s*([A-Za-z_][A-Za-z0-9_]*)\s*(<=|>=|==|!=|<|>|=)\s*(\S+)\s*$)"));
    const auto fail = [&](const QString& why) -> std::optional<BreakpointCondition> {
        if (error) *error = why;
        return std::nullopt;
    };
    const QRegularExpressionMatch m = form.match(text);
    if (!m.hasMatch())
        return fail(QObject::tr("write NAME OP NUMBER, e.g. altitude > 100 or r3 == 0"));

    BreakpointCondition c;
    c.text = text.trimmed();
    const QString name = m.captured(1);
    const QString lower = name.toLower();
    static const QRegularExpression reg(QStringLiteral(R"(^([rf])(\d{1,2})$)"));
    if (const auto rm = reg.match(lower); rm.hasMatch() && rm.captured(2).toInt() <= 15) {
        c.source = rm.captured(1) == QLatin1String("r")
                       ? BreakpointCondition::Source::IntRegister
                       : BreakpointCondition::Source::FloatRegister;
        c.reg = rm.captured(2).toInt();
    } else {
        const vm::PredefinedName* found = nullptr;
        if (lower == QLatin1String("time")) {
            found = vm::findPredefinedName("TM_TIMESTAMP");
            c.scale = 1e-3;
        } else {
            const QByteArray full =
                (name.startsWith(QLatin1String("TM_")) ? name
                                                       : QStringLiteral("TM_") + name.toUpper())
                    .toLatin1();
            found = vm::findPredefinedName(
                std::string_view(full.constData(), static_cast<std::size_t>(full.size())));
        }
        if (!found || found->kind != vm::PredefinedName::Kind::Telemetry)
            return fail(QObject::tr("'%1' is no register or telemetry name").arg(name));
        c.source = BreakpointCondition::Source::Telemetry;
        c.address = found->value;
    }
    const QString op = m.captured(2);
    using Op = BreakpointCondition::Op;
    c.op = op == QLatin1String("<")    ? Op::Less
           : op == QLatin1String("<=") ? Op::LessEqual
           : op == QLatin1String(">")  ? Op::Greater
           : op == QLatin1String(">=") ? Op::GreaterEqual
           : op == QLatin1String("!=") ? Op::NotEqual
                                       : Op::Equal;
    bool ok = false;
    const QString number = m.captured(3);
    c.value = number.startsWith(QLatin1String("0x"), Qt::CaseInsensitive)
                  ? static_cast<double>(number.mid(2).toLongLong(&ok, 16))
                  : number.toDouble(&ok);
    if (!ok) return fail(QObject::tr("'%1' is not a number").arg(number));
    return c;
}

} // namespace ofs::ide
