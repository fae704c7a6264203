// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/sky/srkn_method.h"

#include <array>

namespace ofs::sky {

namespace {

// The kicks and drifts of Yoshida's palindromic composition of Verlet, wₘ … w₁ w₀ w₁ … wₘ
// (w₀ = 1 − 2 Σ wᵢ): drift wⱼ, and between two drifts the mean of their weights.
template <std::size_t M>
struct Composition {
    static constexpr std::size_t kSteps = 2 * M + 1;
    std::array<double, kSteps> drifts{};
    std::array<double, kSteps + 1> kicks{};

    constexpr explicit Composition(const std::array<double, M>& w) {
        double w0 = 1.0;
        for (double wi : w)
            w0 -= 2.0 * wi;
        for (std::size_t i = 0; i < M; ++i) {
            drifts[M - 1 - i] = w[i];
            drifts[M + 1 + i] = w[i];
        }
        drifts[M] = w0;
        kicks[0] = drifts[0] / 2.0;
        for (std::size_t i = 1; i < kSteps; ++i)
            kicks[i] = (drifts[i - 1] + drifts[i]) / 2.0;
        kicks[kSteps] = drifts[kSteps - 1] / 2.0;
    }
};

constexpr std::array<double, 2> kVerletKicks{0.5, 0.5};
constexpr std::array<double, 1> kVerletDrifts{1.0};

// x₁ = 1/(2 − 2^⅓), x₀ = 1 − 2x₁.
constexpr Composition<1> kForestRuth{std::array<double, 1>{1.3512071919596576340476878089715}};

// Blanes & Moan's published digits; the middle drift and kick make the sums exactly one.
constexpr std::array<double, 5> kBmDriftHalf{0.123229775946271, 0.290553797799558,
                                             -0.127049212625417, -0.246331761062075,
                                             0.357208872795928};
constexpr std::array<double, 6> kBmKickHalf{0.0414649985182624,  0.198128671918067,
                                            -0.0400061921041533, 0.0752539843015807,
                                            -0.0115113874206879, 0.0};

constexpr std::array<double, 11> bmDrifts() {
    std::array<double, 11> a{};
    double middle = 1.0;
    for (std::size_t i = 0; i < 5; ++i) {
        a[i] = a[10 - i] = kBmDriftHalf[i];
        middle -= 2.0 * kBmDriftHalf[i];
    }
    a[5] = middle;
    return a;
}
constexpr std::array<double, 12> bmKicks() {
    std::array<double, 12> b{};
    double middle = 0.5;
    for (std::size_t i = 0; i < 5; ++i) {
        b[i] = b[11 - i] = kBmKickHalf[i];
        middle -= kBmKickHalf[i];
    }
    b[5] = b[6] = middle;
    return b;
}
constexpr std::array<double, 11> kBmDrifts = bmDrifts();
constexpr std::array<double, 12> kBmKicks = bmKicks();

constexpr Composition<7> kYoshida8D{std::array<double, 7>{
    0.102799849391985, -1.96061023297549, 1.93813913762276, -0.158240635368243, -1.44485223686048,
    0.253693336566229, 0.914844246229740}};

} // namespace

const SrknMethod kVelocityVerlet{"velocity-verlet", "Verlet (1967)", 2, 2.000,
                                 kVerletKicks,      kVerletDrifts};
const SrknMethod kForestRuth1990{"forest-ruth-1990", "Forest & Ruth (1990)", 4, 1.573,
                                 kForestRuth.kicks,  kForestRuth.drifts};
const SrknMethod kBlanesMoan2002Srkn11B{
    "blanes-moan-2002-srkn-11b", "Blanes & Moan (2002)", 6, 3.141, kBmKicks, kBmDrifts};
const SrknMethod kYoshida1990Order8D{"yoshida-1990-order-8d", "Yoshida (1990)", 8, 2.356,
                                     kYoshida8D.kicks,        kYoshida8D.drifts};

std::span<const SrknMethod* const> srknMethods() {
    static const std::array<const SrknMethod*, 4> kAll{
        &kVelocityVerlet, &kForestRuth1990, &kBlanesMoan2002Srkn11B, &kYoshida1990Order8D};
    return kAll;
}

const SrknMethod* srknMethodNamed(std::string_view name) {
    for (const SrknMethod* method : srknMethods())
        if (method->name == name) return method;
    return nullptr;
}

} // namespace ofs::sky
