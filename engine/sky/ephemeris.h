// SPDX-License-Identifier: GPL-3.0-or-later
// The sky's bodies as one object, integrated once and then asked by time (docs/design.md, "The
// real sky"). From the bodies' GMs and their states at the epoch it integrates the n-body
// problem (engine/sky/n_body.h) with a fixed-step symplectic method (engine/sky/srkn_method.h),
// keeps every step's states, and answers any moment in between by cubic Hermite interpolation
// (positions and velocities at both ends of the step: under a metre at the default step).
//
// An ephemeris is a pure function of its setup (the bodies, their initial states, the epoch, the
// method and the step): step k ends at exactly k·h after the epoch, so two built from the same
// setup agree bit for bit, and a simulation needs to keep only the setup in its state (its
// digest can hash that), sharing the integrated object read-only: a `const Ephemeris` is never
// changed by a query.
//
// Frame: the ICRF, centred on the solar system's barycentre; SI units (m, m/s), time in TDB
// seconds after the epoch. engine/sky/sky_frame.h turns it into the engine's axes.
#pragma once

#include "engine/sky/body.h"
#include "engine/sky/n_body.h"
#include "engine/sky/srkn_integrator.h"
#include "engine/sky/srkn_method.h"
#include "engine/sky/time_scale.h"

#include <cstddef>
#include <glm/vec3.hpp>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace ofs::sky {

struct BodyState {
    glm::dvec3 position_m{0.0};
    glm::dvec3 velocity_mps{0.0};
};

// The step the sky is integrated with by default: one hour. The Moon (a 27-day orbit) sets it;
// docs/design.md, "The real sky", has the errors measured with it and around it.
inline constexpr double kDefaultSkyStep_s = 3600.0;

struct EphemerisSetup {
    std::vector<BodySpec> bodies;   // their ids, names and GMs (the rest rides along)
    std::vector<BodyState> initial; // at the epoch, barycentric ICRF, one per body
    std::vector<ZonalCoupling> j2;  // oblate bodies pulling others (indices into `bodies`)
    Tdb epoch;
    const SrknMethod* method = &kBlanesMoan2002Srkn11B;
    double step_s = kDefaultSkyStep_s;
};

// A setup that cannot be integrated (no bodies, a state per body missing, a step not positive),
// or a question outside what was integrated.
class EphemerisError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class Ephemeris {
public:
    // Checks the setup and keeps the states at the epoch; integrates nothing yet.
    explicit Ephemeris(EphemerisSetup setup);

    // Integrates on until `t_s` (seconds after the epoch) is covered. Earlier moments are
    // never integrated again. Throws EphemerisError for a t_s that is not finite or negative.
    void integrateTo(double t_s);

    [[nodiscard]] const EphemerisSetup& setup() const { return setup_; }
    [[nodiscard]] std::size_t bodyCount() const { return setup_.bodies.size(); }
    // The index of the body with this id, or bodyCount() when it is not in the sky.
    [[nodiscard]] std::size_t indexOf(int id) const;
    [[nodiscard]] double step_s() const { return setup_.step_s; }
    // The last moment covered, seconds after the epoch.
    [[nodiscard]] double end_s() const;
    [[nodiscard]] Tdb at(double t_s) const { return Tdb{setup_.epoch.sinceJ2000_s + t_s}; }
    // Steps integrated, and the bytes their states hold.
    [[nodiscard]] std::size_t steps() const { return samples_.size() / bodyCount() - 1; }
    [[nodiscard]] std::size_t sampleBytes() const { return samples_.size() * sizeof(BodyState); }

    // Body `index` at `t_s` seconds after the epoch, 0 ≤ t_s ≤ end_s() (else EphemerisError).
    [[nodiscard]] BodyState state(std::size_t index, double t_s) const;
    // Every body's position at t_s, into `out` (bodyCount() long): one look-up for all, what a
    // vessel's integrator asks at each of its stages.
    void positions(double t_s, std::span<glm::dvec3> out) const;
    // The bodies' Newtonian pull at `point_m` at t_s, m/s².
    [[nodiscard]] glm::dvec3 gravityAt(const glm::dvec3& point_m, double t_s) const;

    // The integrator's own state (energy checks, the benchmark).
    [[nodiscard]] const SrknState& integratorState() const { return state_; }
    [[nodiscard]] std::span<const double> gm_m3ps2() const { return gm_; }
    // The energy (times G) of the integrator's present state, J2 couplings included.
    [[nodiscard]] double energyTimesG() const;
    // The accelerations the integration uses, at positions q: what the energy test and the
    // benchmark step with.
    [[nodiscard]] AccelerationField field() const;

private:
    [[nodiscard]] std::size_t stepOf(double t_s) const;

    EphemerisSetup setup_;
    std::vector<double> gm_;
    SrknState state_;
    std::vector<BodyState> samples_; // step k's states at k·bodyCount() …
};

} // namespace ofs::sky
