// Manual flight (SPEC §8): the keyboard flies the rocket instead of a program, as the seed's
// later version allowed. The keys do not touch the rocket directly: the IDE loads a small
// relay program and hands it each input through a mailbox in free memory, and the relay puts
// it on the command bus with `cmd`. So manual inputs take the same path as a program's
// commands, one per tick, logged in the Commands dock, and the flight stays deterministic.
#pragma once

#include <QString>
#include <Qt>

#include <cstdint>
#include <optional>

namespace ofs::ide {

struct ManualCommand {
    std::uint32_t code = 0;
    double value = 0.0;
};

inline constexpr std::uint32_t kManualMailboxFlag = 0x8000;  // word: 1 = a command waits
inline constexpr std::uint32_t kManualMailboxCode = 0x8004;  // word
inline constexpr std::uint32_t kManualMailboxValue = 0x8008; // double
inline constexpr double kThrottleStep_MN = 0.05;
inline constexpr double kRotationStep_deg = 2.0;

// Shift/Ctrl throttle up/down, Z full, X cut, W/S, A/D, Q/E rotate about X, Y, Z.
std::optional<ManualCommand> manualCommandForKey(int key, Qt::KeyboardModifiers modifiers,
                                                 double thrust_MN, double maxThrust_MN);
// The key map as shown on screen.
QString manualKeyMapText();
// The relay program's source.
const char* manualPilotSource();

} // namespace ofs::ide
