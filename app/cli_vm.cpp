// ofs-cli asm / disasm / exec: the flight computer on its own.
#include "app/cli.h"
#include "app/cli_common.h"

#include "vm/assembler.h"
#include "vm/disassembler.h"
#include "vm/fault_report.h"
#include "vm/machine.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace ofs::cli {

namespace {

using nlohmann::json;

constexpr const char* kAsmHelp = R"(usage: ofs-cli asm FILE.asm [-o OUT.bin] [--listing]

Assemble a flight program. Every error and warning is printed as FILE:LINE:COL: error: ...
  -o OUT.bin   where to write the byte-code (default: FILE with .bin instead of .asm)
  --listing    print the listing (address, bytes, source) on standard output
Exit codes: 0 assembled, 1 assembly errors, 3 bad usage, 4 file error.
)";

constexpr const char* kDisasmHelp = R"(usage: ofs-cli disasm FILE.bin

Print byte-code as assembly text that assembles back to the same bytes.
Exit codes: 0 done, 3 bad usage, 4 file error.
)";

constexpr const char* kExecHelp =
    R"(usage: ofs-cli exec FILE.asm [--max-instructions N] [--dump ADDR:LEN] [--json FILE|-]

Run the flight computer alone, as fast as the host allows, with no rocket: telemetry reads zero
and every cmd is only logged. Prints the registers, flags, PC, instruction count, final state
(halted, budget, fault), the commands and the dumped memory.
  --max-instructions N   stop after N instructions (default 100000000; reaching N is 'budget')
  --dump ADDR:LEN        show LEN bytes from ADDR (decimal or 0x hex)
  --json FILE|-          write the result as JSON to FILE, or to standard output with -
FILE may also be byte-code (.bin) from 'ofs-cli asm'.
Exit codes: 0 done (halted or budget), 1 assembly errors, 2 VM fault, 3 bad usage, 4 file error.
)";

int usageError(const std::string& message, const char* help) {
    return cli::usageError("ofs-cli", message, help);
}

bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() &&
           s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Records every cmd; the bus is never full when there is no rocket.
class CommandLog : public vm::CommandSink {
public:
    struct Entry {
        std::uint32_t code;
        double value;
    };
    bool offer(std::uint32_t code, double value) override {
        entries.push_back({code, value});
        return true;
    }
    std::vector<Entry> entries;
};

json jsonNumber(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    return v;
}

std::string hexBytes(std::span<const std::uint8_t> bytes) {
    std::string out;
    char buf[4];
    for (std::size_t i = 0; i < bytes.size(); ++i) {
        std::snprintf(buf, sizeof buf, "%02x", bytes[i]);
        if (i) out += ' ';
        out += buf;
    }
    return out;
}

std::string printableText(std::span<const std::uint8_t> bytes) {
    std::string out;
    for (auto b : bytes)
        out += (b >= 0x20 && b < 0x7f) ? static_cast<char>(b) : '.';
    return out;
}

struct Dump {
    std::uint32_t address = 0;
    std::uint32_t length = 0;
};

std::optional<Dump> parseDump(const std::string& text) {
    const auto colon = text.find(':');
    if (colon == std::string::npos) return std::nullopt;
    auto address = parseUnsigned(text.substr(0, colon));
    auto length = parseUnsigned(text.substr(colon + 1));
    if (!address || !length || *address >= vm::kMemorySize || *address + *length > vm::kMemorySize)
        return std::nullopt;
    return Dump{static_cast<std::uint32_t>(*address), static_cast<std::uint32_t>(*length)};
}

std::string stateName(const vm::Machine& machine) {
    switch (machine.state()) {
    case vm::MachineState::Halted:
        return "halted";
    case vm::MachineState::Faulted:
        return "fault";
    case vm::MachineState::Ready:
        return "budget";
    }
    return "budget";
}

