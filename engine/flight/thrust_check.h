// SPDX-License-Identifier: GPL-3.0-or-later
// A program's thrust checked against a scenario's rocket before it flies: a constant thrust
// above what any stage's engine gives, set and handed to a `cmd` with CMD_THRUST, is clamped
// when it is delivered; the IDE warns about it at the `cmd` (the assembler cannot, it knows no
// rocket).
//
// The analysis is local and sound: within one run of straight code (no label and no other
// instruction in between), `set rC, CMD_THRUST` (or 1) and `fset fV, V` followed by
// `cmd rC, fV`, V above the limit. Any other instruction forgets every register it might have
// written (all of them), so nothing is warned about that a jump or a computation could change.
#pragma once

#include "engine/physics/rocket.h"
#include "vm/program.h"

#include <vector>

namespace ofs {

// The greatest thrust any of the rocket's stages gives, N: above it every stage clamps.
double greatestMaxThrust_N(const RocketSpec& rocket);

// Warnings at each `cmd` that provably commands a thrust above `maxThrust_N` (a positive
// limit; none for 0 or less): "thrust 30 MN is above the rocket's maximum of 0.5 MN: ...".
std::vector<vm::Diagnostic> thrustLimitWarnings(const vm::Program& program, double maxThrust_N);

} // namespace ofs
