// SPDX-License-Identifier: GPL-3.0-or-later
// Every program the project ships (programs/, its library programs/lib/ and the missions'
// starters) assembles or compiles without an error or a warning: a student who opens one sees
// "Problems (0 errors, 0 warnings)". A library file opened on its own is no exception: its
// routines are there to be called, so an unused one is not warned about (but it still is in a
// program of one's own).
#include "pl0/compiler.h"
#include "vm/include_files.h"

#include <QtTest>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

using namespace ofs;
namespace fs = std::filesystem;

namespace {

fs::path sourceDir() {
    return fs::path(OFS_SOURCE_DIR);
}

std::string readText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::vector<fs::path> shippedPrograms() {
    std::vector<fs::path> files;
    for (const char* folder : {"programs", "programs/lib", "resources/missions"})
        for (const fs::directory_entry& e : fs::directory_iterator(sourceDir() / folder))
            if (e.is_regular_file() &&
                (e.path().extension() == ".asm" || e.path().extension() == ".pl0"))
                files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}

} // namespace

class TestShippedPrograms : public QObject {
    Q_OBJECT

private slots:
    void everyShippedProgramHasNoWarnings() {
        const std::vector<fs::path> files = shippedPrograms();
        QVERIFY2(files.size() >= 29,
                 qPrintable(QString::number(files.size()))); // 15 + 3 + 11 as shipped
        for (const fs::path& path : files) {
            const vm::Program program = pl0::assembleProgram(
                readText(path), vm::fileOptions(path, {sourceDir() / "programs/lib"}));
            std::string problems;
            for (const vm::Diagnostic& d : program.diagnostics)
                problems += vm::formatDiagnostic(path.string(), d) + "\n";
            QVERIFY2(program.diagnostics.empty(), problems.c_str());
            QVERIFY2(!program.image.empty(), path.string().c_str());
        }
    }

    void aLibraryFileIsOneOnlyInALibraryFolder() {
        const fs::path lib = sourceDir() / "programs/lib";
        QVERIFY(vm::inLibraryDir(lib / "vec3.asm", {lib}));
        QVERIFY(vm::fileOptions(lib / "vec3.asm", {lib}).library);
        QVERIFY(!vm::inLibraryDir(sourceDir() / "programs/leo.asm", {lib}));
        QVERIFY(!vm::fileOptions(sourceDir() / "programs/leo.asm", {lib}).library);
        // The same text as a program of one's own: its unused routines are warned about.
        const fs::path vec3 = lib / "vec3.asm";
        vm::AssembleOptions own = vm::fileOptions(vec3, {lib});
        own.library = false;
        const vm::Program program = vm::assemble(readText(vec3), own);
        int unused = 0;
        for (const vm::Diagnostic& d : program.diagnostics)
            if (d.message.find("is never used") != std::string::npos) ++unused;
        QCOMPARE(unused, 5);
    }
};

QTEST_GUILESS_MAIN(TestShippedPrograms)
#include "test_shipped_programs.moc"
