// SPDX-License-Identifier: GPL-3.0-or-later
// The bounded readers every input goes through: whole files up to a size cap, JSON documents up
// to a nesting depth, and what a message may echo of either.
#include "engine/io/resources.h"

#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QTest>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sys/stat.h>

using namespace ofs;

namespace {

std::string readError(const std::filesystem::path& file, std::size_t maxBytes) {
    try {
        readFileText(file, maxBytes);
    } catch (const FileReadError& e) {
        return e.what();
    }
    return "no error";
}

std::string jsonError(const std::string& text, std::size_t maxDepth = 32) {
    try {
        parseJsonText(text, maxDepth);
    } catch (const JsonTextError& e) {
        return e.what();
    }
    return "no error";
}

} // namespace

class TestResources : public QObject {
    Q_OBJECT
private slots:
    void aFileIsReadWholeUpToItsCap() {
        QTemporaryDir dir;
        const std::filesystem::path file = dir.path().toStdString() + "/f.txt";
        const std::string text(200000, 'x'); // several chunks
        std::ofstream(file, std::ios::binary) << text;
        QCOMPARE(readFileText(file, text.size()), text);
        QCOMPARE(readError(file, text.size() - 1),
                 file.string() + " is larger than " + byteSizeText(text.size() - 1));
        std::ofstream(file, std::ios::binary | std::ios::trunc) << "";
        QCOMPARE(readFileText(file, 10), std::string());
    }

    void anEndlessStreamIsNoFile() {
        // /dev/zero was read up to the cap: a device is not a file a command reads whole.
        QCOMPARE(readError("/dev/zero", std::size_t{1} << 20),
                 std::string("cannot read /dev/zero: it is a device, not a regular file"));
    }

    // A FIFO with no writer blocked open() for ever (a FIFO in a class folder hung `grade`, as
    // a mission, scenario, recording or progress file did every command reading it).
    void aFifoIsRefusedWithoutWaiting() {
        QTemporaryDir dir;
        const std::string fifo = dir.path().toStdString() + "/pipe.json";
        QCOMPARE(::mkfifo(fifo.c_str(), 0600), 0);
        QElapsedTimer timer;
        timer.start();
        QCOMPARE(readError(fifo, 100),
                 "cannot read " + fifo + ": it is a FIFO (a named pipe), not a regular file");
        QVERIFY(timer.elapsed() < 5000);
    }

    void whatCannotBeReadSaysWhy() {
        QTemporaryDir dir;
        const std::string root = dir.path().toStdString();
        QCOMPARE(readError(root, 100), "cannot read " + root + ": it is a directory");
        QCOMPARE(readError(root + "/none", 100),
                 "cannot read " + root + "/none: No such file or directory");
    }

    void sizesAreSaidInTheirUnit() {
        QCOMPARE(byteSizeText(kMaxScenarioBytes), std::string("4 MiB"));
        QCOMPARE(byteSizeText(kMaxRecordingBytes), std::string("256 MiB"));
        QCOMPARE(byteSizeText(kMaxProgramBytes), std::string("16 MiB"));
        QCOMPARE(byteSizeText(512 * 1024), std::string("512 KiB"));
        QCOMPARE(byteSizeText(100), std::string("100 bytes"));
        QCOMPARE(byteSizeText(1), std::string("1 byte"));
    }

    void aDocumentReadsAsNlohmannReadsIt() {
        const std::string text =
            R"({"a": [1, -1, 1.5, "s", true, null, {"b": {}}], "a2": 2, "a2": 3, "c": []})";
        QVERIFY(parseJsonText(text, 32) == nlohmann::json::parse(text));
        QVERIFY(parseJsonText("7", 32) == nlohmann::json(7));
    }

    void theDepthIsBoundedExactly() {
        QCOMPARE(jsonError(std::string(32, '[') + std::string(32, ']')), std::string("no error"));
        QCOMPARE(jsonError(std::string(33, '[') + std::string(33, ']')),
                 std::string("nesting too deep at line 1, column 33: more than 32 levels of "
                             "arrays and objects"));
        // Brackets inside strings are not nesting, and lines count.
        const std::string text = "{\"s\": \"[[[{{{\",\n \"t\": [[[[";
        QCOMPARE(jsonError(text, 3),
                 std::string("nesting too deep at line 2, column 9: more than 3 levels of arrays "
                             "and objects"));
    }

    void syntaxErrorsSayWhereAndClipWhatTheyQuote() {
        QVERIFY(jsonError("{\n  \"a\": ,}").starts_with("parse error at line 2, column 8: "));
        const std::string e = jsonError("\"" + std::string(100000, 'a'));
        QVERIFY2(e.size() < 300 && e.find("…") != std::string::npos, e.c_str());
        QCOMPARE(jsonError(""), jsonError(""));
        QVERIFY(jsonError("").starts_with("parse error at line 1, column 1"));
    }

    void aNumberOutOfRangeIsNamedByItsField() {
        QCOMPARE(jsonError(R"({"a": {"b": [0, 1e400]}})"),
                 std::string("number out of range at line 1, column 17 (a.b[1]): 1e400 does not "
                             "fit a double"));
        QVERIFY(jsonError(R"([5, [7, {"k": [1e400]}]])").find("([1][1].k[0])") !=
                std::string::npos);
        QCOMPARE(jsonError("-1e999"),
                 std::string("number out of range at line 1, column 1: -1e999 does not fit a "
                             "double"));
    }

    void clippingKeepsWholeCharacters() {
        QCOMPARE(clipText("short"), std::string("short"));
        QCOMPARE(clipText(std::string(100, 'x')), std::string(80, 'x') + "…");
        std::string accents = "a";
        for (int i = 0; i < 50; ++i)
            accents += "é";
        const std::string clipped = clipText(accents);
        QCOMPARE(clipped, accents.substr(0, 79) + "…"); // not in the middle of an é
        QCOMPARE(jsonPreview(nlohmann::json::array({1, 2})), std::string("[1,2]"));
    }
};

QTEST_GUILESS_MAIN(TestResources)
#include "test_resources.moc"