json execJson(const vm::Machine& machine, const vm::Program* program, const CommandLog& log,
              const std::optional<Dump>& dump) {
    const auto& regs = machine.registers();
    json out;
    out["r"] = json::array();
    for (auto v : regs.r)
        out["r"].push_back(v);
    out["f"] = json::array();
    for (auto v : regs.f)
        out["f"].push_back(jsonNumber(v));
    out["zf"] = regs.zf;
    out["cf"] = regs.cf;
    out["pc"] = regs.pc;
    out["instructions"] = machine.instructionCount();
    out["state"] = stateName(machine);
    if (machine.state() == vm::MachineState::Faulted) {
        const auto where = vm::locateFault(machine.fault(), program);
        out["fault"] = {{"kind", vm::faultKindName(machine.fault().kind)},
                        {"message", machine.fault().message()},
                        {"pc", machine.fault().pc},
                        {"line", where.line > 0 ? json(where.line) : json(nullptr)}};
    } else {
        out["fault"] = nullptr;
    }
    out["commands"] = json::array();
    for (const auto& c : log.entries)
        out["commands"].push_back({{"code", c.code}, {"value", jsonNumber(c.value)}});
    if (dump) {
        const auto bytes = machine.memory().subspan(dump->address, dump->length);
        out["memory"] = {
            {"addr", dump->address}, {"hex", hexBytes(bytes)}, {"text", printableText(bytes)}};
    }
    return out;
}

void printHuman(const vm::Machine& machine, const vm::Program* program, const CommandLog& log,
                const std::optional<Dump>& dump) {
    const auto& regs = machine.registers();
    std::ostringstream out;
    char buf[128];
    std::string where;
    if (program) where = program->sourceLineText(regs.pc);
    std::snprintf(buf, sizeof buf, "state: %s after %llu instructions, pc 0x%04X",
                  stateName(machine).c_str(),
                  static_cast<unsigned long long>(machine.instructionCount()), regs.pc);
    out << buf << (where.empty() ? "" : " (" + where + ")") << "\n";
    out << "flags: ZF=" << regs.zf << " CF=" << regs.cf << "\n";
    for (int i = 0; i < 16; ++i) {
        std::snprintf(buf, sizeof buf, "r%-2d = 0x%08X %11d%s", i, regs.r[i],
                      static_cast<std::int32_t>(regs.r[i]), i % 4 == 3 ? "\n" : "   ");
        out << buf;
    }
    for (int i = 0; i < 16; ++i) {
        std::snprintf(buf, sizeof buf, "f%-2d = %-22.17g%s", i, regs.f[i], i % 4 == 3 ? "\n" : " ");
        out << buf;
    }
    out << "commands: " << log.entries.size() << "\n";
    for (const auto& c : log.entries) {
        std::snprintf(buf, sizeof buf, "  cmd %u, %.17g\n", c.code, c.value);
        out << buf;
    }
    if (dump) {
        const auto bytes = machine.memory().subspan(dump->address, dump->length);
        out << "memory " << dump->address << ".." << dump->address + dump->length - 1 << ": "
            << hexBytes(bytes) << "  |" << printableText(bytes) << "|\n";
    }
    std::cout << out.str();
}

} // namespace

int asmCommand(const Args& args) {
    std::string input, output;
    bool wantListing = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (isHelp(a)) {
            std::cout << kAsmHelp;
            return kOk;
        } else if (a == "-o") {
            if (++i >= args.size()) return usageError("-o needs a file name", kAsmHelp);
            output = args[i];
        } else if (a == "--listing") {
            wantListing = true;
        } else if (!a.empty() && a[0] == '-') {
            return usageError("unknown option '" + a + "'", kAsmHelp);
        } else if (input.empty()) {
            input = a;
        } else {
            return usageError("more than one input file", kAsmHelp);
        }
    }
    if (input.empty()) return usageError("no input file", kAsmHelp);
    auto program = assembleFile(input);
    if (!program) return kFileError;
    if (!program->ok()) {
        std::cerr << input << ": " << program->errorCount() << " error(s); nothing written\n";
        return kAsmErrors;
    }
    if (wantListing) std::cout << vm::listing(*program);
    if (output.empty())
        output = (endsWith(input, ".asm") ? input.substr(0, input.size() - 4) : input) + ".bin";
    const std::string bytes(program->image.begin(), program->image.end());
    if (!writeFileAtomic(output, bytes)) return kFileError;
    if (!wantListing)
        std::cerr << input << ": " << program->image.size() << " bytes -> " << output << "\n";
    return kOk;
}

