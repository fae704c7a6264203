// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/sky/n_body.h"

#include <cmath>
#include <glm/geometric.hpp>

namespace ofs::sky {

void pointMassAccelerations(std::span<const double> gm, std::span<const glm::dvec3> q,
                            std::span<glm::dvec3> a) {
    const std::size_t n = q.size();
    for (std::size_t i = 0; i < n; ++i)
        a[i] = glm::dvec3(0.0);
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) {
            const glm::dvec3 d = q[j] - q[i];
            const double r2 = glm::dot(d, d);
            const double inverseR3 = 1.0 / (r2 * std::sqrt(r2));
            a[i] += (gm[j] * inverseR3) * d;
            a[j] -= (gm[i] * inverseR3) * d;
        }
}

double pointMassEnergyTimesG(std::span<const double> gm, std::span<const glm::dvec3> q,
                             std::span<const glm::dvec3> v) {
    double kinetic = 0.0;
    double potential = 0.0;
    for (std::size_t i = 0; i < q.size(); ++i) {
        kinetic += 0.5 * gm[i] * glm::dot(v[i], v[i]);
        for (std::size_t j = i + 1; j < q.size(); ++j)
            potential -= gm[i] * gm[j] / glm::length(q[j] - q[i]);
    }
    return kinetic + potential;
}

void addZonalAccelerations(std::span<const double> gm, std::span<const ZonalCoupling> j2,
                           std::span<const glm::dvec3> q, std::span<glm::dvec3> a) {
    for (const ZonalCoupling& c : j2) {
        const glm::dvec3 r = q[c.on] - q[c.body];
        const double r2 = glm::dot(r, r);
        const double rr = std::sqrt(r2);
        const double z = glm::dot(r, c.pole) / rr;
        const double k = 1.5 * c.j2 * gm[c.body] * c.radius_m * c.radius_m / (r2 * r2);
        // −∇ of the potential J2 GM R² P₂(z)/r³ (P₂ = (3z² − 1)/2).
        const glm::dvec3 pull = -k * ((1.0 - 5.0 * z * z) / rr * r + 2.0 * z * c.pole);
        a[c.on] += pull;
        a[c.body] -= (gm[c.on] / gm[c.body]) * pull;
    }
}

double zonalEnergyTimesG(std::span<const double> gm, std::span<const ZonalCoupling> j2,
                         std::span<const glm::dvec3> q) {
    double energy = 0.0;
    for (const ZonalCoupling& c : j2) {
        const glm::dvec3 r = q[c.on] - q[c.body];
        const double rr = glm::length(r);
        const double z = glm::dot(r, c.pole) / rr;
        energy += gm[c.body] * gm[c.on] * c.j2 * c.radius_m * c.radius_m * (3.0 * z * z - 1.0) /
                  (2.0 * rr * rr * rr);
    }
    return energy;
}

glm::dvec3 momentumTimesG(std::span<const double> gm, std::span<const glm::dvec3> v) {
    glm::dvec3 p(0.0);
    for (std::size_t i = 0; i < v.size(); ++i)
        p += gm[i] * v[i];
    return p;
}

glm::dvec3 barycentre(std::span<const double> gm, std::span<const glm::dvec3> q) {
    glm::dvec3 sum(0.0);
    double total = 0.0;
    for (std::size_t i = 0; i < q.size(); ++i) {
        sum += gm[i] * q[i];
        total += gm[i];
    }
    return sum / total;
}

glm::dvec3 pullAt(std::span<const double> gm, std::span<const glm::dvec3> q, const glm::dvec3& p) {
    glm::dvec3 a(0.0);
    for (std::size_t i = 0; i < q.size(); ++i) {
        const glm::dvec3 d = q[i] - p;
        const double r2 = glm::dot(d, d);
        a += (gm[i] / (r2 * std::sqrt(r2))) * d;
    }
    return a;
}

} // namespace ofs::sky
