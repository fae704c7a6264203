// SPDX-License-Identifier: GPL-3.0-or-later
// The bodies' data file (engine/io/bodies_file.h): the shipped one read whole, with the figures
// the sky depends on; a broken one refused with the field named.
#include "engine/io/bodies_file.h"

#include <QTest>

#include <string>

using namespace ofs;

namespace {

sky::BodyCatalogue shipped() {
    return loadBodies(std::filesystem::path(OFS_SOURCE_DIR) / "resources" / "sky" / "bodies.json");
}

bool refused(const std::string& text, const char* part) {
    try {
        (void)parseBodies(text, "b.json");
    } catch (const BodiesFileError& e) {
        if (std::string(e.what()).find(part) != std::string::npos) return true;
        qWarning("%s", e.what());
    }
    return false;
}

const char* kOne = R"({"format": "ofs-bodies", "version": 1, "source": "test", "bodies": [
  {"id": 3, "name": "Earth", "gm_km3ps2": 398600.435436, "mean_radius_km": 6371.0,
   "equatorial_radius_km": 6378.137, "rotation": {"pole_ra_deg": [0, 0], "pole_dec_deg": [90, 0],
   "prime_meridian_deg": [190.147, 360.9856235, 0]}}]})";

} // namespace

class TestBodiesFile : public QObject {
    Q_OBJECT
private slots:
    void theShippedFileHoldsTheElevenBodiesInIdOrder() {
        const sky::BodyCatalogue c = shipped();
        QCOMPARE(c.bodies.size(), std::size_t(11));
        const char* names[] = {"Sun",     "Mercury", "Venus",  "Earth",   "Moon", "Mars",
                               "Jupiter", "Saturn",  "Uranus", "Neptune", "Pluto"};
        for (int i = 0; i < 11; ++i) {
            QCOMPARE(c.bodies[i].id, i);
            QCOMPARE(QString::fromStdString(c.bodies[i].name), QString(names[i]));
        }
        QVERIFY(c.source.find("DE430/DE431") != std::string::npos);
        QVERIFY(c.source.find("WGCCRE 2015") != std::string::npos);
    }

    void theFiguresAreSiAsTheSourcesGiveThem() {
        const sky::BodyCatalogue c = shipped();
        QCOMPARE(c.find(sky::kSun)->gm_m3ps2, 132712440041.9394e9);
        QCOMPARE(c.find(sky::kEarth)->gm_m3ps2, 398600.435436e9);
        QCOMPARE(c.find(sky::kMoon)->gm_m3ps2, 4902.800066e9);
        QCOMPARE(c.find(sky::kEarth)->j2->j2, 1.08262668e-3);
        QCOMPARE(c.find(sky::kEarth)->j2->referenceRadius_m, 6378137.0);
        QCOMPARE(c.find(sky::kMoon)->meanRadius_m, 1737400.0);
        QCOMPARE(c.find(sky::kMoon)->rotation.angles.size(), std::size_t(13));
        // E1 = 125.045 − 0.0529921 d: the file's per-century rate, per day.
        QVERIFY(std::abs(c.find(sky::kMoon)->rotation.angles[0].rate_degPerDay - -0.0529921) <
                1e-12);
    }

    void aWellFormedFileReads() {
        QCOMPARE(parseBodies(kOne, "b.json").bodies.size(), std::size_t(1));
    }

    void aBrokenFileIsRefusedNamingTheField() {
        std::string text = kOne;
        QVERIFY(refused(std::string(text).replace(text.find("398600.435436"), 13, "-1"),
                        "b.json: bodies[0].gm_km3ps2: expected a number"));
        QVERIFY(refused(std::string(text).replace(text.find("\"name\""), 6, "\"nom\""),
                        "bodies[0].name: missing"));
        QVERIFY(refused(std::string(text).replace(text.find("[90, 0]"), 7, "[95, 0]"),
                        "bodies[0].rotation.pole_dec_deg[0]"));
        QVERIFY(refused(std::string(text).replace(text.find("ofs-bodies"), 10, "ofs-bodyes"),
                        "format: expected \"ofs-bodies\""));
        QVERIFY(refused("[1, 2]", "expected a JSON object"));
        QVERIFY(refused("{", "invalid JSON"));
        QVERIFY(refused(std::string(text).replace(text.find("\"prime_meridian_deg\""), 20,
                                                  "\"prime_meridian\""),
                        "rotation.prime_meridian_deg: missing"));
        std::string twice = text;
        const std::size_t start = twice.find("{\"id\"");
        const std::size_t end = twice.rfind("}]}");
        const std::string body = twice.substr(start, end + 1 - start);
        twice.insert(end + 1, ", " + body);
        QVERIFY(refused(twice, "a second body with id 3"));
        try {
            (void)loadBodies("/nonexistent/bodies.json");
            QFAIL("no error");
        } catch (const BodiesFileError& e) {
            QVERIFY(std::string(e.what()).find("/nonexistent/bodies.json") != std::string::npos);
        }
    }
};

QTEST_GUILESS_MAIN(TestBodiesFile)
#include "test_bodies_file.moc"
