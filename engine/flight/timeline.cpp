// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/flight/timeline.h"

#include <algorithm>
#include <cstring>
#include <utility>

namespace ofs {

namespace {

// What a shared page costs besides its bytes: make_shared's control block, roughly.
constexpr std::size_t kPageOverhead = 32;

HistoryMark operator+(const HistoryMark& a, const HistoryMark& b) {
    return HistoryMark{a.samples + b.samples, a.events + b.events, a.commandLog + b.commandLog,
                       a.hostInputs + b.hostInputs};
}

TimePoint boundary(std::uint64_t tick) {
    return TimePoint{tick, false, 0};
}

} // namespace

Timeline::Timeline(const Scenario& scenario, std::shared_ptr<const vm::Program> program)
    : Timeline(scenario, std::move(program), Options{}) {}

Timeline::Timeline(const Scenario& scenario, std::shared_ptr<const vm::Program> program,
                   Options options)
    : scenario_(scenario), options_(options),
      present_(std::make_unique<Simulation>(scenario, program, options.telemetryBase)),
      interval_(std::max<std::uint64_t>(1, options.keyframeTicks)) {
    if (options_.mission) present_->setMission(options_.mission);
    present_->setEndTick(options_.endTick);
    segments_.push_back(Segment{0, std::move(program)});
    capture(true);
}

Timeline::~Timeline() = default;

// --- Flying the present --------------------------------------------------------------------

TickStatus Timeline::tick() {
    applyKnownAtBoundary();
    const TickStatus status = present_->tick();
    afterAdvance();
    return status;
}

TickStatus Timeline::stepInstruction() {
    applyKnownAtBoundary();
    const TickStatus status = present_->stepInstruction();
    afterAdvance();
    return status;
}

std::uint64_t Timeline::run(std::uint64_t ticks) {
    std::uint64_t done = 0;
    while (done < ticks) {
        applyKnownAtBoundary();
        std::uint64_t chunk = std::min(ticks - done, ticksToNextKeyframe());
        if (future_) {
            // Stop where the known future does something, and where it ends.
            const std::uint64_t t = present_->tickCount();
            const auto& inputs = future_->hostInputs();
            const std::size_t next = present_->hostInputs().size();
            if (next < inputs.size() && inputs[next].tick > t)
                chunk = std::min(chunk, inputs[next].tick - t);
            for (const Segment& s : segments_)
                if (s.fromTick > t) chunk = std::min(chunk, s.fromTick - t);
            if (future_->tickCount() > t) chunk = std::min(chunk, future_->tickCount() - t);
        }
        const std::uint64_t ran = present_->run(chunk);
        done += ran;
        afterAdvance();
        if (ran < chunk) break;
    }
    return done;
}

bool Timeline::offerCommand(std::uint32_t code, double value) {
    if (future_ && !present_->midTick()) {
        // A program change due here belongs to this moment, not to the discarded future.
        const Segment& s = segmentAt(present_->tickCount());
        if (s.fromTick == present_->tickCount() && present_->program() != s.program.get())
            present_->reprogram(s.program);
    }
    if (!present_->offerCommand(code, value)) return false;
    if (future_) discardFuture();
    return true;
}

void Timeline::applyKnownAtBoundary() {
    if (!future_ || present_->midTick() || present_->finished()) return;
    const std::uint64_t t = present_->tickCount();
    const Segment& s = segmentAt(t);
    if (s.fromTick == t && present_->program() != s.program.get()) present_->reprogram(s.program);
    const auto& inputs = future_->hostInputs();
    for (std::size_t i = present_->hostInputs().size(); i < inputs.size() && inputs[i].tick == t;
         ++i)
        present_->offerCommand(inputs[i].code, inputs[i].value);
}

void Timeline::afterAdvance() {
    captureIfDue();
    if (future_ && present_->position() >= future_->position()) {
        applyKnownAtBoundary(); // inputs the known flight took at its last boundary
        future_.reset();
    }
}

void Timeline::discardFuture() {
    const std::uint64_t t = present_->tickCount();
    if (future_) ++branches_;
    future_.reset();
    std::erase_if(keyframes_, [t](const Keyframe& k) { return k.state.loop.tick > t; });
    std::erase_if(segments_, [t](const Segment& s) { return s.fromTick > t; });
    recount();
}

bool Timeline::reflyFrom(std::shared_ptr<const vm::Program> program) {
    if (!program || present_->finished()) return false;
    if (present_->midTick()) jumpTo(boundary(present_->tickCount()));
    discardFuture();
    const std::uint64_t t = present_->tickCount();
    if (!present_->reprogram(program)) return false;
    std::erase_if(keyframes_, [t](const Keyframe& k) { return k.state.loop.tick >= t; });
    std::erase_if(segments_, [t](const Segment& s) { return s.fromTick >= t; });
    segments_.push_back(Segment{t, std::move(program)});
    recount();
    capture(true);
    return true;
}

// --- Keyframes -----------------------------------------------------------------------------

std::uint64_t Timeline::ticksToNextKeyframe() const {
    return interval_ - present_->tickCount() % interval_;
}

void Timeline::captureIfDue() {
    const Simulation& p = *present_;
    if (p.midTick()) return;
    // A rail step may pass the interval's multiple: the keyframe is taken at its end.
    const bool due = p.tickCount() % interval_ == 0 ||
                     (p.lastRailTicks() > 0 && !keyframes_.empty() &&
                      keyframes_.back().state.loop.tick / interval_ < p.tickCount() / interval_);
    if (!due) return;
    if (!keyframes_.empty() && keyframes_.back().state.loop.tick >= p.tickCount()) return;
    capture(false);
}

void Timeline::capture(bool segmentStart) {
    Keyframe k;
    k.state = present_->state();
    k.segmentStart = segmentStart;
    const std::uint8_t* memory = k.state.machine.memory.data();
    const Keyframe* previous = keyframes_.empty() ? nullptr : &keyframes_.back();
    std::size_t newPages = 0;
    for (std::uint32_t i = 0; i < kPages; ++i) {
        const std::uint8_t* bytes = memory + i * kPageSize;
        if (previous && std::memcmp(previous->pages[i]->data(), bytes, kPageSize) == 0) {
            k.pages[i] = previous->pages[i];
            continue;
        }
        auto page = std::make_shared<Page>();
        std::memcpy(page->data(), bytes, kPageSize);
        k.pages[i] = std::move(page);
        ++newPages;
    }
    // Not "= {}": that assigns an empty list and keeps the 64 KiB allocated.
    std::vector<std::uint8_t>().swap(k.state.machine.memory);
    bytes_ += sizeof(Keyframe) + k.state.queued.capacity() * sizeof(Command) +
              newPages * (kPageSize + kPageOverhead);
    keyframes_.push_back(std::move(k));
    if (bytes_ > options_.memoryBudget_bytes) thin();
}

// Every other keyframe goes, and the interval doubles, until the budget holds again. The
// launch and each program's first keyframe stay: every moment stays reachable.
void Timeline::thin() {
    while (bytes_ > options_.memoryBudget_bytes && keyframes_.size() > segments_.size() + 1) {
        interval_ *= 2;
        const std::uint64_t interval = interval_;
        std::erase_if(keyframes_, [interval](const Keyframe& k) {
            return !k.segmentStart && k.state.loop.tick % interval != 0;
        });
        recount();
    }
}

// Pages are shared only between neighbours (capture compares with the previous keyframe),
// so a page is new wherever it differs from the one before.
void Timeline::recount() {
    bytes_ = 0;
    const Keyframe* previous = nullptr;
    for (const Keyframe& k : keyframes_) {
        bytes_ += sizeof(Keyframe) + k.state.queued.capacity() * sizeof(Command);
        for (std::uint32_t i = 0; i < kPages; ++i)
            if (!previous || previous->pages[i] != k.pages[i]) bytes_ += kPageSize + kPageOverhead;
        previous = &k;
    }
}

FlightState Timeline::stateAt(const Keyframe& keyframe) const {
    FlightState state = keyframe.state;
    state.machine.memory.resize(vm::kMemorySize);
    for (std::uint32_t i = 0; i < kPages; ++i)
        std::memcpy(state.machine.memory.data() + i * kPageSize, keyframe.pages[i]->data(),
                    kPageSize);
    return state;
}

std::size_t Timeline::keyframeIndexAtOrBefore(std::uint64_t tick) const {
    auto it =
        std::upper_bound(keyframes_.begin(), keyframes_.end(), tick,
                         [](std::uint64_t t, const Keyframe& k) { return t < k.state.loop.tick; });
    return it == keyframes_.begin() ? 0 : static_cast<std::size_t>(it - keyframes_.begin()) - 1;
}

const Timeline::Segment& Timeline::segmentAt(std::uint64_t tick) const {
    const Segment* found = &segments_.front();
    for (const Segment& s : segments_)
        if (s.fromTick <= tick) found = &s;
    return *found;
}

// --- Seeking -------------------------------------------------------------------------------

Simulation& Timeline::scratchAt(const FlightState& state) {
    if (!scratch_) {
        scratch_ = std::make_unique<Simulation>(scenario_, state.program, options_.telemetryBase);
        scratch_->setEndTick(options_.endTick);
        // Its progress comes with each state restored; the mission judges what it flies next.
        if (options_.mission) scratch_->setMission(options_.mission);
    }
    Simulation& sim = *scratch_;
    sim.machine().clearBreakpoints();
    sim.machine().clearWatchpoints();
    sim.forgetHistory();
    FlightState start = state;
    start.history = HistoryMark{};
    // A search with breakpoints must stop on one under the PC, wherever the host once stood.
    start.host.resumeFrom.reset();
    sim.restore(start, nullptr);
    return sim;
}

Simulation& Timeline::scratchAt(const Keyframe& keyframe) {
    return scratchAt(stateAt(keyframe));
}

void Timeline::flyTo(Simulation& sim, std::uint64_t tick, std::size_t& nextInput,
                     bool inputsAtEnd) const {
    const std::vector<HostInput>& inputs = known().hostInputs();
    while (!sim.finished()) {
        const std::uint64_t t = sim.tickCount();
        if (t > tick) break;
        while (nextInput < inputs.size() && inputs[nextInput].tick < t)
            ++nextInput;
        if ((t < tick || inputsAtEnd) && !sim.midTick())
            for (; nextInput < inputs.size() && inputs[nextInput].tick == t; ++nextInput)
                sim.offerCommand(inputs[nextInput].code, inputs[nextInput].value);
        if (t == tick) break;
        std::uint64_t stop = tick;
        if (nextInput < inputs.size()) stop = std::min(stop, inputs[nextInput].tick);
        if (sim.onRails()) {
            // A rail step that would pass the target lands at its own start instead: the last
            // moment of the flight at or before the target.
            const FlightState before = sim.state();
            if (sim.tick() != TickStatus::Done) break;
            if (sim.tickCount() > stop) {
                sim.restore(before, nullptr);
                break;
            }
            continue;
        }
        // Tick by tick to the stop, or to where the rails begin (above).
        bool stopped = false;
        while (!stopped && sim.tickCount() < stop && !sim.onRails())
            stopped = sim.tick() != TickStatus::Done;
        if (stopped) break;
    }
}

void Timeline::land(const Simulation& sim, const HistoryMark& base) {
    FlightState state = sim.state();
    state.history = base + sim.historyMark();
    // The host sees the VM stopped here: going on runs the instruction under a breakpoint.
    state.host.resumeFrom = state.machine.registers.pc;
    const TimePoint target = sim.position();
    if (!future_ && target < present_->position())
        future_ = std::make_unique<Simulation>(*present_);
    present_->restore(state, future_ ? future_.get() : present_.get());
    afterAdvance();
}

bool Timeline::jumpTo(TimePoint target) {
    const TimePoint last = frontier();
    if (target.tick > last.tick || (target.tick == last.tick && target.inSlice &&
                                    (!last.inSlice || target.instructions > last.instructions)))
        target = last;
    const TimePoint here = present_->position();
    if (target == here) return true;

    const Keyframe& keyframe = keyframeAtOrBefore(target.tick);
    const Segment& segment = segmentAt(target.tick);
    Simulation* sim = nullptr;
    HistoryMark base;
    // Fly on from the present where that is closer than the keyframe, in the same program.
    if (here <= target && here.tick >= keyframe.state.loop.tick && segment.fromTick <= here.tick &&
        present_->program() == segment.program.get()) {
        base = present_->historyMark();
        sim = &scratchAt(present_->state());
    } else {
        base = keyframe.state.history;
        sim = &scratchAt(keyframe);
    }
    std::size_t nextInput = base.hostInputs;
    flyTo(*sim, target.tick, nextInput, target.inSlice);
    if (target.inSlice && sim->tickCount() == target.tick) sim->advanceInSlice(target.instructions);
    land(*sim, base);
    return true;
}

bool Timeline::jumpToTick(std::uint64_t tick) {
    return jumpTo(boundary(tick));
}

bool Timeline::jumpToTime(double time_s) {
    if (!(time_s > 0.0)) return jumpToTick(0);
    return jumpToTick(static_cast<std::uint64_t>(time_s * kTicksPerSecond + 0.5));
}

bool Timeline::stepBackTick() {
    const TimePoint here = present_->position();
    if (here.inSlice) return jumpTo(boundary(here.tick));
    if (here.tick == 0) return false;
    return jumpTo(boundary(here.tick - 1));
}

bool Timeline::stepBackInstruction() {
    const TimePoint here = present_->position();
    const std::uint64_t count = here.instructions;
    const Segment& segment = segmentAt(here.tick);
    if (count == 0) return false;
    // The latest keyframe of this program from before the instruction ran.
    const Keyframe* start = nullptr;
    for (auto it = keyframes_.rbegin(); it != keyframes_.rend(); ++it) {
        if (it->state.loop.tick > here.tick) continue;
        if (it->state.loop.tick < segment.fromTick) break;
        if (it->state.machine.instructionCount < count) {
            start = &*it;
            break;
        }
    }
    if (start == nullptr) return false;
    // Tick by tick to the last boundary before instruction `count` ran: it ran in that tick.
    Simulation* sim = &scratchAt(*start);
    std::size_t nextInput = start->state.history.hostInputs;
    std::uint64_t tick = start->state.loop.tick;
    std::uint64_t countThere = start->state.machine.instructionCount;
    while (sim->tickCount() < here.tick && !sim->finished()) {
        const std::uint64_t from = sim->tickCount();
        flyTo(*sim, from + 1, nextInput, false);
        // A rail step (no instruction runs in it) is one step here, however many ticks.
        if (sim->tickCount() == from && sim->tick() != TickStatus::Done) break;
        const std::uint64_t c = sim->machine().instructionCount();
        if (c >= count) break;
        tick = sim->tickCount();
        countThere = c;
    }
    const std::uint64_t before = count - 1;
    return jumpTo(TimePoint{tick, before != countThere, before});
}

bool Timeline::reverseContinue(const std::vector<std::uint32_t>& addresses,
                               const HitFilter& filter) {
    const TimePoint here = present_->position();
    const Segment& segment = segmentAt(here.tick);
    if (addresses.empty()) { // nothing can be hit: no need to fly the whole program again
        jumpTo(boundary(segment.fromTick));
        return false;
    }
    TimePoint end = here;
    auto accepts = [&](const Simulation& sim) { return !filter || filter(sim); };

    const auto first = static_cast<std::ptrdiff_t>(keyframeIndexAtOrBefore(here.tick));
    for (std::ptrdiff_t i = first; i >= 0; --i) {
        const Keyframe& keyframe = keyframes_[static_cast<std::size_t>(i)];
        if (keyframe.state.loop.tick < segment.fromTick) break;
        Simulation* sim = &scratchAt(keyframe);
        for (const std::uint32_t a : addresses)
            sim->machine().setBreakpoint(a);
        std::size_t nextInput = keyframe.state.history.hostInputs;
        std::optional<TimePoint> hit;
        // Whole ticks before the interval's last: every breakpoint stop is a hit.
        while (sim->tickCount() < end.tick && !sim->finished()) {
            if (!sim->midTick()) flyTo(*sim, sim->tickCount(), nextInput, true);
            if (sim->tick() == TickStatus::MidTick && sim->position() < end && accepts(*sim))
                hit = sim->position();
        }
        // Inside the present tick, instruction by instruction up to now.
        if (end.inSlice && sim->tickCount() == end.tick && !sim->finished()) {
            if (!sim->midTick()) flyTo(*sim, end.tick, nextInput, true);
            sim->advanceInSlice(sim->machine().instructionCount());
            while (sim->position() < end) {
                const vm::Machine& m = std::as_const(*sim).machine();
                if (m.state() == vm::MachineState::Ready && m.hasBreakpoint(m.registers().pc) &&
                    accepts(*sim))
                    hit = sim->position();
                const std::uint64_t count = m.instructionCount();
                sim->advanceInSlice(count + 1);
                if (std::as_const(*sim).machine().instructionCount() == count) break;
            }
        }
        if (hit) return jumpTo(*hit);
        end = TimePoint{keyframe.state.loop.tick, false, keyframe.state.machine.instructionCount};
    }
    jumpTo(boundary(segment.fromTick));
    return false;
}

} // namespace ofs
