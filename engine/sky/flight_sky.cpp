// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/sky/flight_sky.h"

#include "engine/sky/sky_frame.h"

#include <array>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <limits>
#include <span>
#include <string>

namespace ofs::sky {

namespace {

// FNV-1a over the bytes of the values fed to it.
class SetupHash {
public:
    void bytes(const void* data, std::size_t size) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < size; ++i)
            hash_ = (hash_ ^ p[i]) * 0x100000001b3ULL;
    }
    void number(double v) { bytes(&v, sizeof v); }
    void count(std::uint64_t n) { bytes(&n, sizeof n); }
    void vec(const glm::dvec3& v) {
        number(v.x);
        number(v.y);
        number(v.z);
    }
    [[nodiscard]] std::uint64_t value() const { return hash_; }

private:
    std::uint64_t hash_ = 0xcbf29ce484222325ULL;
};

std::uint64_t digestOf(const EphemerisSetup& setup) {
    SetupHash h;
    h.number(setup.epoch.sinceJ2000_s);
    h.number(setup.step_s);
    h.bytes(setup.method->name.data(), setup.method->name.size());
    h.count(setup.bodies.size());
    for (std::size_t i = 0; i < setup.bodies.size(); ++i) {
        h.count(static_cast<std::uint64_t>(setup.bodies[i].id));
        h.number(setup.bodies[i].gm_m3ps2);
        h.number(setup.bodies[i].meanRadius_m);
        h.vec(setup.initial[i].position_m);
        h.vec(setup.initial[i].velocity_mps);
    }
    h.count(setup.j2.size());
    for (const ZonalCoupling& c : setup.j2) {
        h.count(c.body);
        h.count(c.on);
        h.number(c.j2);
        h.number(c.radius_m);
        h.vec(c.pole);
    }
    return h.value();
}

// The Laplace radius of body `i` about `p` from their two-body orbit at the epoch: a·(m/M)^(2/5),
// a the semi-major axis (the distance, for an orbit that is not bound).
double laplaceRadius(const EphemerisSetup& setup, std::size_t i, std::size_t p) {
    const glm::dvec3 r = setup.initial[i].position_m - setup.initial[p].position_m;
    const glm::dvec3 v = setup.initial[i].velocity_mps - setup.initial[p].velocity_mps;
    const double gmI = setup.bodies[i].gm_m3ps2;
    const double gmP = setup.bodies[p].gm_m3ps2;
    const double mu = gmI + gmP;
    const double energy = 0.5 * glm::dot(v, v) - mu / glm::length(r);
    const double a = energy < 0.0 ? -mu / (2.0 * energy) : glm::length(r);
    return a * std::pow(gmI / gmP, 0.4);
}

} // namespace

FlightSky::FlightSky(EphemerisSetup setup) : ephemeris_(std::move(setup)) {
    const EphemerisSetup& s = ephemeris_.setup();
    const std::size_t n = s.bodies.size();
    if (n > kMaxFlightBodies)
        throw EphemerisError("a flight's sky holds at most " + std::to_string(kMaxFlightBodies) +
                             " bodies, not " + std::to_string(n));
    const std::size_t sun = indexOf(kSun);
    const std::size_t earth = indexOf(kEarth);
    for (std::size_t i = 0; i < n; ++i) {
        gm_.push_back(s.bodies[i].gm_m3ps2);
        std::size_t p = sun < n ? sun : 0;
        if (s.bodies[i].id == kMoon && earth < n) p = earth;
        if (i == p) {
            primary_.push_back(i);
            soi_m_.push_back(std::numeric_limits<double>::infinity());
        } else {
            primary_.push_back(p);
            soi_m_.push_back(laplaceRadius(s, i, p));
        }
    }
    setupDigest_ = digestOf(s);
}

std::shared_ptr<const FlightSky> FlightSky::build(const EphemerisSetup& setup, double cover_s) {
    std::shared_ptr<FlightSky> sky(new FlightSky(setup));
    sky->ephemeris_.integrateTo(cover_s);
    return sky;
}

BodyState FlightSky::relative(std::size_t index, std::size_t reference, double t_s) const {
    const BodyState body = ephemeris_.state(index, t_s);
    const BodyState ref = ephemeris_.state(reference, t_s);
    return {engineFromIcrf(body.position_m - ref.position_m),
            engineFromIcrf(body.velocity_mps - ref.velocity_mps)};
}

glm::dvec3 FlightSky::pullInFrame(std::size_t reference, const glm::dvec3& position_m,
                                  double t_s) const {
    const std::size_t n = bodyCount();
    std::array<glm::dvec3, kMaxFlightBodies> q;
    ephemeris_.positions(t_s, std::span<glm::dvec3>(q.data(), n));
    const glm::dvec3 p = icrfFromEngine(position_m);
    // The reference body's own pull from the vessel's offset alone (no large numbers in it);
    // each other body's from its offset r to the reference body: at the vessel r − p, less
    // what it gives the reference body (the indirect term), summed in index order.
    const double d = glm::length(p);
    glm::dvec3 a = (-gm_[reference] / (d * d * d)) * p;
    for (std::size_t i = 0; i < n; ++i) {
        if (i == reference) continue;
        const glm::dvec3 r = q[i] - q[reference];
        const glm::dvec3 toBody = r - p;
        const double dv = glm::length(toBody);
        const double dr = glm::length(r);
        a += (gm_[i] / (dv * dv * dv)) * toBody - (gm_[i] / (dr * dr * dr)) * r;
    }
    return engineFromIcrf(a);
}

std::size_t FlightSky::bodyHolding(std::size_t reference, const glm::dvec3& position_m,
                                   double t_s) const {
    const std::size_t n = bodyCount();
    std::array<glm::dvec3, kMaxFlightBodies> q;
    ephemeris_.positions(t_s, std::span<glm::dvec3>(q.data(), n));
    const glm::dvec3 p = icrfFromEngine(position_m);
    std::size_t root = 0;
    while (root < n && primary_[root] != root)
        ++root;
    if (root == n) return reference;
    // Down the tree: among the bodies circling the one found, the one whose sphere holds the
    // vessel most deeply (the smallest distance in units of its radius).
    std::size_t holder = root;
    for (;;) {
        std::size_t next = n;
        double best = 1.0;
        for (std::size_t i = 0; i < n; ++i) {
            if (i == holder || primary_[i] != holder) continue;
            const double depth = glm::length((q[i] - q[reference]) - p) / soi_m_[i];
            if (depth < best) {
                best = depth;
                next = i;
            }
        }
        if (next == n) return holder;
        holder = next;
    }
}

} // namespace ofs::sky
