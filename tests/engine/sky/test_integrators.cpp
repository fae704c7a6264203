// SPDX-License-Identifier: GPL-3.0-or-later
// The sky's integrators (engine/sky/srkn_method.h, engine/sky/srkn_integrator.h) on problems
// with known solutions before they meet the solar system: a harmonic oscillator, and the Kepler
// two-body problem against its analytic solution; each method's order measured by halving the
// step; energy over a thousand orbits; the same bits on every run.
#include "engine/sky/n_body.h"
#include "engine/sky/srkn_integrator.h"
#include "engine/sky/srkn_method.h"

#include <QTest>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <glm/geometric.hpp>
#include <vector>

using namespace ofs::sky;

namespace {

constexpr double kPi = 3.14159265358979323846;

// q'' = −q, from q = 1, v = 0, for `periods` periods in `stepsPerPeriod` steps each: the error
// of q and v against cos t, −sin t.
double oscillatorError(const SrknMethod& method, int stepsPerPeriod, int periods = 1) {
    const AccelerationField field = [](std::span<const glm::dvec3> q, std::span<glm::dvec3> a) {
        a[0] = -q[0];
    };
    SrknState s({glm::dvec3(1.0, 0.0, 0.0)}, {glm::dvec3(0.0)});
    const double h = 2.0 * kPi / stepsPerPeriod;
    const int steps = stepsPerPeriod * periods;
    for (int k = 0; k < steps; ++k)
        srknStep(method, field, h, s);
    const double t = steps * h;
    return std::hypot(s.q[0].x - std::cos(t), s.v[0].x + std::sin(t));
}

// The relative orbit of two bodies (GM 1 and 1e-3) with semi-major axis 1 and eccentricity e,
// from pericentre, by Kepler's equation.
struct Kepler {
    double e;
    double mu = 1.001;
    glm::dvec3 relative(double t) const {
        const double n = std::sqrt(mu);
        const double m = n * t;
        double big = m;
        for (int i = 0; i < 50; ++i)
            big -= (big - e * std::sin(big) - m) / (1.0 - e * std::cos(big));
        return {std::cos(big) - e, std::sqrt(1.0 - e * e) * std::sin(big), 0.0};
    }
    double period() const { return 2.0 * kPi / std::sqrt(mu); }
};

struct TwoBody {
    std::vector<double> gm{1.0, 1.0e-3};
    SrknState state;
    explicit TwoBody(double e) {
        // Pericentre at distance 1 − e with the vis-viva speed; the barycentre at rest at 0.
        const double mu = gm[0] + gm[1];
        const double r = 1.0 - e;
        const double v = std::sqrt(mu * (1.0 + e) / r);
        const glm::dvec3 q(r, 0.0, 0.0);
        const glm::dvec3 w(0.0, v, 0.0);
        const double f1 = gm[1] / mu;
        const double f0 = gm[0] / mu;
        state = SrknState({-f1 * q, f0 * q}, {-f1 * w, f0 * w});
    }
    AccelerationField field() const {
        return [this](std::span<const glm::dvec3> q, std::span<glm::dvec3> a) {
            pointMassAccelerations(gm, q, a);
        };
    }
};

// The position error of the relative orbit after `periods`, in units of the semi-major axis.
double keplerError(const SrknMethod& method, double e, int stepsPerPeriod, int periods = 1) {
    TwoBody system(e);
    const Kepler exact{e};
    const double h = exact.period() / stepsPerPeriod;
    const AccelerationField field = system.field();
    for (int k = 0; k < stepsPerPeriod * periods; ++k)
        srknStep(method, field, h, system.state);
    const glm::dvec3 relative = system.state.q[1] - system.state.q[0];
    return glm::length(relative - exact.relative(stepsPerPeriod * periods * h));
}

double measuredOrder(double coarseError, double fineError) {
    return std::log2(coarseError / fineError);
}

} // namespace

class TestIntegrators : public QObject {
    Q_OBJECT
private slots:
    void everyMethodIsConsistentAndPalindromic() {
        for (const SrknMethod* m : srknMethods()) {
            double kicks = 0.0;
            double drifts = 0.0;
            for (double b : m->kicks)
                kicks += b;
            for (double a : m->drifts)
                drifts += a;
            QVERIFY2(std::abs(kicks - 1.0) < 1e-14 && std::abs(drifts - 1.0) < 1e-14,
                     m->name.data());
            QCOMPARE(m->kicks.size(), m->drifts.size() + 1);
            for (std::size_t i = 0; i < m->drifts.size(); ++i)
                QCOMPARE(m->drifts[i], m->drifts[m->drifts.size() - 1 - i]);
            for (std::size_t i = 0; i < m->kicks.size(); ++i)
                QCOMPARE(m->kicks[i], m->kicks[m->kicks.size() - 1 - i]);
            QCOMPARE(srknMethodNamed(m->name), m);
        }
        QCOMPARE(kBlanesMoan2002Srkn11B.evaluations(), 11);
        QCOMPARE(kYoshida1990Order8D.evaluations(), 15);
    }

