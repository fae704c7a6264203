// SPDX-License-Identifier: GPL-3.0-or-later
// What the 3D view keeps between snapshots, on the UI thread and without GL: the rocket's
// latest pose, the path points not yet sent to the GPU, the predictions to draw, the smoke,
// and what the cameras need (CameraScene). The GL widget drains it when it paints.
#pragma once

#include "ide/view3d/camera.h"
#include "ide/view3d/smoke.h"
#include "ide/view3d/view_state.h"

#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace ofs::ide {
struct SimSnapshot;
}

namespace ofs::ide::view3d {

class FlightScene {
public:
    FlightScene();

    void apply(const SimSnapshot& snapshot);
    // Only the predictions of a later look at the same state.
    void applyPredictions(const FlightViewState& view);

    [[nodiscard]] const FlightViewState& state() const { return state_; }
    [[nodiscard]] CameraScene cameraScene() const;
    [[nodiscard]] glm::dvec3 rocketAxis() const;
    [[nodiscard]] double thrustFraction() const;

    // Consumed by the renderer at its next frame.
    bool takeReset() { return std::exchange(resetPending_, false); }
    // Time went back: the renderer's path is cut to this many points, ending at the second.
    std::optional<std::pair<std::size_t, glm::dvec3>> takePathCut() {
        return std::exchange(pathCut_, std::nullopt);
    }
    std::vector<glm::dvec3> takeNewPath() { return std::exchange(newPath_, {}); }
    bool takePredictionChanged() { return std::exchange(predictionChanged_, false); }
    bool takeGhostChanged() { return std::exchange(ghostChanged_, false); }
    [[nodiscard]] const std::shared_ptr<const PredictedPath>& prediction() const {
        return prediction_;
    }
    [[nodiscard]] const std::shared_ptr<const GhostPath>& ghost() const { return ghost_; }
    [[nodiscard]] std::size_t pathPoints() const { return pathPoints_; }

    [[nodiscard]] const Smoke& smoke() const { return smoke_; }

private:
    void reset();
    // The path back to `points` (a jump back), ending at `last`.
    void cutPath(std::size_t points, const glm::dvec3& last);
    void updateSmoke(double dt_s);

    FlightViewState state_;
    std::vector<glm::dvec3> newPath_; // points pathPoints_ - size() … pathPoints_ - 1
    std::optional<std::pair<std::size_t, glm::dvec3>> pathCut_;
    std::size_t pathPoints_ = 0;
    double pathExtent_m_ = 0.0;
    glm::dvec3 pathLow_m_{0.0}; // the box round the path received so far
    glm::dvec3 pathHigh_m_{0.0};
    std::shared_ptr<const PredictedPath> prediction_;
    std::shared_ptr<const GhostPath> ghost_;
    bool resetPending_ = true;
    bool predictionChanged_ = false;
    bool ghostChanged_ = false;
    std::uint64_t lastTicks_ = 0;
    double lastTime_s_ = 0.0;
    bool lastHadRocket_ = false;
    Smoke smoke_;
};

} // namespace ofs::ide::view3d