int disasmCommand(const Args& args) {
    std::string input;
    for (const auto& a : args) {
        if (isHelp(a)) {
            std::cout << kDisasmHelp;
            return kOk;
        }
        if (!a.empty() && a[0] == '-') return usageError("unknown option '" + a + "'", kDisasmHelp);
        if (!input.empty()) return usageError("more than one input file", kDisasmHelp);
        input = a;
    }
    if (input.empty()) return usageError("no input file", kDisasmHelp);
    auto bytes = readFile(input);
    if (!bytes) return kFileError;
    if (bytes->size() > vm::kMemorySize) {
        std::cerr << "ofs-cli: " << input << ": " << bytes->size()
                  << " bytes do not fit in the flight computer's 65536\n";
        return kFileError;
    }
    std::cout << vm::disassemble(std::vector<std::uint8_t>(bytes->begin(), bytes->end()));
    return kOk;
}

int execCommand(const Args& args) {
    std::string input, jsonPath;
    std::uint64_t maxInstructions = 100'000'000;
    std::optional<Dump> dump;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&]() -> const std::string* { return ++i < args.size() ? &args[i] : nullptr; };
        if (isHelp(a)) {
            std::cout << kExecHelp;
            return kOk;
        } else if (a == "--max-instructions") {
            const std::string* v = value();
            auto n = v ? parseUnsigned(*v) : std::nullopt;
            if (!n) return usageError("--max-instructions needs a whole number", kExecHelp);
            maxInstructions = *n;
        } else if (a == "--dump") {
            const std::string* v = value();
            if (dump) return usageError("--dump can be given once", kExecHelp);
            dump = v ? parseDump(*v) : std::nullopt;
            if (!dump)
                return usageError("--dump needs ADDR:LEN inside 0..65535, e.g. 256:12", kExecHelp);
        } else if (a == "--json") {
            const std::string* v = value();
            if (!v) return usageError("--json needs a file name or -", kExecHelp);
            jsonPath = *v;
        } else if (!a.empty() && a[0] == '-') {
            return usageError("unknown option '" + a + "'", kExecHelp);
        } else if (input.empty()) {
            input = a;
        } else {
            return usageError("more than one input file", kExecHelp);
        }
    }
    if (input.empty()) return usageError("no input file", kExecHelp);

    std::optional<vm::Program> program;
    std::vector<std::uint8_t> image;
    if (endsWith(input, ".bin")) {
        auto bytes = readFile(input);
        if (!bytes) return kFileError;
        image.assign(bytes->begin(), bytes->end());
    } else {
        program = assembleFile(input);
        if (!program) return kFileError;
        if (!program->ok()) return kAsmErrors;
        image = program->image;
    }

    vm::Machine machine;
    CommandLog log;
    machine.load(image);
    machine.run(maxInstructions, &log);

    const vm::Program* source = program ? &*program : nullptr;
    if (!jsonPath.empty()) {
        if (!writeOutput(jsonPath, execJson(machine, source, log, dump).dump(2) + "\n"))
            return kFileError;
    }
    if (jsonPath != "-") printHuman(machine, source, log, dump);
    if (machine.state() == vm::MachineState::Faulted) {
        std::cerr << vm::formatFault(input, machine.fault(), source) << "\n";
        return kVmFault;
    }
    return kOk;
}

} // namespace ofs::cli