    void theOscillatorConvergesAtEachMethodsOrder() {
        // Steps chosen so that the finer error stays far above the round-off.
        struct Case {
            const SrknMethod* method;
            int steps;
        };
        for (const Case c : {Case{&kVelocityVerlet, 200}, Case{&kForestRuth1990, 100},
                             Case{&kBlanesMoan2002Srkn11B, 12}, Case{&kYoshida1990Order8D, 30}}) {
            const double coarse = oscillatorError(*c.method, c.steps);
            const double fine = oscillatorError(*c.method, 2 * c.steps);
            const double order = measuredOrder(coarse, fine);
            std::printf("  oscillator %-26s %4d steps/period: %.3e, %.3e: order %.2f\n",
                        c.method->name.data(), c.steps, coarse, fine, order);
            QVERIFY2(std::abs(order - c.method->order) < 0.3, c.method->name.data());
        }
    }

    void eachMethodIsStableOnAnOscillatorUpToItsStatedStep() {
        // 200 periods of q'' = −q just inside the stated ωh stay bounded; just outside they grow.
        for (const SrknMethod* m : srknMethods()) {
            const auto growth = [m](double omegaH) {
                const AccelerationField field = [](std::span<const glm::dvec3> q,
                                                   std::span<glm::dvec3> a) { a[0] = -q[0]; };
                SrknState s({glm::dvec3(1.0, 0.0, 0.0)}, {glm::dvec3(0.0)});
                double most = 0.0;
                for (int k = 0; k < 2000; ++k) {
                    srknStep(*m, field, omegaH, s);
                    most = std::max(most, std::hypot(s.q[0].x, s.v[0].x));
                }
                return most;
            };
            QVERIFY2(growth(0.99 * m->stableOmegaH) < 100.0, m->name.data());
            // Blanes–Moan's edge at π is a resonance only (the trace touches −2): beyond it the
            // step is bounded again, up to ωh = 9.08; the others' edges are hard.
            if (m == &kBlanesMoan2002Srkn11B)
                QVERIFY(growth(5.0) < 100.0);
            else
                QVERIFY2(growth(1.02 * m->stableOmegaH) > 1.0e6, m->name.data());
        }
    }

    void keplerConvergesAtEachMethodsOrder() {
        struct Case {
            const SrknMethod* method;
            int steps;
        };
        for (const Case c : {Case{&kVelocityVerlet, 4000}, Case{&kForestRuth1990, 1000},
                             Case{&kBlanesMoan2002Srkn11B, 100}, Case{&kYoshida1990Order8D, 200}}) {
            const double coarse = keplerError(*c.method, 0.5, c.steps);
            const double fine = keplerError(*c.method, 0.5, 2 * c.steps);
            const double order = measuredOrder(coarse, fine);
            std::printf("  kepler e=0.5 %-24s %4d steps/period: %.3e, %.3e: order %.2f\n",
                        c.method->name.data(), c.steps, coarse, fine, order);
            QVERIFY2(std::abs(order - c.method->order) < 0.4, c.method->name.data());
        }
    }

    void keplerFollowsTheAnalyticOrbitClosely() {
        // Blanes–Moan at 400 steps an orbit, e = 0.5: ten orbits within 1e-9 of Kepler's.
        const double error = keplerError(kBlanesMoan2002Srkn11B, 0.5, 400, 10);
        std::printf("  kepler, 10 orbits, 400 steps each: %.3e of the semi-major axis\n", error);
        QVERIFY(error < 1.0e-9);
    }

    void energyOscillatesWithoutDriftingOverAThousandOrbits() {
        TwoBody system(0.3);
        const AccelerationField field = system.field();
        const double e0 = pointMassEnergyTimesG(system.gm, system.state.q, system.state.v);
        const double h = Kepler{0.3}.period() / 200;
        double worstEarly = 0.0;
        double worstLate = 0.0;
        for (int k = 0; k < 200 * 1000; ++k) {
            srknStep(kBlanesMoan2002Srkn11B, field, h, system.state);
            const double drift = std::abs(
                pointMassEnergyTimesG(system.gm, system.state.q, system.state.v) / e0 - 1.0);
            (k < 200 * 10 ? worstEarly : worstLate) =
                std::max(k < 200 * 10 ? worstEarly : worstLate, drift);
        }
        std::printf("  energy, e=0.3, 200 steps/orbit: worst %.2e in the first 10 orbits, %.2e "
                    "in the next 990\n",
                    worstEarly, worstLate);
        QVERIFY(worstLate < 1.0e-10);
        QVERIFY(worstLate < 3.0 * worstEarly + 1.0e-14); // bounded: no secular growth
    }

    void theSameStateAndStepGiveTheSameBits() {
        TwoBody a(0.5);
        TwoBody b(0.5);
        const double h = Kepler{0.5}.period() / 123.0;
        for (int k = 0; k < 1000; ++k) {
            srknStep(kYoshida1990Order8D, a.field(), h, a.state);
            srknStep(kYoshida1990Order8D, b.field(), h, b.state);
        }
        QCOMPARE(std::memcmp(a.state.q.data(), b.state.q.data(), 2 * sizeof(glm::dvec3)), 0);
        QCOMPARE(std::memcmp(a.state.v.data(), b.state.v.data(), 2 * sizeof(glm::dvec3)), 0);
    }
};

QTEST_GUILESS_MAIN(TestIntegrators)
#include "test_integrators.moc"
