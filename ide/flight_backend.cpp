// The whole flight: engine/'s Simulation behind the IDE's backend seam.
#include "ide/sim_backend.h"

#include "engine/resources.h"
#include "engine/scenario.h"
#include "engine/simulation.h"
#include "engine/timeline.h"
#include "engine/units.h"

#include <cmath>
#include <optional>

namespace ofs::ide {

namespace {

FlightSample toSample(const Readout& r) {
    return {r.time_s,
            r.altitude_m / kMetresPerKm,
            r.speed_mps / kMetresPerKm,
            r.mass_kg / kKgPerTonne,
            r.thrust_N / kNewtonsPerMN,
            r.dynamicPressure_Pa / kPascalsPerKPa,
            r.nonGravitationalAccel_mps2};
}

TickResult toResult(TickStatus status) {
    switch (status) {
    case TickStatus::Done:
        return TickResult::Done;
    case TickStatus::MidTick:
        return TickResult::MidTick;
    case TickStatus::Finished:
        return TickResult::Finished;
    }
    return TickResult::Done;
}

class FlightBackend final : public SimBackend {
public:
    explicit FlightBackend(Scenario scenario) : scenario_(std::move(scenario)) {}

    QString name() const override { return QString::fromStdString(scenario_.name); }
    bool hasRocket() const override { return true; }

    void load(std::shared_ptr<const vm::Program> program) override {
        timeline_ = std::make_unique<Timeline>(scenario_, std::move(program));
        samplesTaken_ = commandsTaken_ = eventsTaken_ = 0;
        branchesSeen_ = 0;
    }
    TickResult tick() override { return toResult(timeline_->tick()); }
    TickResult stepInstruction() override { return toResult(timeline_->stepInstruction()); }
    bool offerCommand(std::uint32_t code, double value) override {
        return timeline_ && timeline_->offerCommand(code, value);
    }
    vm::RunResult lastStop() const override {
        return timeline_ ? timeline_->present().lastStop() : vm::RunResult{};
    }

    vm::Machine& machine() override { return timeline_->machine(); }
    double time_s() const override { return timeline_ ? timeline_->present().time_s() : 0.0; }
    std::uint64_t tickCount() const override {
        return timeline_ ? timeline_->present().tickCount() : 0;
    }
    bool midTick() const override { return timeline_ && timeline_->present().midTick(); }

    bool canTravel() const override { return timeline_ != nullptr; }
    double knownEnd_s() const override { return timeline_ ? timeline_->known().time_s() : 0.0; }
    bool jumpToTime(double t_s) override { return timeline_ && timeline_->jumpToTime(t_s); }
    bool stepBackInstruction() override { return timeline_ && timeline_->stepBackInstruction(); }
    bool stepBackTick() override { return timeline_ && timeline_->stepBackTick(); }
    bool reverseContinue(const std::vector<std::uint32_t>& addresses,
                         const std::function<bool(const vm::Machine&)>& accept) override {
        if (!timeline_) return false;
        return timeline_->reverseContinue(addresses, [&accept](const Simulation& sim) {
            return !accept || accept(sim.machine());
        });
    }
    bool reflyFrom(std::shared_ptr<const vm::Program> program) override {
        return timeline_ && timeline_->reflyFrom(std::move(program));
    }
    bool takeHistoryRestart() override {
        if (!timeline_ || timeline_->branches() == branchesSeen_) return false;
        branchesSeen_ = timeline_->branches();
        samplesTaken_ = commandsTaken_ = eventsTaken_ = 0;
        return true;
    }

    double maxThrust_MN() const override { return scenario_.rocket.maxThrust_N / kNewtonsPerMN; }

    double deltaVLeft_kmps() const override {
        if (!timeline_) return std::nan("");
        const Simulation* sim = &timeline_->present();
        // Tsiolkovsky with the vacuum exhaust speed: what the tank could still give.
        const RocketSpec& spec = scenario_.rocket;
        const double mass = sim->mass_kg();
        const double ve = spec.ispVacuum_s * kStandardGravity;
        if (spec.dryMass_kg <= 0 || mass <= spec.dryMass_kg) return 0.0;
        return ve * std::log(mass / spec.dryMass_kg) / kMetresPerKm;
    }

    void takeOutput(std::vector<FlightSample>& samples, std::vector<LogLine>& commands,
                    std::vector<LogLine>& events) override {
        if (!timeline_) return;
        // The known flight: after a jump back it runs ahead of the present, and the plots
        // show all of it with the present marked.
        const Simulation* sim = &timeline_->known();
        const auto& recorded = sim->recorder().samples();
        for (; samplesTaken_ < recorded.size(); ++samplesTaken_)
            samples.push_back(toSample(recorded[samplesTaken_]));
        const auto& log = sim->bus().log();
        for (; commandsTaken_ < log.size(); ++commandsTaken_)
            commands.push_back(
                {log[commandsTaken_].time_s, QString::fromStdString(log[commandsTaken_].text)});
        const auto& recordedEvents = sim->recorder().events();
        for (; eventsTaken_ < recordedEvents.size(); ++eventsTaken_) {
            const Event& e = recordedEvents[eventsTaken_];
            events.push_back({e.time_s, QStringLiteral("%1s: %2")
                                            .arg(e.time_s, 0, 'f', 3)
                                            .arg(QString::fromStdString(e.text))});
        }
    }

private:
    Scenario scenario_;
    std::unique_ptr<Timeline> timeline_;
    std::uint64_t branchesSeen_ = 0;
    std::size_t samplesTaken_ = 0;
    std::size_t commandsTaken_ = 0;
    std::size_t eventsTaken_ = 0;
};

} // namespace

std::unique_ptr<SimBackend> makeFlightBackend(const QString& scenario) {
    Scenario s;
    try {
        s = loadScenario(scenario.toStdString(), scenariosDir());
    } catch (const std::exception&) {
        // A missing preset directory must not keep the IDE from flying: the defaults are
        // the "earth" preset's values.
        s = Scenario{};
    }
    return std::make_unique<FlightBackend>(std::move(s));
}

} // namespace ofs::ide
