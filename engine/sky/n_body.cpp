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
