// SPDX-License-Identifier: GPL-3.0-or-later
// Watchpoints (engine/conditions/watchpoints.h): memory watchpoints with a value in its size's
// type, and flight watchpoints on a condition's rising edge, on an event and on a carried-out
// command, checked after every tick of a real flight.
#include "engine/conditions/watchpoints.h"
#include "engine/flight/headless_flight.h"
#include "engine_test_support.h"
#include "vm/memory_map.h"

#include <QTest>

using namespace ofs;
using test::assembleOrDie;
using test::preset;

namespace {

// Full thrust for 20 s, straight up, then the engine off: a coast to an apogee near 40 km.
const char* kHop = R"(
        set r2, CMD_THRUST
        fset f2, 0.5
        cmd r2, f2
        set r0, TM_TIMESTAMP
        fset f1, 20000.0
wait:   fld f0, r0
        fcmp f0, f1
        jc wait
        fset f2, 0.0
        cmd r2, f2
        halt
)";

struct Watched {
    std::size_t index = 0;
    std::uint64_t tick = 0;
    double altitude_km = 0;
};

// Flies `sim` tick by tick with `watches` until one fires (or `maxTicks` pass).
std::optional<Watched> flyUntilWatch(Simulation& sim, std::vector<FlightWatch> watches,
                                     std::uint64_t maxTicks = 40000) {
    FlightWatcher watcher;
    watcher.setWatches(std::move(watches), sim.machine());
    std::size_t events = sim.history().events().size(), commands = sim.bus().log().size();
    for (std::uint64_t i = 0; i < maxTicks && !sim.finished(); ++i) {
        sim.tick();
        const auto& e = sim.history().events();
        const auto& c = sim.bus().log();
        const TickFacts facts =
            tickFacts(std::span(e).subspan(events), std::span(c).subspan(commands));
        events = e.size();
        commands = c.size();
        if (const auto fired = watcher.check(sim.machine(), facts))
            return Watched{*fired, sim.tickCount(),
                           sim.machine().readDouble(
                               static_cast<std::uint32_t>(vm::TelemetryAddress::TM_ALTITUDE))};
    }
    return std::nullopt;
}

FlightWatch watch(const char* text) {
    ConditionError error;
    auto w = parseFlightWatch(text, &error);
    if (!w) qFatal("%s: %s", text, error.text().c_str());
    return *w;
}

} // namespace

class TestWatchpoints : public QObject {
    Q_OBJECT
private slots:
    void aMemoryWatchStopsOnAnyWriteIntoItsRange() {
        vm::Machine m;
        const MemoryWatch w{0x100, 4, std::nullopt};
        QVERIFY(w.stops(m, 0x100, 4));
        QVERIFY(w.stops(m, 0xFE, 4)); // overlaps the first two bytes
        QVERIFY(w.stops(m, 0x103, 1));
        QVERIFY(!w.stops(m, 0x104, 8)); // just past it
        QVERIFY(!w.stops(m, 0xF8, 8));  // just before it
    }

    void aValueWatchStopsOnlyWhenTheValueIsReachedInItsSizesType() {
        vm::Machine m;
        const std::uint8_t minusTwo[] = {0xFE, 0xFF, 0xFF, 0xFF};
        m.writeBytes(0x100, minusTwo);
        QVERIFY(MemoryWatch({0x100, 4, -2.0}).stops(m, 0x100, 4)); // int32, signed
        QVERIFY(!MemoryWatch({0x100, 4, 4294967294.0}).stops(m, 0x100, 4));
        QVERIFY(MemoryWatch({0x100, 1, 254.0}).stops(m, 0x100, 1)); // byte, unsigned
        QVERIFY(!MemoryWatch({0x100, 1, 3.0}).stops(m, 0x100, 1));
        const double d = 2.5;
        m.writeBytes(0x200, {reinterpret_cast<const std::uint8_t*>(&d), sizeof d});
        QVERIFY(MemoryWatch({0x200, 8, 2.5}).stops(m, 0x200, 8));  // double
        QVERIFY(!MemoryWatch({0x200, 8, 2.5}).stops(m, 0x300, 8)); // not written: no stop
    }

    void badMemoryWatchesAreRefusedWithAReason() {
        QVERIFY(validateMemoryWatch({0x100, 4, 1.0}).empty());
        QVERIFY(validateMemoryWatch({0x100, 3, std::nullopt}).empty());
        QVERIFY(!validateMemoryWatch({0x100, 3, 1.0}).empty());
        QVERIFY(!validateMemoryWatch({0x100, 0, std::nullopt}).empty());
        QVERIFY(!validateMemoryWatch({65535, 4, std::nullopt}).empty());
    }

    void memoryWatchTextReadsAddressSizeAndValue() {
        const auto plain = parseMemoryWatch("0x100");
        QVERIFY(plain);
        QCOMPARE(plain->address, 0x100u);
        QCOMPARE(plain->size, 4u); // a word unless told
        QVERIFY(!plain->value);
        const auto byte = parseMemoryWatch(" 256 , 1 == 42 ");
        QVERIFY(byte);
        QCOMPARE(byte->size, 1u);
        QCOMPARE(*byte->value, 42.0);
        QCOMPARE(*parseMemoryWatch("0x200, 8 == 2.5")->value, 2.5);
        QCOMPARE(*parseMemoryWatch("0x200 = -2")->value, -2.0);
        QCOMPARE(describeMemoryWatchValue(*parseMemoryWatch("0x200, 8 == 0.1")),
                 std::string("== 0.1 (double)"));
        QCOMPARE(describeMemoryWatchValue(*plain), std::string("any write"));
    }

