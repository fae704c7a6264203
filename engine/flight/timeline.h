// SPDX-License-Identifier: GPL-3.0-or-later
// Time travel (docs/design.md, "Time travel"): a flight that can be rewound. The Timeline flies
// the present moment and keeps keyframes of the full state as it goes; any earlier moment, back
// to the launch, is reached by restoring the nearest keyframe at or before it and re-running
// forward, which the determinism of the simulation (docs/design.md, "Determinism") makes exact.
//
// Moments are TimePoints: a tick boundary, or inside a tick's VM slice after some instruction,
// so the debugger can step back one instruction. The state "just before an instruction that
// was the first of its tick's slice" is that tick's boundary.
//
// Bounded memory: a keyframe keeps the VM's memory as 1 KiB pages shared with the previous
// keyframe wherever they are unchanged (a flight program changes its stack and the telemetry
// block, not its code), never the decode cache. Keyframes are taken every `keyframeTicks`;
// when they outgrow `memoryBudget_bytes`, every other one is dropped and the interval doubles,
// so any flight length fits, and a jump re-runs at most one interval (1 s at first; 2 s after
// three hours of orbital.asm with the default budget).
//
// The future already flown stays known after a jump back: known() is the furthest flight
// with its whole history (plots, commands log), present() the moment shown. Flying on from a
// rewound moment replays the known host inputs and program changes at their ticks, so it
// follows the known future exactly; a new host input there, or reflyFrom(), starts a new
// branch and the old future is discarded.
//
// Re-fly from here: at the present tick's boundary (mid-tick, the tick's start) the VM
// restarts with a new program at PC 0, fresh registers and memory; the rocket, the time, the
// bus queue and log, the host inputs and the history so far stay. Each program is a Segment
// from its first tick, which is what a recording needs to fly the branched flight again.
#pragma once

#include "engine/flight/simulation.h"

#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <vector>

namespace ofs {

class Timeline {
public:
    struct Options {
        std::uint64_t keyframeTicks = 250;          // 1 s; doubled as the budget requires
        std::size_t memoryBudget_bytes = 16u << 20; // keyframes only (not the history)
        // Evaluated by every flight the timeline flies (the present, the re-runs of a jump),
        // so that its progress travels with the state (engine/conditions/mission.h).
        std::shared_ptr<const Mission> mission;
        // The memory map of every flight it flies (Simulation's telemetryBase): a recording
        // made before the block grew replays with vm::kLegacyTelemetryBase.
        std::uint32_t telemetryBase = vm::kTelemetryBase;
        // The tick no rail step of its flights crosses (Simulation::setEndTick): a recording's
        // end, so that it is flown as it was recorded.
        std::uint64_t endTick = std::numeric_limits<std::uint64_t>::max();
    };

    // A program flown from `fromTick` on (the first from 0).
    struct Segment {
        std::uint64_t fromTick = 0;
        std::shared_ptr<const vm::Program> program;
    };

    // Breakpoint filter for reverseContinue: does a stop at this breakpoint count (a
    // conditional breakpoint's condition)?
    using HitFilter = std::function<bool(const Simulation&)>;

    Timeline(const Scenario& scenario, std::shared_ptr<const vm::Program> program);
    Timeline(const Scenario& scenario, std::shared_ptr<const vm::Program> program, Options options);
    ~Timeline();
    Timeline(const Timeline&) = delete;
    Timeline& operator=(const Timeline&) = delete;

    // The moment shown, with its history up to now.
    [[nodiscard]] const Simulation& present() const { return *present_; }
    // Breakpoints and watchpoints of the present; they stay set across jumps.
    vm::Machine& machine() { return present_->machine(); }
    // The furthest flight known, with its whole history: present() unless rewound.
    [[nodiscard]] const Simulation& known() const { return future_ ? *future_ : *present_; }
    [[nodiscard]] TimePoint now() const { return present_->position(); }
    [[nodiscard]] TimePoint frontier() const { return known().position(); }
    [[nodiscard]] bool rewound() const { return future_ != nullptr; }
    // How many times a known future was discarded (a new branch): a view of known()'s history
    // starts over when this changes.
    [[nodiscard]] std::uint64_t branches() const { return branches_; }

