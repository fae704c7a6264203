// SPDX-License-Identifier: GPL-3.0-or-later
// The standard library in programs/lib/ run on the flight computer: every math.asm routine
// against the host's long double over more than 10,000 points (edge cases included), the
// calling convention (r8-r15 and f8-f15 preserved, the stack balanced), the costs, and
// vec3.asm against the same arithmetic done on the host.
#include "vm/assembler.h"
#include "vm/include_files.h"
#include "vm/machine.h"

#include <QTest>

#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace ofs::vm;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kRelTolerance = 1e-12;
constexpr double kAbsTolerance = 1e-15;

// One `NAME.t: call NAME` / `NAME.back: halt` pair a routine, then the library files
// included as a program includes them. A run starts at NAME.t and stops at the breakpoint on
// NAME.back: what it executed is the cost of the call, call and ret included.
class Bench {
public:
    Bench(const std::vector<std::string>& routines, const std::vector<std::string>& files) {
        std::string source;
        for (const auto& name : routines)
            source += "t." + name + ": call " + name + "\nt." + name + ".back: halt\n";
        for (const auto& file : files)
            source += "include \"" + file + "\"\n";
        const std::filesystem::path library =
            std::filesystem::path(OFS_SOURCE_DIR) / "programs/lib";
        program_ = assemble(source, fileOptions(library / "bench.asm", {library}));
        for (const auto& d : program_.diagnostics)
            if (d.severity == Diagnostic::Severity::Error)
                qWarning("%s", formatDiagnostic("library", d).c_str());
        if (!program_.ok()) qFatal("the library does not assemble");
        machine_.load(program_.image);
        for (const auto& name : routines)
            machine_.setBreakpoint(address("t." + name + ".back"));
        start_ = machine_.registers();
    }

    std::uint32_t address(const std::string& label) const {
        const auto it = program_.symbols.find(label);
        if (it == program_.symbols.end()) qFatal("no label %s", label.c_str());
        return static_cast<std::uint32_t>(it->second.value);
    }

    // Calls NAME with f0..f1 and r0..r2 as given; false when it does not come back cleanly.
    bool call(const std::string& name, double f0, double f1 = 0.0, std::uint32_t r0 = 0,
              std::uint32_t r1 = 0, std::uint32_t r2 = 0) {
        Registers regs = start_;
        regs.f[0] = f0;
        regs.f[1] = f1;
        regs.r[0] = r0;
        regs.r[1] = r1;
        regs.r[2] = r2;
        for (int i = 8; i < 16; ++i) {
            regs.r[static_cast<std::size_t>(i)] = 0xC0DE0000u + static_cast<std::uint32_t>(i);
            regs.f[static_cast<std::size_t>(i)] = 1000.0 + i;
        }
        regs.pc = address("t." + name);
        machine_.setRegisters(regs);
        const RunResult result = machine_.run(100'000);
        cost_ = result.executed;
        const Registers& after = machine_.registers();
        if (result.reason != StopReason::Breakpoint || after.pc != address("t." + name + ".back"))
            return false;
        for (int i = 8; i < 16; ++i)
            if (after.r[static_cast<std::size_t>(i)] != regs.r[static_cast<std::size_t>(i)] ||
                after.f[static_cast<std::size_t>(i)] != regs.f[static_cast<std::size_t>(i)])
                return false;
        return stackBalanced();
    }

    double f0() const { return machine_.registers().f[0]; }
    std::uint64_t cost() const { return cost_; }
    Machine& machine() { return machine_; }

private:
    // The stack pointer is back where it started.
    bool stackBalanced() const { return machine_.registers().sp == start_.sp; }

    Program program_;
    Machine machine_;
    Registers start_;
    std::uint64_t cost_ = 0;
};

// Max error of one function, and its cost, over all the points it is given.
struct Score {
    const char* name;
    double maxRel = 0.0;           // over references in the normal range
    double worstVsTolerance = 0.0; // |error| / max(1e-12 |ref|, 1e-15): at most 1 to pass
    double worstInput = 0.0;
    double worstInput2 = 0.0;
    std::uint64_t maxCost = 0;
    std::uint64_t totalCost = 0;
    int points = 0;
    int failures = 0;
    std::string firstFailure;

