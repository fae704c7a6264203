// The whole flight: engine/'s Simulation behind the IDE's backend seam.
#include "ide/sim_backend.h"

#include "ide/flight_view_source.h"

#include "engine/resources.h"
#include "engine/scenario.h"
#include "engine/simulation.h"
#include "engine/units.h"

#include <cmath>
#include <optional>

namespace ofs::ide {

namespace {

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
        sim_.emplace(scenario_, std::move(program));
        samplesTaken_ = commandsTaken_ = eventsTaken_ = 0;
        view_.reset();
    }
    TickResult tick() override { return toResult(sim_->tick()); }
    TickResult stepInstruction() override { return toResult(sim_->stepInstruction()); }
    bool offerCommand(std::uint32_t code, double value) override {
        return sim_ && sim_->offerCommand(code, value);
    }
    vm::RunResult lastStop() const override { return sim_ ? sim_->lastStop() : vm::RunResult{}; }

    vm::Machine& machine() override { return sim_->machine(); }
    double time_s() const override { return sim_ ? sim_->time_s() : 0.0; }
    std::uint64_t tickCount() const override { return sim_ ? sim_->tickCount() : 0; }
    bool midTick() const override { return sim_ && sim_->midTick(); }

    double maxThrust_MN() const override { return scenario_.rocket.maxThrust_N / kNewtonsPerMN; }

    double deltaVLeft_kmps() const override {
        if (!sim_) return std::nan("");
        // Tsiolkovsky with the vacuum exhaust speed: what the tank could still give.
        const RocketSpec& spec = scenario_.rocket;
        const double mass = sim_->mass_kg();
        const double ve = spec.ispVacuum_s * kStandardGravity;
        if (spec.dryMass_kg <= 0 || mass <= spec.dryMass_kg) return 0.0;
        return ve * std::log(mass / spec.dryMass_kg) / kMetresPerKm;
    }

    void takeOutput(std::vector<FlightSample>& samples, std::vector<LogLine>& commands,
                    std::vector<LogLine>& events) override {
        if (!sim_) return;
        const auto& recorded = sim_->recorder().samples();
        for (; samplesTaken_ < recorded.size(); ++samplesTaken_)
            samples.push_back(toFlightSample(recorded[samplesTaken_]));
        const auto& log = sim_->bus().log();
        for (; commandsTaken_ < log.size(); ++commandsTaken_)
            commands.push_back(
                {log[commandsTaken_].time_s, QString::fromStdString(log[commandsTaken_].text)});
        const auto& recordedEvents = sim_->recorder().events();
        for (; eventsTaken_ < recordedEvents.size(); ++eventsTaken_) {
            const Event& e = recordedEvents[eventsTaken_];
            events.push_back({e.time_s, QStringLiteral("%1s: %2")
                                            .arg(e.time_s, 0, 'f', 3)
                                            .arg(QString::fromStdString(e.text))});
        }
    }

    void takeView(FlightViewState& view, bool settled) override {
        if (sim_) view_.fill(*sim_, view, settled);
    }
    void setGhostSpan(double seconds) override { view_.setGhostSpan(seconds); }
    bool viewPending() const override { return view_.pending(); }

private:
    Scenario scenario_;
    FlightViewSource view_;
    std::optional<Simulation> sim_;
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
