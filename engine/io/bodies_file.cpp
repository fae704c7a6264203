// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/io/bodies_file.h"

#include "engine/io/resources.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

namespace ofs {

namespace {

using json = nlohmann::json;

constexpr double kMetresPerKm = 1000.0;
constexpr double kDaysPerCentury = 36525.0;

class Reader {
public:
    explicit Reader(std::string source) : source_(std::move(source)) {}

    [[noreturn]] void fail(const std::string& field, const std::string& message) const {
        throw BodiesFileError(source_ + ": " + (field.empty() ? "" : field + ": ") + message);
    }

    const json& member(const json& object, const std::string& where, const char* key) const {
        const auto it = object.find(key);
        if (it == object.end()) fail(where + key, "missing");
        return *it;
    }

    double number(const json& value, const std::string& field, double low, double high) const {
        if (!value.is_number() || !std::isfinite(value.get<double>()) ||
            value.get<double>() < low || value.get<double>() > high)
            fail(field, "expected a number from " + std::to_string(low) + " to " +
                            std::to_string(high) + ", got " + jsonPreview(value));
        return value.get<double>();
    }

    double number(const json& object, const std::string& where, const char* key, double low,
                  double high) const {
        return number(member(object, where, key), where + key, low, high);
    }

    // An array of `low`…`high` numbers, each within the range.
    std::vector<double> numbers(const json& value, const std::string& field, std::size_t low,
                                std::size_t high, double min, double max) const {
        if (!value.is_array() || value.size() < low || value.size() > high)
            fail(field, "expected an array of " + std::to_string(low) + " to " +
                            std::to_string(high) + " numbers, got " + jsonPreview(value));
        std::vector<double> out;
        for (std::size_t i = 0; i < value.size(); ++i)
            out.push_back(number(value[i], field + "[" + std::to_string(i) + "]", min, max));
        return out;
    }

    sky::RotationElements rotation(const json& r, const std::string& p) const {
        if (!r.is_object()) fail(p.substr(0, p.size() - 1), "expected an object");
        sky::RotationElements e;
        const auto ra = numbers(member(r, p, "pole_ra_deg"), p + "pole_ra_deg", 2, 2, -360, 360);
        const auto dec = numbers(member(r, p, "pole_dec_deg"), p + "pole_dec_deg", 2, 2, -90, 90);
        const auto w = numbers(member(r, p, "prime_meridian_deg"), p + "prime_meridian_deg", 3, 3,
                               -1.0e4, 1.0e4);
        e.poleRa0_deg = ra[0];
        e.poleRaRate_degPerCentury = ra[1];
        e.poleDec0_deg = dec[0];
        e.poleDecRate_degPerCentury = dec[1];
        e.meridian0_deg = w[0];
        e.meridianRate_degPerDay = w[1];
        e.meridianAcceleration_degPerDay2 = w[2];
        if (const auto it = r.find("angles_deg"); it != r.end()) {
            if (!it->is_array() || it->size() > kMaxRotationTerms)
                fail(p + "angles_deg", "expected an array of at most " +
                                           std::to_string(kMaxRotationTerms) + " [θ0, θ̇] pairs");
            for (std::size_t k = 0; k < it->size(); ++k) {
                const auto pair = numbers((*it)[k], p + "angles_deg[" + std::to_string(k) + "]", 2,
                                          2, -1.0e7, 1.0e7);
                e.angles.push_back({pair[0], pair[1] / kDaysPerCentury});
            }
        }
        const auto terms = [&](const char* key, std::vector<double>& out) {
            const auto it = r.find(key);
            if (it == r.end()) return;
            out = numbers(*it, p + key, e.angles.size(), e.angles.size(), -360, 360);
        };
        terms("ra_sin_deg", e.raSin_deg);
        terms("dec_cos_deg", e.decCos_deg);
        terms("w_sin_deg", e.meridianSin_deg);
        for (const auto& [key, value] : r.items())
            if (key != "pole_ra_deg" && key != "pole_dec_deg" && key != "prime_meridian_deg" &&
                key != "angles_deg" && key != "ra_sin_deg" && key != "dec_cos_deg" &&
                key != "w_sin_deg")
                fail(p + key, "unknown field");
        return e;
    }

