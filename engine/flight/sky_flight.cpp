// SPDX-License-Identifier: GPL-3.0-or-later
// A flight among the real sky's bodies (Scenario::bodies; docs/design.md, "The real sky"): its
// sky set up and kept integrated ahead of the flight, the reference body followed from sphere of
// influence to sphere of influence (the state re-expressed exactly, an event logged), CMD_TARGET,
// and the sky's part of the readout (the target, the Sun, the shadow).
#include "engine/flight/simulation.h"

#include "engine/physics/place_text.h"
#include "engine/sky/body.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <glm/geometric.hpp>
#include <stdexcept>
#include <string>

namespace ofs {

namespace {

// How far ahead the sky is integrated when a flight starts: its time limit, but no more than
// 30 days at first (12.7 KB and some 4 ms a day); a flight that outlives it doubles it.
constexpr double kFirstSkyCover_s = 30.0 * 86400.0;

bool sameName(const std::string& a, const std::string& b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](char x, char y) {
        return std::tolower(static_cast<unsigned char>(x)) ==
               std::tolower(static_cast<unsigned char>(y));
    });
}

// "the Moon", "the Earth", "Mars": as a sentence names a body.
std::string bodyName(const sky::BodySpec& body) {
    const bool article = body.id == sky::kSun || body.id == sky::kEarth || body.id == sky::kMoon;
    return (article ? "the " : "") + body.name;
}

std::string possessive(const sky::BodySpec& body) {
    return bodyName(body) + "'s";
}

} // namespace

std::size_t Simulation::skyStartBody() const {
    const sky::FlightSky& sky = *loop_.sky->sky;
    for (std::size_t i = 0; i < sky.bodyCount(); ++i)
        if (sameName(sky.body(i).name, scenario_.planet.name)) return i;
    throw std::invalid_argument("scenario '" + scenario_.name + "': its planet '" +
                                scenario_.planet.name + "' is not one of the sky's bodies");
}

void Simulation::startSky() {
    if (!scenario_.skySetup)
        throw std::invalid_argument("scenario '" + scenario_.name +
                                    "': the sky's bodies were not set up (a scenario with bodies "
                                    "is read through engine/io/scenario_file.h)");
    SkyState state;
    state.sky = sky::FlightSky::build(*scenario_.skySetup,
                                      std::min(std::max(scenario_.tMax_s, 0.0), kFirstSkyCover_s) +
                                          kTickSeconds);
    loop_.sky = state;
    loop_.sky->reference = loop_.sky->sky->body(skyStartBody()).id;
    adoptSky();
}

void Simulation::adoptSky() {
    if (!loop_.sky || !loop_.sky->sky) return;
    const sky::FlightSky& sky = *loop_.sky->sky;
    std::size_t reference = sky.indexOf(static_cast<int>(loop_.sky->reference));
    if (reference >= sky.bodyCount()) reference = skyStartBody(); // a state from elsewhere
    model_.setSky(loop_.sky->sky, reference, reference == skyStartBody());
}

void Simulation::keepSkyAhead(double until_s) {
    if (!loop_.sky || !loop_.sky->sky || loop_.sky->sky->end_s() >= until_s) return;
    // The same setup integrated further: the same states at every step, bit for bit.
    loop_.sky->sky = sky::FlightSky::build(loop_.sky->sky->ephemeris().setup(),
                                           std::max(until_s, 2.0 * loop_.sky->sky->end_s()));
    adoptSky();
}

