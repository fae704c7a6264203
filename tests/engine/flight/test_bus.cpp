// SPDX-License-Identifier: GPL-3.0-or-later
// ODDMA (docs/design.md, "The ODDMA bus"): the telemetry block in its units, the 64-command
// queue with back-pressure, and the commands log in the original design's wording.
#include "engine/flight/bus.h"
#include "vm/assembler.h"
#include "vm/memory_map.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

using namespace ofs;
using vm::TelemetryAddress;

namespace {

double telemetry(const vm::Machine& m, TelemetryAddress a) {
    return m.readDouble(static_cast<std::uint32_t>(a));
}

Readout sampleReadout() {
    Readout r;
    r.time_s = 121.168;
    r.position_m = {1000.0, -2000.0, 3000.0};
    r.velocity_mps = {10.0, 20.0, -30.0};
    r.thrustAxis = {0.0, 0.6, 0.8};
    r.commandedRotation_deg = {10.0, -5.0, 2.5};
    r.altitude_m = 123456.0;
    r.speed_mps = 7600.0;
    r.verticalSpeed_mps = -12.0;
    r.mass_kg = 4321.0;
    r.propellant_kg = 3321.0;
    r.thrust_N = 0.25e6;
    r.apoapsisAltitude_m = 250e3;
    r.periapsisAltitude_m = 180e3;
    r.eccentricity = 0.005;
    r.inclination_rad = 0.5;
    r.semiMajorAxis_m = 6586e3;
    r.period_s = 5321.0;
    r.dynamicPressure_Pa = 35000.0;
    r.mach = 3.5;
    r.nonGravitationalAccel_mps2 = 39.2;
    r.latitude_deg = 28.5;
    r.longitude_deg = -80.5;
    r.downrange_m = 512000.0;
    return r;
}

void fill(Bus& bus, int n) {
    for (int i = 0; i < n; ++i)
        QVERIFY(bus.offer(1, i));
}

} // namespace

class TestBus : public QObject {
    Q_OBJECT
private slots:
    void telemetryIsWrittenAtTheOriginalAddressesInTheirUnits() {
        vm::Machine m;
        Bus::writeTelemetry(m, sampleReadout());
        QCOMPARE(telemetry(m, TelemetryAddress::TM_TIMESTAMP), 121168.0); // ms
        QCOMPARE(telemetry(m, TelemetryAddress::TM_ALTITUDE), 123.456);   // km
        QCOMPARE(telemetry(m, TelemetryAddress::TM_THRUST), 0.25);        // MN
        QCOMPARE(telemetry(m, TelemetryAddress::TM_MASS), 4.321);         // t
        QCOMPARE(telemetry(m, TelemetryAddress::TM_POS_X), 1.0);          // km
        QCOMPARE(telemetry(m, TelemetryAddress::TM_POS_Y), -2.0);
        QCOMPARE(telemetry(m, TelemetryAddress::TM_POS_Z), 3.0);
        QCOMPARE(telemetry(m, TelemetryAddress::TM_VEL_X), 0.01); // km/s
        QCOMPARE(telemetry(m, TelemetryAddress::TM_VEL_Y), 0.02);
        QCOMPARE(telemetry(m, TelemetryAddress::TM_VEL_Z), -0.03);
        QCOMPARE(telemetry(m, TelemetryAddress::TM_ROT_X), 10.0); // degrees
        QCOMPARE(telemetry(m, TelemetryAddress::TM_ROT_Y), -5.0);
        QCOMPARE(telemetry(m, TelemetryAddress::TM_ROT_Z), 2.5);
    }

    void theExtensionsAreWrittenBelowTheOriginalBlock() {
        vm::Machine m;
        Bus::writeTelemetry(m, sampleReadout());
        QCOMPARE(telemetry(m, TelemetryAddress::TM_SPEED), 7.6);
        QCOMPARE(telemetry(m, TelemetryAddress::TM_VSPEED), -0.012);
        QCOMPARE(telemetry(m, TelemetryAddress::TM_APOGEE), 250.0);
        QCOMPARE(telemetry(m, TelemetryAddress::TM_PERIGEE), 180.0);
        QCOMPARE(telemetry(m, TelemetryAddress::TM_ECC), 0.005);
        QVERIFY(std::abs(telemetry(m, TelemetryAddress::TM_INCL) - 28.64788975654116) < 1e-12);
        QCOMPARE(telemetry(m, TelemetryAddress::TM_SMA), 6586.0);
        QCOMPARE(telemetry(m, TelemetryAddress::TM_PERIOD), 5321.0);
        QCOMPARE(telemetry(m, TelemetryAddress::TM_PROPELLANT), 3.321);
        QCOMPARE(telemetry(m, TelemetryAddress::TM_QBAR), 35.0); // kPa
        QCOMPARE(telemetry(m, TelemetryAddress::TM_DIR_X), 0.0);
        QCOMPARE(telemetry(m, TelemetryAddress::TM_DIR_Y), 0.6);
        QCOMPARE(telemetry(m, TelemetryAddress::TM_DIR_Z), 0.8);
        QCOMPARE(telemetry(m, TelemetryAddress::TM_MACH), 3.5);
        QCOMPARE(telemetry(m, TelemetryAddress::TM_ACCEL), 39.2); // m/s²
        QCOMPARE(telemetry(m, TelemetryAddress::TM_LAT), 28.5);   // degrees
        QCOMPARE(telemetry(m, TelemetryAddress::TM_LON), -80.5);
        QCOMPARE(telemetry(m, TelemetryAddress::TM_DOWNRANGE), 512.0); // km
    }