    sky::BodySpec body(const json& b, const std::string& p) const {
        if (!b.is_object()) fail(p.substr(0, p.size() - 1), "expected a body object");
        sky::BodySpec s;
        s.id = static_cast<int>(number(b, p, "id", 0, 1000));
        if (number(b, p, "id", 0, 1000) != s.id) fail(p + "id", "expected a whole number");
        const json& name = member(b, p, "name");
        if (!name.is_string() || name.get<std::string>().empty() ||
            name.get<std::string>().size() > 40)
            fail(p + "name", "expected a name of 1 to 40 characters");
        s.name = name.get<std::string>();
        s.gm_m3ps2 = number(b, p, "gm_km3ps2", 1.0e-6, 1.0e12) * 1.0e9;
        s.meanRadius_m = number(b, p, "mean_radius_km", 1.0e-3, 1.0e7) * kMetresPerKm;
        s.equatorialRadius_m = number(b, p, "equatorial_radius_km", 1.0e-3, 1.0e7) * kMetresPerKm;
        if (const auto it = b.find("j2"); it != b.end()) {
            const std::string q = p + "j2.";
            if (!it->is_object()) fail(p + "j2", "expected an object {value, reference_radius_km}");
            sky::ZonalJ2 j2;
            j2.j2 = number(*it, q, "value", -1.0, 1.0);
            j2.referenceRadius_m =
                number(*it, q, "reference_radius_km", 1.0e-3, 1.0e7) * kMetresPerKm;
            s.j2 = j2;
        }
        s.rotation = rotation(member(b, p, "rotation"), p + "rotation.");
        return s;
    }

    sky::BodyCatalogue catalogue(const json& doc) const {
        if (!doc.is_object()) fail("", "expected a JSON object at the top level");
        const json& format = member(doc, "", "format");
        if (format != "ofs-bodies") fail("format", "expected \"ofs-bodies\"");
        if (member(doc, "", "version") != 1) fail("version", "expected 1");
        sky::BodyCatalogue c;
        const json& source = member(doc, "", "source");
        if (!source.is_string())
            fail("source", "expected a text naming where the figures come from");
        c.source = source.get<std::string>();
        const json& bodies = member(doc, "", "bodies");
        if (!bodies.is_array() || bodies.empty() || bodies.size() > kMaxBodies)
            fail("bodies", "expected an array of 1 to " + std::to_string(kMaxBodies) + " bodies");
        for (std::size_t i = 0; i < bodies.size(); ++i) {
            sky::BodySpec b = body(bodies[i], "bodies[" + std::to_string(i) + "].");
            if (c.find(b.id))
                fail("bodies[" + std::to_string(i) + "].id",
                     "a second body with id " + std::to_string(b.id));
            c.bodies.push_back(std::move(b));
        }
        return c;
    }

private:
    std::string source_;
};

} // namespace

std::filesystem::path bodiesFile() {
    return resourcesDir() / "sky" / "bodies.json";
}

sky::BodyCatalogue parseBodies(std::string_view text, std::string_view sourceName) {
    const std::string source(sourceName);
    json doc;
    try {
        doc = parseJsonText(text, 8);
    } catch (const JsonTextError& e) {
        throw BodiesFileError(source + ": invalid JSON: " + e.what());
    }
    try {
        return Reader(source).catalogue(doc);
    } catch (const json::exception& e) {
        throw BodiesFileError(source + ": " + clipText(e.what(), 200));
    }
}

sky::BodyCatalogue loadBodies(const std::filesystem::path& file) {
    std::string text;
    try {
        text = readFileText(file, kMaxBodiesFileBytes);
    } catch (const FileReadError& e) {
        throw BodiesFileError(e.what());
    }
    return parseBodies(text, file.string());
}

} // namespace ofs