    void add(double got, long double ref, std::uint64_t cost, double x, double y = 0.0) {
        ++points;
        maxCost = std::max(maxCost, cost);
        totalCost += cost;
        if (!agrees(got, ref, x, y)) {
            ++failures;
            if (firstFailure.empty()) {
                char text[200];
                std::snprintf(text, sizeof text, "%s(%.17g, %.17g) = %.17g, expected %.21Lg", name,
                              x, y, got, ref);
                firstFailure = text;
            }
        }
    }

    bool agrees(double got, long double ref, double x, double y) {
        if (std::isnan(static_cast<double>(ref))) return std::isnan(got);
        if (std::isnan(got)) return false;
        const double refD = static_cast<double>(ref);
        if (std::isinf(refD) || refD == 0.0)
            if (got == refD) return std::signbit(got) == std::signbit(refD);
        const long double error = std::fabs(static_cast<long double>(got) - ref);
        const long double scale =
            std::max<long double>(kRelTolerance * std::fabs(ref), kAbsTolerance);
        const double vsTolerance = static_cast<double>(error / scale);
        if (vsTolerance > worstVsTolerance) {
            worstVsTolerance = vsTolerance;
            worstInput = x;
            worstInput2 = y;
        }
        if (std::fabs(refD) >= std::numeric_limits<double>::min() && std::isfinite(refD))
            maxRel = std::max(maxRel, static_cast<double>(error / std::fabs(ref)));
        return vsTolerance <= 1.0;
    }

    void report() const {
        qInfo("%-6s %6d points  max rel err %.3g  worst/tolerance %.3g at (%.17g, %.17g)  "
              "cost max %llu, mean %.1f",
              name, points, maxRel, worstVsTolerance, worstInput, worstInput2,
              static_cast<unsigned long long>(maxCost),
              points ? static_cast<double>(totalCost) / points : 0.0);
    }
};

std::mt19937_64& rng() {
    static std::mt19937_64 generator(20261218);
    return generator;
}

double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng());
}

// A magnitude spread evenly over the decades from lo to hi, with a random sign when asked.
double logUniform(double lo, double hi, bool sign = false) {
    const double value = std::exp(uniform(std::log(lo), std::log(hi)));
    return sign && (rng()() & 1) ? -value : value;
}

// Any double of the given sign from its bit pattern (subnormals and huge ones included).
double anyPositive() {
    std::uint64_t bits = rng()() & 0x7FFFFFFFFFFFFFFFull;
    if ((bits >> 52) == 0x7FF) bits &= 0x7FEFFFFFFFFFFFFFull;
    double value;
    std::memcpy(&value, &bits, sizeof value);
    return value;
}

// Appends `count` values of `next()`.
template <typename Next>
void draw(std::vector<double>& xs, int count, Next next) {
    for (int i = 0; i < count; ++i)
        xs.push_back(next());
}

const std::vector<std::string> kMathRoutines{"sqrt", "sin", "cos", "tan", "atan", "atan2", "asin",
                                             "acos", "exp", "ln",  "pow", "abs",  "min",   "max"};

Bench& mathBench() {
    static Bench bench(kMathRoutines, {"math.asm"});
    return bench;
}

Score scoreUnary(const char* name, const std::vector<double>& inputs,
                 const std::function<long double(long double)>& reference) {
    Score score{name};
    Bench& bench = mathBench();
    for (double x : inputs) {
        if (!bench.call(name, x)) {
            QTest::qFail(qPrintable(QString("%1(%2) did not return cleanly").arg(name).arg(x)),
                         __FILE__, __LINE__);
            return score;
        }
        score.add(bench.f0(), reference(x), bench.cost(), x);
    }
    score.report();
    return score;
}