    // Flying the present on, as Simulation's own (keyframes are taken on the way).
    TickStatus tick();
    TickStatus stepInstruction();
    std::uint64_t run(std::uint64_t ticks);
    // A host input (manual flight); accepted while rewound, it starts a new branch here.
    bool offerCommand(std::uint32_t code, double value);

    // Jumps, each to a moment between the launch and frontier() (clamped to it). They return
    // false, and leave the present as it was, when there is nowhere to go.
    bool jumpTo(TimePoint target);
    bool jumpToTick(std::uint64_t tick);
    bool jumpToTime(double time_s);
    // To the state just before the last instruction the VM executed (in this program).
    bool stepBackInstruction();
    // To the start of the present tick; at a boundary, to the previous one.
    bool stepBackTick();
    // To the most recent moment before now when the VM was about to execute the instruction at
    // one of `addresses` (and `filter`, if given, accepts it), searching back keyframe interval
    // by interval within the present program. Without one, to the program's first moment and
    // returns false.
    bool reverseContinue(const std::vector<std::uint32_t>& addresses, const HitFilter& filter = {});
    // Re-fly from here with `program` (see above). False after the flight's end.
    bool reflyFrom(std::shared_ptr<const vm::Program> program);

    [[nodiscard]] const std::vector<Segment>& segments() const { return segments_; }
    [[nodiscard]] std::size_t keyframeCount() const { return keyframes_.size(); }
    [[nodiscard]] std::uint64_t keyframeInterval() const { return interval_; }
    // What the keyframes hold now, every shared page counted once.
    [[nodiscard]] std::size_t memoryBytes() const { return bytes_; }
    [[nodiscard]] const Options& options() const { return options_; }

private:
    static constexpr std::uint32_t kPageSize = 1024;
    static constexpr std::uint32_t kPages = vm::kMemorySize / kPageSize;
    using Page = std::array<std::uint8_t, kPageSize>;

    struct Keyframe {
        FlightState state; // its machine.memory is empty: the pages hold it
        std::array<std::shared_ptr<const Page>, kPages> pages;
        bool segmentStart = false;
    };

    void capture(bool segmentStart);
    void captureIfDue();
    void thin();
    void recount();
    [[nodiscard]] FlightState stateAt(const Keyframe& keyframe) const;
    [[nodiscard]] std::size_t keyframeIndexAtOrBefore(std::uint64_t tick) const;
    [[nodiscard]] const Keyframe& keyframeAtOrBefore(std::uint64_t tick) const {
        return keyframes_[keyframeIndexAtOrBefore(tick)];
    }
    [[nodiscard]] std::uint64_t ticksToNextKeyframe() const;
    [[nodiscard]] const Segment& segmentAt(std::uint64_t tick) const;

    // The present: what the known future does at its boundary before the next tick (program
    // changes, host inputs), and whether it has caught up with the known future.
    void applyKnownAtBoundary();
    void afterAdvance();
    // A new branch from the present on: the known future is gone.
    void discardFuture();

    // The scratch flight at `state` (or at `keyframe`), without breakpoints, its history empty:
    // what it records follows the state's marks. One is kept: building a Bullet world for
    // every jump would cost more than the jump.
    Simulation& scratchAt(const FlightState& state);
    Simulation& scratchAt(const Keyframe& keyframe);
    // Flies `sim` from its tick to `tick`'s boundary, offering the known host inputs (from
    // index `nextInput` on) at their ticks; with `inputsAtEnd` also those of `tick` itself.
    void flyTo(Simulation& sim, std::uint64_t tick, std::size_t& nextInput, bool inputsAtEnd) const;
    // The present becomes `sim`'s moment; `base` is the history mark `sim` started from.
    void land(const Simulation& sim, const HistoryMark& base);

    Scenario scenario_;
    Options options_;
    std::unique_ptr<Simulation> present_;
    std::unique_ptr<Simulation> future_;  // the furthest known flight, while rewound
    std::unique_ptr<Simulation> scratch_; // where jumps and searches re-run
    // By tick; the first at tick 0. A deque: no doubling slack to leave out of the count.
    std::deque<Keyframe> keyframes_;
    std::vector<Segment> segments_;
    std::uint64_t interval_;
    std::size_t bytes_ = 0;
    std::uint64_t branches_ = 0;
};

} // namespace ofs
