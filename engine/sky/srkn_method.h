// SPDX-License-Identifier: GPL-3.0-or-later
// Symplectic Runge–Kutta–Nyström methods for q'' = a(q), as named coefficient tables: each is a
// sequence of kicks (v += bᵢ·h·a(q)) and drifts (q += aᵢ·h·v), kick first and last (the "BAB"
// form). The last kick's acceleration is the next step's first (first same as last), so a step
// costs one evaluation per drift. All of them are symplectic and time-reversible (their tables
// are palindromes), so the energy of a conservative system oscillates without drifting. Each
// carries its stability interval: on q'' = −ω²q it stays bounded while ωh is below
// `stableOmegaH` (measured from the step's propagation matrix; tests/engine/sky checks it). The
// sky's fastest motion, the Moon's, has ωh = 0.0096 at the default hour.
#pragma once

#include <span>
#include <string_view>

namespace ofs::sky {

struct SrknMethod {
    std::string_view name;
    std::string_view source;
    int order;
    double stableOmegaH;           // the step is stable on an oscillator while ωh stays below this
    std::span<const double> kicks; // b₁ … bₛ₊₁
    std::span<const double> drifts; // a₁ … aₛ: one evaluation each
    [[nodiscard]] int evaluations() const { return static_cast<int>(drifts.size()); }
};

// Velocity Verlet (leapfrog): order 2, one evaluation, stable to ωh = 2. What the rocket's tick
// uses.
extern const SrknMethod kVelocityVerlet;
// Forest & Ruth (1990), Candy & Rozmus (1991): Verlet composed as (x₁, x₀, x₁), order 4, three
// evaluations, stable to ωh = 1.573.
extern const SrknMethod kForestRuth1990;
// Blanes & Moan (2002), "Practical symplectic partitioned Runge–Kutta and Runge–Kutta–Nyström
// methods", J. Comput. Appl. Math. 142, table 3, SRKN₁₁ᵇ: order 6, eleven evaluations, the
// smallest error constant of its order for a given cost; stable to ωh = 3.141 (a resonance at
// π; bounded again past it up to 9.08). The one
// Principia integrates vessels with; the sky's default.
extern const SrknMethod kBlanesMoan2002Srkn11B;
// Yoshida (1990), "Construction of higher order symplectic integrators", Phys. Lett. A 150,
// table 2, solution D: Verlet composed fifteen times, order 8, fifteen evaluations, stable to
// ωh = 2.356 (large coefficients: its error constant is large, so it pays only at small errors).
extern const SrknMethod kYoshida1990Order8D;

// Every method above, for the tests and the benchmark.
std::span<const SrknMethod* const> srknMethods();
// The method of that name, or nullptr.
const SrknMethod* srknMethodNamed(std::string_view name);

} // namespace ofs::sky