    void watchesMayNameTheProgramsLabels() {
        const vm::Program program = vm::assemble("halt\nequ MY_CMD, 6\norg 0x300\ncount: dw 0\n");
        QVERIFY(program.ok());
        const auto w = parseMemoryWatch("count == 5", nullptr, &program);
        QVERIFY(w);
        QCOMPARE(w->address, 0x300u);
        QCOMPARE(*w->value, 5.0);
        QCOMPARE(parseFlightWatch("cmd MY_CMD", nullptr, &program)->command, 6u);
        QVERIFY(parseFlightWatch("[count] > 2", nullptr, &program));
        QVERIFY(!parseMemoryWatch("count"));
    }

    void badMemoryWatchTextSaysWhatIsWrong() {
        ConditionError e;
        QVERIFY(!parseMemoryWatch("counter", &e));
        QCOMPARE(e.column, 1);
        QVERIFY(!parseMemoryWatch("0x100, 3 == 1", &e));
        QVERIFY(e.message.find("1 (byte), 4 (int32) or 8 (double)") != std::string::npos);
        QVERIFY(!parseMemoryWatch("0x100 == lots", &e));
        QCOMPARE(e.column, 10);
        QVERIFY(!parseMemoryWatch("70000", &e));
    }

    void flightWatchTextNamesItsKind() {
        QCOMPARE(watch("altitude < 50").kind, FlightWatch::Kind::Condition);
        const FlightWatch apogee = watch("event apogee");
        QCOMPARE(apogee.kind, FlightWatch::Kind::Event);
        QCOMPARE(apogee.event, EventKind::Apogee);
        QCOMPARE(watch("EVENT Lift-Off").event, EventKind::LiftOff);
        QCOMPARE(watch("cmd 1").command, 1u);
        QCOMPARE(watch("cmd CMD_ROT_Y").command, 3u);
        QCOMPARE(watch("  cmd 0x2 ").text, std::string("cmd 0x2"));
    }

    void badFlightWatchesGiveAColumnAndAHint() {
        ConditionError e;
        QVERIFY(!parseFlightWatch("event apogy", &e));
        QCOMPARE(e.column, 7);
        QCOMPARE(e.hint, std::string("did you mean 'apogee'?"));
        QVERIFY(!parseFlightWatch("event nothing", &e));
        QVERIFY(e.hint.find("lift-off") != std::string::npos);
        QVERIFY(!parseFlightWatch("cmd thrust", &e));
        QCOMPARE(e.column, 5);
        QVERIFY(!parseFlightWatch("altitude <", &e));
        QCOMPARE(e.column, 11);
    }

    void aConditionWatchFiresWhenItBecomesTrue() {
        Simulation sim(preset("earth"), assembleOrDie(kHop));
        const auto hit = flyUntilWatch(sim, {watch("altitude > 10")});
        QVERIFY(hit);
        QVERIFY(hit->altitude_km > 10.0);
        // The tick before, it did not hold: the watch fired on the edge.
        QVERIFY(hit->altitude_km < 10.1);
    }

    void aConditionAlreadyTrueFiresOnlyAfterItWasFalse() {
        Simulation sim(preset("earth"), assembleOrDie(kHop));
        // On the pad the altitude is below 5 km already: it fires on the way down.
        const auto hit = flyUntilWatch(sim, {watch("altitude < 5")}, 250 * 400);
        QVERIFY(hit);
        QVERIFY(hit->tick > 250 * 100); // long after the apogee (about 100 s)
        QVERIFY(hit->altitude_km < 5.0 && hit->altitude_km > 4.5);
    }

    void anEventWatchFiresAtApogee() {
        Simulation sim(preset("earth"), assembleOrDie(kHop));
        const auto hit = flyUntilWatch(sim, {watch("altitude < 0"), watch("event apogee")});
        QVERIFY(hit);
        QCOMPARE(hit->index, std::size_t{1});
        QCOMPARE(sim.history().events().back().kind, EventKind::Apogee);
        QVERIFY(hit->altitude_km > 30.0);
    }

    void aHeadlessFlightEndsWhereAStopWhenWatchFires() {
        struct Told final : FlightObserver {
            std::string text;
            void stopped(const FlightWatch& w) override { text = w.text; }
        } told;
        Simulation sim(preset("earth"), assembleOrDie(kHop));
        FlightOptions options;
        options.stopWhen = {watch("altitude < 0"), watch("event apogee")};
        QCOMPARE(fly(sim, options, &told), Outcome::Watch);
        QCOMPARE(told.text, std::string("event apogee"));
        QCOMPARE(sim.history().events().back().kind, EventKind::Apogee);
        QCOMPARE(outcomeName(Outcome::Watch), std::string_view("watch"));
    }

    void aCommandWatchFiresWhenTheCommandIsCarriedOut() {
        Simulation sim(preset("earth"), assembleOrDie(kHop));
        const auto first = flyUntilWatch(sim, {watch("cmd 1")});
        QVERIFY(first);
        QCOMPARE(sim.bus().log().size(), std::size_t{1});
        QVERIFY(sim.time_s() < 0.1);
        // The next one is the cut-off at 20 s: a new watcher, same watch.
        const auto second = flyUntilWatch(sim, {watch("cmd CMD_THRUST")});
        QVERIFY(second);
        QCOMPARE(sim.bus().log().size(), std::size_t{2});
        QVERIFY(sim.time_s() > 20.0 && sim.time_s() < 20.1);
    }
};

QTEST_GUILESS_MAIN(TestWatchpoints)
#include "test_watchpoints.moc"
