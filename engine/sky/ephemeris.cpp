// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/sky/ephemeris.h"

#include "engine/sky/n_body.h"

#include <cmath>

namespace ofs::sky {

namespace {

// The cubic Hermite interpolant on one step of length h, at s ∈ [0, 1] into it, from the
// positions and velocities at both ends; its derivative gives the velocity.
BodyState hermite(const BodyState& a, const BodyState& b, double h, double s) {
    const double s2 = s * s;
    const double s3 = s2 * s;
    const double h00 = 2.0 * s3 - 3.0 * s2 + 1.0;
    const double h10 = s3 - 2.0 * s2 + s;
    const double h01 = -2.0 * s3 + 3.0 * s2;
    const double h11 = s3 - s2;
    const double d00 = (6.0 * s2 - 6.0 * s) / h;
    const double d10 = 3.0 * s2 - 4.0 * s + 1.0;
    const double d01 = (-6.0 * s2 + 6.0 * s) / h;
    const double d11 = 3.0 * s2 - 2.0 * s;
    BodyState out;
    out.position_m = h00 * a.position_m + (h10 * h) * a.velocity_mps + h01 * b.position_m +
                     (h11 * h) * b.velocity_mps;
    out.velocity_mps =
        d00 * a.position_m + d10 * a.velocity_mps + d01 * b.position_m + d11 * b.velocity_mps;
    return out;
}

} // namespace

Ephemeris::Ephemeris(EphemerisSetup setup) : setup_(std::move(setup)) {
    const std::size_t n = setup_.bodies.size();
    if (n == 0) throw EphemerisError("an ephemeris needs at least one body");
    if (setup_.initial.size() != n)
        throw EphemerisError("an ephemeris needs one initial state per body (" + std::to_string(n) +
                             " bodies, " + std::to_string(setup_.initial.size()) + " states)");
    if (!setup_.method) throw EphemerisError("an ephemeris needs an integration method");
    if (!std::isfinite(setup_.step_s) || setup_.step_s <= 0.0)
        throw EphemerisError("the ephemeris' step must be a positive number of seconds");
    for (const ZonalCoupling& c : setup_.j2)
        if (c.body >= n || c.on >= n || c.body == c.on)
            throw EphemerisError("a J2 coupling names a body the ephemeris does not hold");
    std::vector<glm::dvec3> q;
    std::vector<glm::dvec3> v;
    for (std::size_t i = 0; i < n; ++i) {
        gm_.push_back(setup_.bodies[i].gm_m3ps2);
        q.push_back(setup_.initial[i].position_m);
        v.push_back(setup_.initial[i].velocity_mps);
    }
    state_ = SrknState(std::move(q), std::move(v));
    samples_ = setup_.initial;
}

AccelerationField Ephemeris::field() const {
    const std::span<const double> gm = gm_;
    const std::span<const ZonalCoupling> j2 = setup_.j2;
    return [gm, j2](std::span<const glm::dvec3> q, std::span<glm::dvec3> a) {
        pointMassAccelerations(gm, q, a);
        addZonalAccelerations(gm, j2, q, a);
    };
}

double Ephemeris::energyTimesG() const {
    return pointMassEnergyTimesG(gm_, state_.q, state_.v) +
           zonalEnergyTimesG(gm_, setup_.j2, state_.q);
}

std::size_t Ephemeris::indexOf(int id) const {
    for (std::size_t i = 0; i < setup_.bodies.size(); ++i)
        if (setup_.bodies[i].id == id) return i;
    return setup_.bodies.size();
}

double Ephemeris::end_s() const {
    return static_cast<double>(steps()) * setup_.step_s;
}

void Ephemeris::integrateTo(double t_s) {
    if (!std::isfinite(t_s) || t_s < 0.0)
        throw EphemerisError("the ephemeris runs forward from its epoch: cannot integrate to " +
                             std::to_string(t_s) + " s");
    const AccelerationField field = this->field();
    const std::size_t n = bodyCount();
    while (end_s() < t_s) {
        srknStep(*setup_.method, field, setup_.step_s, state_);
        for (std::size_t i = 0; i < n; ++i)
            samples_.push_back({state_.q[i], state_.v[i]});
    }
}

std::size_t Ephemeris::stepOf(double t_s) const {
    if (!(t_s >= 0.0 && t_s <= end_s()))
        throw EphemerisError("the ephemeris covers 0 to " + std::to_string(end_s()) +
                             " s after its epoch, not " + std::to_string(t_s) + " s");
    const std::size_t k = static_cast<std::size_t>(std::floor(t_s / setup_.step_s));
    return k >= steps() ? (steps() == 0 ? 0 : steps() - 1) : k;
}

BodyState Ephemeris::state(std::size_t index, double t_s) const {
    if (index >= bodyCount()) throw EphemerisError("no body " + std::to_string(index));
    if (steps() == 0) {
        (void)stepOf(t_s); // only t = 0 is covered
        return samples_[index];
    }
    const std::size_t k = stepOf(t_s);
    const double h = setup_.step_s;
    const double s = (t_s - static_cast<double>(k) * h) / h;
    const std::size_t n = bodyCount();
    return hermite(samples_[k * n + index], samples_[(k + 1) * n + index], h, s);
}

void Ephemeris::positions(double t_s, std::span<glm::dvec3> out) const {
    const std::size_t n = bodyCount();
    if (steps() == 0) {
        (void)stepOf(t_s);
        for (std::size_t i = 0; i < n; ++i)
            out[i] = samples_[i].position_m;
        return;
    }
    const std::size_t k = stepOf(t_s);
    const double h = setup_.step_s;
    const double s = (t_s - static_cast<double>(k) * h) / h;
    for (std::size_t i = 0; i < n; ++i)
        out[i] = hermite(samples_[k * n + i], samples_[(k + 1) * n + i], h, s).position_m;
}

glm::dvec3 Ephemeris::gravityAt(const glm::dvec3& point_m, double t_s) const {
    std::vector<glm::dvec3> q(bodyCount());
    positions(t_s, q);
    return pullAt(gm_, q, point_m);
}

} // namespace ofs::sky
