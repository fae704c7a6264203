// SPDX-License-Identifier: GPL-3.0-or-later
// The bodies' states at a moment, from the Swiss Ephemeris (Astrodienst; libswe with the
// swe-basic-data files, a compression of JPL's DE431 for 1800–2399): geometric (no light time,
// aberration or deflection), barycentric, in the ICRF (J2000 equatorial axes, without the
// FK5 frame bias). The planets beyond Mars are their systems' barycentres, as in the DE. The only
// file that includes the library's header (swephexp.h).
#pragma once

#include "engine/sky/ephemeris.h"
#include "engine/sky/time_scale.h"

#include <filesystem>
#include <span>
#include <stdexcept>
#include <vector>

namespace ofs::sky {

inline constexpr double kAstronomicalUnit_m = 149597870700.0; // IAU 2012, exact

// The data cannot be had: the files missing or unreadable (the message says which and how to
// get them), a moment outside their span, or a body they do not hold.
class EphemerisDataError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Where the data files are: $SE_EPHE_PATH when set, else the folder Debian's swe-basic-data
// installs (/usr/share/libswe/ephe).
std::filesystem::path swissEphemerisDir();

// The states of the bodies `ids` (engine/sky/body.h's ids, 0–10) at `t`, SI, in `ids`' order.
// Throws EphemerisDataError. Safe to call from several threads (the library is not: calls are
// serialised).
std::vector<BodyState>
swissEphemerisStates(std::span<const int> ids, Tdb t,
                     const std::filesystem::path& dataDir = swissEphemerisDir());

} // namespace ofs::sky
