// ofs-cli: the headless front door: assemble, disassemble, execute, fly.
#include "app/cli.h"

#include <cstring>
#include <iostream>

namespace {

constexpr const char* kUsageText = R"(usage: ofs-cli COMMAND [ARGS...]

Commands:
  asm FILE.asm [-o OUT.bin] [--listing]   assemble a flight program
  disasm FILE.bin                          print byte-code as assembly
  exec FILE.asm [options]                  run the flight computer alone, no rocket
  run FILE.asm [options]                   fly the program headless in a scenario

Run 'ofs-cli COMMAND --help' for a command's options.
Exit codes: 0 done, 1 assembly errors, 2 VM fault, 3 bad usage, 4 file error, 5 bad scenario.
)";

} // namespace

int main(int argc, char** argv) {
    using namespace ofs::cli;
    if (argc < 2) {
        std::cerr << kUsageText;
        return kUsage;
    }
    const std::string command = argv[1];
    const Args args(argv + 2, argv + argc);
    if (command == "--help" || command == "-h" || command == "help") {
        std::cout << kUsageText;
        return kOk;
    }
    if (command == "asm") return asmCommand(args);
    if (command == "disasm") return disasmCommand(args);
    if (command == "exec") return execCommand(args);
#ifdef OFS_HAVE_ENGINE
    if (command == "run") return runCommand(args);
#endif
    std::cerr << "ofs-cli: unknown command '" << command << "'\n" << kUsageText;
    return kUsage;
}
