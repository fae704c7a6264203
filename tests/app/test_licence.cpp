// SPDX-License-Identifier: GPL-3.0-or-later
// OFS is GPL-3.0-or-later (LICENSE; resources/CREDITS.md says why): the licence's text is in
// the repository, and every source file says so in its first line, as scripts/spdx.sh writes
// it: `// SPDX-License-Identifier: GPL-3.0-or-later` in the C++ of vm/ pl0/ engine/ ide/ app/
// tests/ bench/ fuzz/, `# …` in every CMakeLists.txt and after the shebang of every script.
// A file that fails here gets its line from `scripts/spdx.sh`.
#include <QStringList>
#include <QTest>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path kRoot{OFS_SOURCE_DIR};
const std::string kId = "SPDX-License-Identifier: GPL-3.0-or-later";

// The first `count` lines of a file.
std::vector<std::string> firstLines(const fs::path& file, int count) {
    std::ifstream in(file, std::ios::binary);
    std::vector<std::string> lines;
    std::string line;
    while (static_cast<int>(lines.size()) < count && std::getline(in, line))
        lines.push_back(line);
    return lines;
}

bool startsWith(const std::string& text, const std::string& prefix) {
    return text.compare(0, prefix.size(), prefix) == 0;
}

std::string rel(const fs::path& path) {
    return path.lexically_relative(kRoot).generic_string();
}

// Every regular file under `dir`, sorted; build folders never lie inside the ones walked.
std::vector<fs::path> filesUnder(const fs::path& dir) {
    std::vector<fs::path> files;
    if (!fs::exists(dir)) return files;
    for (const auto& entry : fs::recursive_directory_iterator(dir))
        if (entry.is_regular_file()) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

QString report(const QStringList& problems) {
    return QStringLiteral("%1 file(s) lack their SPDX line (run scripts/spdx.sh):\n%2")
        .arg(problems.size())
        .arg(problems.join(QStringLiteral("\n")));
}

} // namespace

class TestLicence : public QObject {
    Q_OBJECT

private slots:
    void theLicenceIsTheGplVersion3() {
        const std::vector<std::string> head = firstLines(kRoot / "LICENSE", 2);
        QCOMPARE(head.size(), std::size_t{2});
        QVERIFY(head[0].find("GNU GENERAL PUBLIC LICENSE") != std::string::npos);
        QVERIFY(head[1].find("Version 3, 29 June 2007") != std::string::npos);
        QVERIFY(fs::file_size(kRoot / "LICENSE") > 30000); // the full text, not a pointer to it
    }

    void everyCppSourceStartsWithItsSpdxLine() {
        QStringList problems;
        int checked = 0;
        for (const char* folder : {"vm", "pl0", "engine", "ide", "app", "tests", "bench", "fuzz"})
            for (const fs::path& file : filesUnder(kRoot / folder)) {
                if (file.extension() != ".h" && file.extension() != ".cpp") continue;
                ++checked;
                const std::vector<std::string> head = firstLines(file, 1);
                if (head.empty() || head[0] != "// " + kId)
                    problems << QString::fromStdString(rel(file));
            }
        QVERIFY(checked > 200);
        QVERIFY2(problems.isEmpty(), qPrintable(report(problems)));
    }

    void everyCMakeFileAndScriptCarriesItsSpdxLine() {
        QStringList problems;
        std::vector<fs::path> cmake{kRoot / "CMakeLists.txt"};
        std::vector<fs::path> scripts;
        for (const char* folder : {"vm", "pl0", "engine", "ide", "app", "tests", "bench", "fuzz",
                                   "scripts", ".ci", "resources", "programs", "docs"})
            for (const fs::path& file : filesUnder(kRoot / folder)) {
                if (file.filename() == "CMakeLists.txt" || file.extension() == ".cmake") {
                    cmake.push_back(file);
                    continue;
                }
                if (file.extension() == ".h" || file.extension() == ".cpp") continue;
                const std::vector<std::string> head = firstLines(file, 2);
                if (!head.empty() && startsWith(head[0], "#!")) scripts.push_back(file);
            }
        for (const fs::path& file : cmake) {
            const std::vector<std::string> head = firstLines(file, 1);
            if (head.empty() || head[0] != "# " + kId)
                problems << QString::fromStdString(rel(file));
        }
        for (const fs::path& file : scripts) {
            const std::vector<std::string> head = firstLines(file, 2);
            if (head.size() < 2 || head[1] != "# " + kId)
                problems << QString::fromStdString(rel(file));
        }
        QVERIFY(cmake.size() > 10);
        QVERIFY(scripts.size() > 5);
        QVERIFY2(problems.isEmpty(), qPrintable(report(problems)));
    }
};

QTEST_GUILESS_MAIN(TestLicence)
#include "test_licence.moc"
