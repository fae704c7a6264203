// SPDX-License-Identifier: GPL-3.0-or-later
// What the 3D view needs from the flight, published with every SimSnapshot. Built on
// the simulation thread; the UI only reads it. The path grows incrementally (only the points
// recorded since the previous snapshot), the predictions are shared, immutable and replaced as
// a whole when the simulation thread recomputes them (a few times a second at most).
#pragma once

#include "ide/view3d/sky.h"

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <memory>
#include <vector>

namespace ofs::ide {

struct FlightSample; // sim_snapshot.h; complete wherever a GhostPath is built

// A marked point of the predicted orbit (apoapsis or periapsis) and its altitude.
struct ApsisMark {
    bool valid = false;
    glm::dvec3 position_m{0.0};
    double altitude_m = 0.0;
};

// Where the rocket goes if the engine stays off: the two-body conic, or the run-out with drag
// down to the ground when the orbit meets the air or the ground.
struct PredictedPath {
    std::uint64_t tick = 0; // the flight's tick it was computed at
    std::vector<glm::dvec3> points_m;
    bool closed = false;  // a whole ellipse: draw it as a loop
    bool impacts = false; // the run-out ends on the ground
    ApsisMark apoapsis;
    ApsisMark periapsis;
};

// The ghost run (engine/flight/prediction.h): the whole flight, program included, flown ahead.
struct GhostPath {
    double startTime_s = 0.0;
    double span_s = 0.0;
    std::vector<glm::dvec3> points_m;  // one a second of the ghost's flight
    std::vector<FlightSample> samples; // the ghost's history samples, for the plots
    bool impacts = false;
};

// A moment the view marks where it happened: the impact, the orbit insertion.
struct FlightMarker {
    enum Kind { Impact, OrbitInsertion };
    Kind kind = Impact;
    double time_s = 0.0;
    glm::dvec3 position_m{0.0};
};

// A released stage, drawn where the physics has it. Spent stages carry no attitude in the
// physics (they fly as point masses): the view lays one along its velocity, tail first.
struct StageBody {
    glm::dvec3 position_m{0.0};
    glm::dquat orientation{1.0, 0.0, 0.0, 0.0}; // body to inertial, body +Y its long axis
    double length_m = 12.0;
    double diameter_m = 1.2;
};

struct FlightViewState {
    bool hasRocket = false; // false: the VM alone; the view shows the pad at the default site
    double planetRadius_m = 6371.0e3;
    glm::dvec3 launchSite_m{0.0}; // the pad, on the surface
    glm::dvec3 position_m{0.0};   // the rocket's base, planet-centred inertial frame
    glm::dvec3 velocity_mps{0.0};
    glm::dquat orientation{1.0, 0.0, 0.0, 0.0}; // body to inertial; the thrust axis is body +Y
    double thrust_N = 0.0;
    double maxThrust_N = 0.5e6;
    double altitude_m = 0.0;
    bool onPad = true;
    // The attached stack's size: the rocket's model is stretched to it.
    double rocketLength_m = 12.0;
    double rocketDiameter_m = 1.2;
    std::vector<StageBody> spentStages; // every stage released so far, flying or fallen
    std::vector<glm::dvec3> newPath_m;  // recorder positions (10 Hz) since the previous snapshot
    // Where newPath_m goes in the flight's path: its first point's index. After a jump back it
    // is below what the view holds, which cuts its path back to it (no resend from the launch);
    // pathBefore_m is then the point before it, where the cut path ends.
    std::size_t pathStart = 0;
    glm::dvec3 pathBefore_m{0.0};
    std::shared_ptr<const PredictedPath> prediction;
    std::shared_ptr<const GhostPath> ghost;
    std::vector<FlightMarker> markers; // those of the flight up to now, in time order
    glm::dvec3 moon_m =
        view3d::moonPosition(); // where the physics has it; the sky's place without one
};

} // namespace ofs::ide