void Simulation::followSphereOfInfluence(double now) {
    const sky::FlightSky& sky = *loop_.sky->sky;
    const std::size_t from = model_.reference();
    const std::size_t to = sky.bodyHolding(from, loop_.rocket.position_m, now);
    if (to == from) return;
    // The old reference body as seen from the new one: the same inertial state, re-expressed.
    const sky::BodyState shift = sky.relative(from, to, now);
    loop_.rocket.position_m += shift.position_m;
    loop_.rocket.velocity_mps += shift.velocity_mps;
    loop_.sky->reference = sky.body(to).id;
    adoptSky();
    loop_.gravityHere = model_.gravity(loop_.rocket.position_m, now);
    loop_.lastAltitude_m = model_.altitude(loop_.rocket.position_m);
    loop_.lastRadialSpeed = glm::dot(loop_.rocket.position_m, loop_.rocket.velocity_mps) /
                            glm::length(loop_.rocket.position_m);
    if (loop_.stack)
        for (SpentStage& spent : loop_.stack->spent) {
            if (spent.impact) continue;
            spent.position_m += shift.position_m;
            spent.velocity_mps += shift.velocity_mps;
            spent.gravityHere = model_.gravity(spent.position_m, now);
            spent.lastAltitude_m = model_.altitude(spent.position_m);
        }
    const bool inward = sky.primary(to) == from;
    addEvent(EventKind::SphereOfInfluence, now,
             inward ? "entered " + possessive(sky.body(to)) + " sphere of influence"
                    : "left " + possessive(sky.body(from)) + " sphere of influence for " +
                          possessive(sky.body(to)) +
                          formatFigures(" (%.3f km from its centre)",
                                        glm::length(loop_.rocket.position_m) / kMetresPerKm));
}

void Simulation::selectTarget(const Command& command) {
    const std::string what = "target selection: ";
    const double v = command.value;
    if (!loop_.sky) {
        bus_.logCarriedOut(command, time_s(),
                           what + formatFigures("%f", v) +
                               " (rejected: the scenario has no sky bodies)");
        return;
    }
    const sky::FlightSky& sky = *loop_.sky->sky;
    if (v == -1.0) {
        loop_.sky->target = -1;
        bus_.logCarriedOut(command, time_s(), what + "none (cleared)");
        return;
    }
    const bool whole = std::isfinite(v) && v >= 0.0 && v <= 1e6 && std::floor(v) == v;
    const std::size_t index = whole ? sky.indexOf(static_cast<int>(v)) : sky.bodyCount();
    if (index >= sky.bodyCount()) {
        bus_.logCarriedOut(command, time_s(),
                           what + formatFigures("%f", v) +
                               " (rejected: no body of the sky has that id)");
        return;
    }
    loop_.sky->target = sky.body(index).id;
    bus_.logCarriedOut(command, time_s(),
                       what + bodyName(sky.body(index)) + " (" +
                           std::to_string(sky.body(index).id) + ")");
}

std::string Simulation::skyImpactWhat() const {
    if (model_.reference() == skyStartBody()) return "impact at ";
    return "impact on " + bodyName(loop_.sky->sky->body(model_.reference())) + " at ";
}

void Simulation::skyReadout(Readout& r) const {
    const sky::FlightSky& sky = *loop_.sky->sky;
    const std::size_t reference = model_.reference();
    const glm::dvec3& p = loop_.rocket.position_m;
    r.body = loop_.sky->reference;
    r.target = loop_.sky->target;
    if (r.target >= 0) {
        const std::size_t t = sky.indexOf(static_cast<int>(r.target));
        if (t < sky.bodyCount()) {
            const sky::BodyState target = sky.relative(t, reference, r.time_s);
            r.targetPosition_m = target.position_m - p;
            r.targetVelocity_mps = target.velocity_mps - loop_.rocket.velocity_mps;
            r.targetDistance_m = glm::length(r.targetPosition_m);
        }
    }
    if (const std::size_t moon = sky.indexOf(sky::kMoon); moon < sky.bodyCount())
        r.moonDistance_m = glm::length(sky.relative(moon, reference, r.time_s).position_m - p);
    const std::size_t sun = sky.indexOf(sky::kSun);
    if (sun >= sky.bodyCount()) return;
    if (sun == reference) {
        r.sunDirection = glm::length(p) > 0.0 ? -glm::normalize(p) : glm::dvec3(0.0);
        r.sunlit = 1;
        return;
    }
    // The reference body's shadow as a cylinder of its radius behind it, away from the Sun.
    const glm::dvec3 sunFromBody = sky.relative(sun, reference, r.time_s).position_m;
    r.sunDirection = glm::normalize(sunFromBody - p);
    const glm::dvec3 towardSun = glm::normalize(sunFromBody);
    const double along = glm::dot(p, towardSun);
    const bool shadowed =
        along < 0.0 && glm::length(p - along * towardSun) < model_.planet().radius_m;
    r.sunlit = shadowed ? 0 : 1;
}

} // namespace ofs
