// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/sky/solar_system.h"

#include "engine/sky/rotation.h"
#include "engine/sky/swiss_ephemeris.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <string>

namespace ofs::sky {

std::vector<int> solarSystemIds() {
    std::vector<int> ids;
    for (int id = 0; id < kSolarSystemBodies; ++id)
        ids.push_back(id);
    return ids;
}

EphemerisSetup solarSystemSetup(const BodyCatalogue& catalogue, Tdb epoch, std::span<const int> ids,
                                const std::filesystem::path& dataDir) {
    EphemerisSetup setup;
    setup.epoch = epoch;
    for (const int id : ids) {
        const BodySpec* body = catalogue.find(id);
        if (!body)
            throw EphemerisError("no body with id " + std::to_string(id) + " in the catalogue");
        setup.bodies.push_back(*body);
    }
    setup.initial =
        swissEphemerisStates(ids, epoch, dataDir.empty() ? swissEphemerisDir() : dataDir);
    // The Earth's oblateness on the Moon, about the Earth's pole at the epoch (it turns 0.006°
    // a year): five times closer to the DE's Moon after 30 days (docs/design.md, 7.9).
    const auto at = [&](int id) {
        return static_cast<std::size_t>(std::find(ids.begin(), ids.end(), id) - ids.begin());
    };
    const std::size_t earth = at(kEarth);
    const std::size_t moon = at(kMoon);
    if (earth < ids.size() && moon < ids.size() && setup.bodies[earth].j2) {
        ZonalCoupling c;
        c.body = earth;
        c.on = moon;
        c.j2 = setup.bodies[earth].j2->j2;
        c.radius_m = setup.bodies[earth].j2->referenceRadius_m;
        c.pole = poleIcrf(orientationAt(setup.bodies[earth].rotation, epoch));
        setup.j2.push_back(c);
    }
    return setup;
}

const BodySpec* findBody(const BodyCatalogue& catalogue, std::string_view nameOrId) {
    int id = -1;
    const auto [end, ec] = std::from_chars(nameOrId.data(), nameOrId.data() + nameOrId.size(), id);
    if (ec == std::errc{} && end == nameOrId.data() + nameOrId.size()) return catalogue.find(id);
    const auto lower = [](std::string_view s) {
        std::string out(s);
        std::transform(out.begin(), out.end(), out.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        return out;
    };
    const std::string wanted = lower(nameOrId);
    for (const BodySpec& body : catalogue.bodies)
        if (lower(body.name) == wanted) return &body;
    return nullptr;
}

} // namespace ofs::sky