    void anUnboundOrbitReadsApogeeOneBillionKilometres() {
        vm::Machine m;
        Readout r = sampleReadout();
        r.apoapsisAltitude_m = std::numeric_limits<double>::infinity();
        Bus::writeTelemetry(m, r);
        QCOMPARE(telemetry(m, TelemetryAddress::TM_APOGEE), 1e9);
    }

    // The bus writes only the table's words: every other byte of the block (64,512-65,535)
    // reads zero, and so does a TelemetryBlock's.
    void theReservedBlockStaysZero() {
        vm::Machine m;
        Bus::writeTelemetry(m, sampleReadout());
        const TelemetryBlock block = Bus::telemetryBlock(sampleReadout());
        QCOMPARE(TelemetryBlock::kSlots, std::size_t{128});
        for (std::uint32_t a = vm::kTelemetryBase; a < vm::kTelemetryEnd; ++a)
            if (!vm::telemetryAt(a)) QCOMPARE(m.memory()[a], std::uint8_t{0});
        for (std::uint32_t a = vm::kTelemetryBase; a < vm::kTelemetryEnd; a += 8)
            if (!vm::telemetryAt(a)) QCOMPARE(block.read(a), 0.0);
        // The words at 65,232-65,247 (reserved until the real sky's words took them) are
        // TM_TARGET and TM_BODY now.
        QCOMPARE(telemetry(m, TelemetryAddress::TM_TARGET), -1.0);
        QCOMPARE(telemetry(m, TelemetryAddress::TM_BODY), 3.0);
    }

    // A machine of the legacy map (recordings before the block grew): the same words as its
    // builds had, and not a byte below its block, where the program's memory lies. The words
    // added since inside its block (TM_TARGET, TM_BODY at 65,232-65,247) read zero there, as
    // they did.
    void aLegacyMachineGetsTheSameWordsAndNothingBelowItsBlock() {
        vm::Machine now, legacy;
        legacy.setTelemetryBase(vm::kLegacyTelemetryBase);
        Bus::writeTelemetry(now, sampleReadout());
        Bus::writeTelemetry(legacy, sampleReadout());
        QVERIFY(std::equal(now.memory().begin() + 65248, now.memory().end(),
                           legacy.memory().begin() + 65248));
        for (std::uint32_t a = vm::kLegacyTelemetryBase; a < 65248; ++a)
            QCOMPARE(legacy.memory()[a], std::uint8_t{0});
        for (std::uint32_t a = 0; a < vm::kLegacyTelemetryBase; ++a)
            QCOMPARE(legacy.memory()[a], std::uint8_t{0});
    }

    void theQueueHoldsSixtyFourCommands() {
        Bus bus;
        fill(bus, 64);
        QCOMPARE(bus.queued(), std::size_t{64});
        QVERIFY(!bus.offer(1, 99.0)); // full: the VM must stall
        QCOMPARE(bus.queued(), std::size_t{64});
    }

    void commandsComeOutInOrderAndMakeRoom() {
        Bus bus;
        fill(bus, 64);
        QCOMPARE(bus.take()->value, 0.0);
        QVERIFY(bus.offer(1, 64.0));
        for (int i = 1; i <= 64; ++i)
            QCOMPARE(bus.take()->value, double(i));
        QVERIFY(!bus.take().has_value());
    }

    void aThrustCommandIsLoggedInTheOriginalWording() {
        Bus bus;
        RocketState rocket;
        rocket.propellant_kg = 100.0;
        bus.deliver({1, 0.001}, 121.167, rocket, 0.5e6, true);
        QCOMPARE(QString::fromStdString(bus.log().back().text),
                 QString("121.167s: change of the thrust magnitude: 0.001000 MN"));
        QCOMPARE(rocket.thrust_N, 1000.0);
    }

