#include "app/cli_common.h"

#include "app/cli.h"

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>

namespace ofs::cli {

std::optional<std::string> readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        std::cerr << "ofs-cli: cannot read " << path << ": " << std::strerror(errno) << "\n";
        return std::nullopt;
    }
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

bool writeFileAtomic(const std::string& path, const std::string& data) {
    const std::string temp = path + ".tmp-ofs";
    {
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        if (!out || !out.write(data.data(), static_cast<std::streamsize>(data.size())) ||
            !out.flush()) {
            std::cerr << "ofs-cli: cannot write " << path << ": " << std::strerror(errno) << "\n";
            std::remove(temp.c_str());
            return false;
        }
    }
    if (std::rename(temp.c_str(), path.c_str()) != 0) {
        std::cerr << "ofs-cli: cannot write " << path << ": " << std::strerror(errno) << "\n";
        std::remove(temp.c_str());
        return false;
    }
    return true;
}

bool writeOutput(const std::string& path, const std::string& data) {
    if (path == "-") {
        std::cout << data;
        std::cout.flush();
        return static_cast<bool>(std::cout);
    }
    return writeFileAtomic(path, data);
}

std::optional<std::uint64_t> parseUnsigned(const std::string& text) {
    std::uint64_t value = 0;
    const char* begin = text.data();
    const char* end = text.data() + text.size();
    int base = 10;
    if (text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X')) {
        begin += 2;
        base = 16;
    }
    auto [ptr, ec] = std::from_chars(begin, end, value, base);
    if (ec != std::errc() || ptr != end || begin == end) return std::nullopt;
    return value;
}

bool isHelp(const std::string& arg) {
    return arg == "--help" || arg == "-h";
}

int usageError(const std::string& prefix, const std::string& message, const char* help) {
    std::cerr << prefix << ": " << message << "\n\n" << help;
    return kUsage;
}

std::optional<vm::Program> assembleFile(const std::string& path) {
    auto source = readFile(path);
    if (!source) return std::nullopt;
    vm::Program program = vm::assemble(*source);
    for (const auto& d : program.diagnostics)
        std::cerr << vm::formatDiagnostic(path, d) << "\n";
    return program;
}

} // namespace ofs::cli