void expectPass(const Score& score) {
    QVERIFY2(score.points >= 10'000, score.name);
    QVERIFY2(score.failures == 0, score.firstFailure.c_str());
}

std::vector<double> trigInputs() {
    std::vector<double> xs{0.0,
                           -0.0,
                           1e-300,
                           -1e-300,
                           5e-324,
                           1e-9,
                           0.5,
                           0.7853981633974483,
                           1.5707963267948966,
                           3.141592653589793,
                           6.283185307179586,
                           100.0,
                           1e5,
                           1.6e6,
                           -1.6e6,
                           kInf,
                           -kInf,
                           kNan,
                           2e6,
                           1e300};
    draw(xs, 4000, [] { return uniform(-10.0, 10.0); });
    draw(xs, 4000, [] { return logUniform(1e-10, 1.6e6, true); });
    // The nearest doubles to multiples of pi/2, where the reduction cancels most digits.
    for (int i = 0; i < 2000; ++i) {
        const long double k = std::floor(logUniform(1.0, 1e6));
        const double x = static_cast<double>(k * 1.57079632679489661923132169163975144L);
        xs.push_back(x);
        xs.push_back(std::nextafter(x, kInf));
    }
    return xs;
}

// The reference for inputs outside the documented range: NaN, as the library promises.
long double inRange(double x, long double value) {
    return std::fabs(x) <= 1647099.3291652855 ? value : static_cast<long double>(kNan);
}

const std::vector<std::string> kVecRoutines{
    "vec3_dot", "vec3_cross", "vec3_norm", "vec3_normalize", "vec3_scale", "vec3_add", "vec3_sub"};

Bench& vecBench() {
    static Bench bench(kVecRoutines, {"vec3.asm"});
    return bench;
}

using Vec = std::array<double, 3>;
constexpr std::uint32_t kA = 0x9000, kB = 0x9100, kDst = 0x9200;

void put(Bench& bench, std::uint32_t address, const Vec& v) {
    std::uint8_t raw[24];
    std::memcpy(raw, v.data(), sizeof raw);
    bench.machine().writeBytes(address, raw);
}

Vec get(Bench& bench, std::uint32_t address) {
    return {bench.machine().readDouble(address), bench.machine().readDouble(address + 8),
            bench.machine().readDouble(address + 16)};
}

Vec randomVec() {
    return {uniform(-1e4, 1e4), uniform(-1e4, 1e4), uniform(-1e4, 1e4)};
}

const std::vector<std::string> kGuideRoutines{
    "guide_up",    "guide_set_plane", "guide_ahead",       "guide_pitch",
    "guide_point", "guide_throttle",  "guide.ascent_cycle"};

Bench& guideBench() {
    static Bench bench(kGuideRoutines, {"guidance.asm"});
    return bench;
}

// The telemetry of a rocket at `pos` (km), its thrust axis along `dir`.
void fly(Bench& bench, const Vec& pos, const Vec& dir) {
    Machine& m = bench.machine();
    m.writeTelemetryDouble(65464, pos[0]);
    m.writeTelemetryDouble(65472, pos[1]);
    m.writeTelemetryDouble(65480, pos[2]);
    m.writeTelemetryDouble(65344, dir[0]);
    m.writeTelemetryDouble(65336, dir[1]);
    m.writeTelemetryDouble(65328, dir[2]);
}

} // namespace