    void thrustAboveTheMaximumIsClampedAndSaysSo() {
        Bus bus;
        RocketState rocket;
        bus.deliver({1, 0.7}, 2.0, rocket, 0.5e6, true);
        QCOMPARE(rocket.thrust_N, 0.5e6);
        QCOMPARE(
            QString::fromStdString(bus.log().back().text),
            QString("2.000s: change of the thrust magnitude: 0.700000 MN (clamped to 0.500000 MN, "
                    "the rocket's maximum)"));
        QCOMPARE(bus.log().back().clampedTo_MN, std::optional<double>(0.5));
    }

    // The line the issue reported: 30 MN asked of a 0.5 MN engine says what was flown.
    void thirtyMegaNewtonsOfAHalfMegaNewtonEngineSaysItWasClamped() {
        Bus bus;
        RocketState rocket;
        QVERIFY(bus.offerFrom(0x42, 1, 30.0));
        bus.deliver(*bus.take(), 12.345, rocket, 0.5e6, true);
        QCOMPARE(rocket.thrust_N, 0.5e6);
        QCOMPARE(QString::fromStdString(bus.log().back().text),
                 QString("12.345s: change of the thrust magnitude: 30.000000 MN (clamped to "
                         "0.500000 MN, the rocket's maximum)"));
        // The cmd that asked travels with the command into its log entry.
        QCOMPARE(bus.log().back().pc, 0x42u);
        QCOMPARE(bus.log().back().clampedTo_MN, std::optional<double>(0.5));
    }

    // The machine offers each command with its cmd's address; the bus logs it with it.
    void theMachinesCommandsKeepTheAddressOfTheirCmd() {
        const vm::Program p = vm::assemble("set r1, 1\nfset f0, 30\ncmd r1, f0\ncmd r1, f0\nhalt");
        QVERIFY(p.ok());
        vm::Machine m;
        m.load(p.image);
        Bus bus;
        QCOMPARE(m.run(100, &bus).reason, vm::StopReason::Halted);
        RocketState rocket;
        for (int i = 0; i < 2; ++i)
            bus.deliver(*bus.take(), 0.004 * i, rocket, 0.5e6, true);
        QCOMPARE(bus.log()[0].pc, 16u); // set is 6 bytes, fset 10, cmd 3
        QCOMPARE(bus.log()[1].pc, 19u);
        // Put back by time travel, a queue comes from no known instruction.
        bus.restoreQueue({Command{1, 0.1}});
        bus.deliver(*bus.take(), 1.0, rocket, 0.5e6, true);
        QCOMPARE(bus.log().back().pc, kNoCommandPc);
    }

    // Within the limits the line is the original design's, and nothing is marked clamped; a
    // host's command (manual flight) comes from no instruction.
    void anUnclampedThrustKeepsTheOriginalWording() {
        Bus bus;
        RocketState rocket;
        QVERIFY(bus.offer(1, 0.5));
        bus.deliver(*bus.take(), 1.0, rocket, 0.5e6, true);
        QCOMPARE(QString::fromStdString(bus.log().back().text),
                 QString("1.000s: change of the thrust magnitude: 0.500000 MN"));
        QVERIFY(!bus.log().back().clampedTo_MN);
        QCOMPARE(bus.log().back().pc, kNoCommandPc);
    }

    void negativeThrustIsClampedToZero() {
        Bus bus;
        RocketState rocket;
        rocket.thrust_N = 1e5;
        bus.deliver({1, -1.0}, 0.0, rocket, 0.5e6, true);
        QCOMPARE(rocket.thrust_N, 0.0);
        QVERIFY(bus.log().back().text.find("(clamped to 0.000000 MN, no thrust below zero)") !=
                std::string::npos);
        QCOMPARE(bus.log().back().clampedTo_MN, std::optional<double>(0.0));
    }

    void aThrustThatIsNotANumberIsRejected() {
        Bus bus;
        RocketState rocket;
        rocket.thrust_N = 1e5;
        bus.deliver({1, std::nan("")}, 0.0, rocket, 0.5e6, true);
        QCOMPARE(rocket.thrust_N, 1e5);
        QVERIFY(bus.log().back().text.find("rejected") != std::string::npos);
    }

    // Not a row of digits cut at the buffer's end: 1e308 MN reads as such.
    void aHugeThrustIsLoggedWithItsExponent() {
        Bus bus;
        RocketState rocket;
        rocket.propellant_kg = 100.0;
        bus.deliver({1, 1e308}, 2.0, rocket, 1e12, true);
        QCOMPARE(QString::fromStdString(bus.log().back().text),
                 QString("2.000s: change of the thrust magnitude: 1e+308 MN (clamped to "
                         "1000000.000000 MN, the rocket's maximum)"));
        bus.deliver({1, -1e300}, 3.0, rocket, 1e12, true);
        QCOMPARE(QString::fromStdString(bus.log().back().text),
                 QString("3.000s: change of the thrust magnitude: -1e+300 MN (clamped to 0.000000 "
                         "MN, no thrust below zero)"));
    }

