// SPDX-License-Identifier: GPL-3.0-or-later
// The sky as a flight flies in it (docs/design.md, "The real sky"): one integrated ephemeris,
// shared read-only by a simulation and its copies, seen from a reference body. The engine works
// in the non-rotating frame centred on that body, in the engine's axes (engine/sky/sky_frame.h):
// a vessel there feels every body's pull less the reference body's own acceleration (the
// indirect term), and is in the sphere of influence of the body whose Laplace sphere,
// a·(m/M)^(2/5) about its primary, holds it (the Sun's is everything).
#pragma once

#include "engine/sky/ephemeris.h"

#include <cstddef>
#include <cstdint>
#include <glm/vec3.hpp>
#include <memory>
#include <vector>

namespace ofs::sky {

// Bodies a flight's sky may hold (the positions of one moment live on the stack).
inline constexpr std::size_t kMaxFlightBodies = 32;

class FlightSky {
public:
    // The ephemeris of `setup`, integrated to cover `cover_s` seconds after the epoch. Throws
    // EphemerisError for a setup that cannot be integrated or holds more than kMaxFlightBodies.
    static std::shared_ptr<const FlightSky> build(const EphemerisSetup& setup, double cover_s);

    [[nodiscard]] const Ephemeris& ephemeris() const { return ephemeris_; }
    [[nodiscard]] std::size_t bodyCount() const { return ephemeris_.bodyCount(); }
    [[nodiscard]] const BodySpec& body(std::size_t index) const {
        return ephemeris_.setup().bodies[index];
    }
    // The index of the body with this id, or bodyCount().
    [[nodiscard]] std::size_t indexOf(int id) const { return ephemeris_.indexOf(id); }
    // The last moment covered, seconds after the epoch.
    [[nodiscard]] double end_s() const { return ephemeris_.end_s(); }
    // A 64-bit fingerprint of the setup (the ids, GMs, initial states, couplings, epoch, method
    // and step): what a flight's digest hashes for its sky. Two skies of one setup share it,
    // whatever they cover.
    [[nodiscard]] std::uint64_t setupDigest() const { return setupDigest_; }

    // The body each one circles (the Moon: the Earth; the planets and Pluto: the Sun), as an
    // index; the Sun's is itself. And the radius of its sphere of influence about that primary,
    // from its two-body orbit at the epoch (infinite for the Sun).
    [[nodiscard]] std::size_t primary(std::size_t index) const { return primary_[index]; }
    [[nodiscard]] double sphereOfInfluence_m(std::size_t index) const { return soi_m_[index]; }

    // Body `index` relative to body `reference` at t_s, in the engine's axes (m, m/s).
    [[nodiscard]] BodyState relative(std::size_t index, std::size_t reference, double t_s) const;
    // The acceleration of a vessel at `position_m` (engine axes, relative to `reference`) in the
    // frame of `reference`: Σ every body's pull at the vessel less the reference body's
    // acceleration, m/s².
    [[nodiscard]] glm::dvec3 pullInFrame(std::size_t reference, const glm::dvec3& position_m,
                                         double t_s) const;
    // The body whose sphere of influence holds a vessel at `position_m` (relative to
    // `reference`, engine axes) at t_s: from the Sun down through the bodies circling it, the
    // deepest sphere that holds it.
    [[nodiscard]] std::size_t bodyHolding(std::size_t reference, const glm::dvec3& position_m,
                                          double t_s) const;

private:
    explicit FlightSky(EphemerisSetup setup);

    Ephemeris ephemeris_;
    std::vector<double> gm_;
    std::vector<std::size_t> primary_;
    std::vector<double> soi_m_;
    std::uint64_t setupDigest_ = 0;
};

} // namespace ofs::sky