class TestLibrary : public QObject {
    Q_OBJECT

private slots:
    void sqrtIsCorrectlyRounded() {
        std::vector<double> xs{0.0,
                               -0.0,
                               kInf,
                               -kInf,
                               kNan,
                               -1.0,
                               5e-324,
                               2.2250738585072014e-308,
                               1.7976931348623157e308,
                               1.0,
                               2.0,
                               4.0,
                               0x1.fffffffffffffp1};
        draw(xs, 12'000, [] { return anyPositive(); });
        draw(xs, 3000, [] { return uniform(1.0, 4.0); });
        Bench& bench = mathBench();
        Score score{"sqrt"};
        int wrongBits = 0;
        for (double x : xs) {
            QVERIFY(bench.call("sqrt", x));
            const double expected = std::sqrt(x);
            const double got = bench.f0();
            const bool same = std::memcmp(&got, &expected, sizeof got) == 0 ||
                              (std::isnan(got) && std::isnan(expected));
            if (!same && wrongBits++ < 5)
                qWarning("sqrt(%.17g) = %.17g, IEEE gives %.17g", x, got, expected);
            score.add(got, std::sqrt(static_cast<long double>(x)), bench.cost(), x);
        }
        score.report();
        qInfo("sqrt: %d of %zu results differ from IEEE sqrt in any bit", wrongBits, xs.size());
        QCOMPARE(wrongBits, 0);
        expectPass(score);
    }

    void sinCosTan() {
        const auto xs = trigInputs();
        expectPass(scoreUnary(
            "sin", xs, [](long double x) { return inRange(static_cast<double>(x), std::sin(x)); }));
        expectPass(scoreUnary(
            "cos", xs, [](long double x) { return inRange(static_cast<double>(x), std::cos(x)); }));
        expectPass(scoreUnary(
            "tan", xs, [](long double x) { return inRange(static_cast<double>(x), std::tan(x)); }));
    }

    void atanOverAllDoubles() {
        std::vector<double> xs{0.0,    -0.0,   kInf,   -kInf, kNan, 5e-324, 1e-300, 0.4375,
                               0.6875, 1.1875, 2.4375, 1.0,   -1.0, 0x1p66, 1e300};
        draw(xs, 5000, [] { return uniform(-5.0, 5.0); });
        draw(xs, 5000, [] { return logUniform(1e-300, 1e300, true); });
        expectPass(scoreUnary("atan", xs, [](long double x) { return std::atan(x); }));
    }

    void atan2AllQuadrantsAndSpecialValues() {
        std::vector<std::pair<double, double>> points;
        const double specials[] = {0.0, -0.0, 1.0, -1.0, kInf, -kInf, kNan, 1e-310, -3e300};
        for (double y : specials)
            for (double x : specials)
                points.emplace_back(y, x);
        for (int i = 0; i < 6000; ++i)
            points.emplace_back(uniform(-10.0, 10.0), uniform(-10.0, 10.0));
        for (int i = 0; i < 5000; ++i)
            points.emplace_back(logUniform(1e-150, 1e150, true), logUniform(1e-150, 1e150, true));
        Bench& bench = mathBench();
        Score score{"atan2"};
        for (const auto& [y, x] : points) {
            QVERIFY(bench.call("atan2", y, x));
            score.add(bench.f0(),
                      std::atan2(static_cast<long double>(y), static_cast<long double>(x)),
                      bench.cost(), y, x);
        }
        score.report();
        expectPass(score);
    }

    void asinAcos() {
        std::vector<double> xs{0.0,    -0.0, 1.0,  -1.0,         0.5, -0.5,
                               1e-300, kNan, kInf, 1.0000000001, -2.0};
        draw(xs, 7000, [] { return uniform(-1.0, 1.0); });
        for (int i = 0; i < 3000; ++i) {
            const double d = logUniform(1e-16, 0.5);
            xs.push_back(1.0 - d);
            xs.push_back(d - 1.0);
        }
        expectPass(scoreUnary("asin", xs, [](long double x) { return std::asin(x); }));
        expectPass(scoreUnary("acos", xs, [](long double x) { return std::acos(x); }));
    }

    void expOverItsRange() {
        std::vector<double> xs{0.0,    -0.0,   1.0,    -1.0,   kInf,   -kInf,  kNan,
                               709.78, 709.79, -745.1, -745.2, 1e-300, -1e-20, 0.34657359027997264,
                               88.0,   -708.0};
        draw(xs, 8000, [] { return uniform(-745.0, 709.7); });
        draw(xs, 3000, [] { return logUniform(1e-20, 1.0, true); });
        expectPass(scoreUnary("exp", xs, [](long double x) { return std::exp(x); }));
    }

    void lnOverAllDoubles() {
        std::vector<double> xs{0.0,
                               -0.0,
                               1.0,
                               -1.0,
                               kInf,
                               -kInf,
                               kNan,
                               5e-324,
                               2.0,
                               0.5,
                               1.7976931348623157e308,
                               1.4142135623730951,
                               0.7071067811865476};
        draw(xs, 6000, [] { return anyPositive(); });
        draw(xs, 4000, [] { return 1.0 + logUniform(1e-15, 0.5, true); });
        expectPass(scoreUnary("ln", xs, [](long double x) { return std::log(x); }));
    }

    void powGeneralAndSpecial() {
        std::vector<std::pair<double, double>> points;
        const double specials[] = {0.0,  -0.0, 1.0,   -1.0, 2.0,    -2.0,  0.5,    -0.5,        3.0,
                                   -3.0, kInf, -kInf, kNan, 1e-310, 1e300, 0x1p53, 0x1p52 + 1.0};
        for (double x : specials)
            for (double y : specials)
                points.emplace_back(x, y);
        while (points.size() < 10'000) {
            const double x = logUniform(1e-10, 1e10);
            const double y = uniform(-40.0, 40.0);
            if (std::fabs(y * std::log(x)) <= 700.0) points.emplace_back(x, y);
        }
        for (int i = 0; i < 2000; ++i) {
            const double x = -logUniform(1e-3, 1e3);
            const double y = std::round(uniform(-30.0, 30.0));
            points.emplace_back(x, y);
        }
        for (int i = 0; i < 500; ++i)
            points.emplace_back(-logUniform(1e-3, 1e3), uniform(-5.0, 5.0)); // NaN
        Bench& bench = mathBench();
        Score score{"pow"};
        for (const auto& [x, y] : points) {
            QVERIFY(bench.call("pow", x, y));
            // Where C's pow defines the value exactly (zeros, infinities, NaN, 1), compare with
            // it; elsewhere with the long double result.
            const double exact = std::pow(x, y);
            const long double ref =
                std::isfinite(exact) && exact != 0.0 && exact != 1.0
                    ? std::pow(static_cast<long double>(x), static_cast<long double>(y))
                    : static_cast<long double>(exact);
            score.add(bench.f0(), ref, bench.cost(), x, y);
        }
        score.report();
        expectPass(score);
    }

    void absMinMax() {
        Bench& bench = mathBench();
        QVERIFY(bench.call("abs", -2.5));
        QCOMPARE(bench.f0(), 2.5);
        QVERIFY(bench.call("abs", 3.0));
        QCOMPARE(bench.f0(), 3.0);
        QVERIFY(bench.call("min", 2.0, -1.0));
        QCOMPARE(bench.f0(), -1.0);
        QVERIFY(bench.call("max", 2.0, -1.0));
        QCOMPARE(bench.f0(), 2.0);
    }

    // The same operations in the same order as the host: the results agree bit for bit.
    void vec3MatchesTheHostsArithmetic() {
        Bench& bench = vecBench();
        std::uint64_t maxCost[7] = {};
        for (int i = 0; i < 2000; ++i) {
            const Vec a = randomVec(), b = randomVec();
            const double s = uniform(-10.0, 10.0);
            put(bench, kA, a);
            put(bench, kB, b);
            QVERIFY(bench.call("vec3_dot", 0.0, 0.0, kA, kB));
            QCOMPARE(bench.f0(), (a[0] * b[0] + a[1] * b[1]) + a[2] * b[2]);
            maxCost[0] = std::max(maxCost[0], bench.cost());
            QVERIFY(bench.call("vec3_cross", 0.0, 0.0, kDst, kA, kB));
            QCOMPARE(get(bench, kDst), (Vec{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                                            a[0] * b[1] - a[1] * b[0]}));
            maxCost[1] = std::max(maxCost[1], bench.cost());
            const double norm = std::sqrt((a[0] * a[0] + a[1] * a[1]) + a[2] * a[2]);
            QVERIFY(bench.call("vec3_norm", 0.0, 0.0, kA));
            QCOMPARE(bench.f0(), norm);
            maxCost[2] = std::max(maxCost[2], bench.cost());
            QVERIFY(bench.call("vec3_normalize", 0.0, 0.0, kDst, kA));
            QCOMPARE(bench.f0(), norm);
            QCOMPARE(get(bench, kDst), (Vec{a[0] / norm, a[1] / norm, a[2] / norm}));
            maxCost[3] = std::max(maxCost[3], bench.cost());
            QVERIFY(bench.call("vec3_scale", s, 0.0, kDst, kA));
            QCOMPARE(get(bench, kDst), (Vec{a[0] * s, a[1] * s, a[2] * s}));
            maxCost[4] = std::max(maxCost[4], bench.cost());
            QVERIFY(bench.call("vec3_add", 0.0, 0.0, kDst, kA, kB));
            QCOMPARE(get(bench, kDst), (Vec{a[0] + b[0], a[1] + b[1], a[2] + b[2]}));
            maxCost[5] = std::max(maxCost[5], bench.cost());
            QVERIFY(bench.call("vec3_sub", 0.0, 0.0, kDst, kA, kB));
            QCOMPARE(get(bench, kDst), (Vec{a[0] - b[0], a[1] - b[1], a[2] - b[2]}));
            maxCost[6] = std::max(maxCost[6], bench.cost());
        }
        for (std::size_t i = 0; i < kVecRoutines.size(); ++i)
            qInfo("%-15s cost at most %llu", kVecRoutines[i].c_str(),
                  static_cast<unsigned long long>(maxCost[i]));
    }

    void vec3DestinationMayBeAnOperand() {
        Bench& bench = vecBench();
        put(bench, kA, {1.0, 2.0, 3.0});
        put(bench, kB, {4.0, 5.0, 6.0});
        QVERIFY(bench.call("vec3_cross", 0.0, 0.0, kA, kA, kB));
        QCOMPARE(get(bench, kA),
                 (Vec{2.0 * 6.0 - 3.0 * 5.0, 3.0 * 4.0 - 1.0 * 6.0, 1.0 * 5.0 - 2.0 * 4.0}));
        put(bench, kA, {1.0, 2.0, 3.0});
        QVERIFY(bench.call("vec3_add", 0.0, 0.0, kB, kA, kB));
        QCOMPARE(get(bench, kB), (Vec{5.0, 7.0, 9.0}));
        QVERIFY(bench.call("vec3_normalize", 0.0, 0.0, kA, kA));
        QCOMPARE(bench.machine().readDouble(kA + 16), 3.0 / std::sqrt(14.0));
    }

    void vec3NormalizeKeepsTheZeroVector() {
        Bench& bench = vecBench();
        put(bench, kA, {0.0, 0.0, 0.0});
        put(bench, kDst, {7.0, 7.0, 7.0});
        QVERIFY(bench.call("vec3_normalize", 1.0, 0.0, kDst, kA));
        QCOMPARE(bench.f0(), 0.0);
        QCOMPARE(get(bench, kDst), (Vec{0.0, 0.0, 0.0}));
    }

    // On the pad at 30° N: up, the plane's normal (north), ahead (east), a pitch of 30° east.
    void guidanceVectorsOnThePad() {
        Bench& bench = guideBench();
        const double lat = 30.0 * M_PI / 180.0;
        const Vec up{std::cos(lat), std::sin(lat), 0.0};
        fly(bench, {6371.0 * up[0], 6371.0 * up[1], 0.0}, up);
        auto near = [](const Vec& a, const Vec& b) {
            return std::fabs(a[0] - b[0]) + std::fabs(a[1] - b[1]) + std::fabs(a[2] - b[2]) < 1e-14;
        };
        QVERIFY(bench.call("guide_up", 0.0, 0.0, kDst));
        qInfo("guide_up        cost %llu", static_cast<unsigned long long>(bench.cost()));
        QVERIFY(near(get(bench, kDst), up));
        QVERIFY(bench.call("guide_set_plane", 0.0));
        qInfo("guide_set_plane cost %llu", static_cast<unsigned long long>(bench.cost()));
        QVERIFY(bench.call("guide_ahead", 0.0, 0.0, kDst));
        qInfo("guide_ahead     cost %llu", static_cast<unsigned long long>(bench.cost()));
        // North x up at 30° N, with +Y through the pole: east is -Z here.
        QVERIFY(near(get(bench, kDst), {0.0, 0.0, -1.0}));
        QVERIFY(bench.call("guide_pitch", M_PI / 6, 0.0, kDst));
        qInfo("guide_pitch     cost %llu", static_cast<unsigned long long>(bench.cost()));
        const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
        QVERIFY(near(get(bench, kDst), {c * up[0], c * up[1], -s}));
        // Pointing along the axis already: nothing to turn (and no command is offered).
        put(bench, kA, up);
        QVERIFY(bench.call("guide_point", 0.0, 0.0, kA, 2));
        qInfo("guide_point     cost %llu", static_cast<unsigned long long>(bench.cost()));
        QVERIFY(bench.call("guide_throttle", 39.2266));
        qInfo("guide_throttle  cost %llu", static_cast<unsigned long long>(bench.cost()));
        // One cycle of the gravity turn, 40 km up (its pow is the dear one below 80 km).
        bench.machine().writeTelemetryDouble(65440, 40.0);
        QVERIFY(bench.call("guide.ascent_cycle", 0.0));
        qInfo("a cycle of guide_ascent at 40 km: cost %llu",
              static_cast<unsigned long long>(bench.cost()));
    }
};

QTEST_GUILESS_MAIN(TestLibrary)
#include "test_library.moc"