    void thrustWithAnEmptyTankIsRejected() {
        Bus bus;
        RocketState rocket;
        bus.deliver({1, 0.3}, 5.0, rocket, 0.5e6, false);
        QCOMPARE(rocket.thrust_N, 0.0);
        QCOMPARE(QString::fromStdString(bus.log().back().text),
                 QString("5.000s: change of the thrust magnitude: 0.300000 MN (rejected: no "
                         "propellant left)"));
    }

    void aRotationTurnsTheThrustAxisAndAddsUp() {
        Bus bus;
        RocketState rocket; // axis +Y
        bus.deliver({2, 45.0}, 0.0, rocket, 0.5e6, true);
        bus.deliver({2, 45.0}, 0.004, rocket, 0.5e6, true);
        QVERIFY(glm::length(rocket.thrustAxis() - glm::dvec3(0, 0, 1)) < 1e-12);
        QCOMPARE(rocket.commandedRotation_deg.x, 90.0);
        QCOMPARE(QString::fromStdString(bus.log().front().text),
                 QString("0.000s: rotation of the thrust vector about the X axis: 45.000000 deg"));
    }

    void gyroscopeCommandsAreTheSameRotations() {
        Bus bus;
        RocketState a, b;
        bus.deliver({4, 30.0}, 0.0, a, 0.5e6, true);
        bus.deliver({7, 30.0}, 0.0, b, 0.5e6, true);
        QCOMPARE(a.thrustAxis().x, b.thrustAxis().x);
        QCOMPARE(a.thrustAxis().y, b.thrustAxis().y);
        QCOMPARE(b.commandedRotation_deg.z, 30.0);
        QCOMPARE(QString::fromStdString(bus.log().back().text),
                 QString("0.000s: gyroscope rotation about the Z axis: 30.000000 deg"));
    }

    void rotationsWorkWhateverTheThrust() {
        Bus bus;
        RocketState rocket;
        rocket.thrust_N = 0.0;
        bus.deliver({3, 90.0}, 0.0, rocket, 0.5e6, false);
        QCOMPARE(rocket.commandedRotation_deg.y, 90.0);
    }

    void theLogKeepsTheFirstEntriesAndTimeTravelKeepsTheTotal() {
        Bus full;
        RocketState rocket;
        const std::size_t n = Bus::kMaxLoggedCommands + 10;
        for (std::size_t i = 0; i < n; ++i)
            full.deliver(Command{2, static_cast<double>(i)}, 0.004 * i, rocket, 1e6, true);
        QCOMPARE(full.loggedTotal(), n);
        QCOMPARE(full.log().size(), Bus::kMaxLoggedCommands);
        QCOMPARE(full.logDropped(), std::size_t{10});
        QCOMPARE(full.lastDelivered()->value, static_cast<double>(n - 1));

        Bus bus = full;
        bus.restoreLog(nullptr, 7); // cut: entries and total
        QCOMPARE(bus.log().size(), std::size_t{7});
        QCOMPARE(bus.loggedTotal(), std::size_t{7});
        QCOMPARE(bus.lastDelivered()->value, 6.0);
        bus.restoreLog(&full, n - 3); // extended from the source, up to the cap
        QCOMPARE(bus.log().size(), Bus::kMaxLoggedCommands);
        QCOMPARE(bus.log().back().value, full.log().back().value);
        QCOMPARE(bus.loggedTotal(), n - 3);
        QVERIFY(bus.lastDelivered() == nullptr); // dropped, and the source is elsewhere
        bus.restoreLog(&full, n);
        QCOMPARE(bus.lastDelivered()->value, static_cast<double>(n - 1));
        bus.restoreLog(nullptr, 0);
        QVERIFY(bus.log().empty() && bus.loggedTotal() == 0 && bus.lastDelivered() == nullptr);
    }

    void anUnknownCommandIsLoggedAndIgnored() {
        Bus bus;
        RocketState rocket;
        bus.deliver({9, 1.0}, 3.5, rocket, 0.5e6, true);
        QCOMPARE(QString::fromStdString(bus.log().back().text),
                 QString("3.500s: unknown command 9"));
        QCOMPARE(rocket.thrust_N, 0.0);
    }
};

QTEST_GUILESS_MAIN(TestBus)
#include "test_bus.moc"
