; orbital.asm — an eccentric orbit that the air brings down (the original design's second demo)
; (scenario "earth"; the flight lasts about five hours: run it with --t-max 20000).
;
; What it does: flies the guided ascent of leo.asm but keeps burning until the apoapsis is
; 1000 km high. The engine stops some 120 km up while still climbing a little, so the perigee
; lies behind, low in the upper atmosphere (below 80 km). Each perigee pass through the air
; takes energy away: the apoapsis falls pass after pass (1000, then about 750, then 400 km),
; the perigee with it, until the rocket comes down.
;
; How: the gravity turn of the library (programs/lib/guidance.asm): every 0.1 s, from the
; telemetry, pitch from the local vertical theta = 90° * (h / 80 km)^0.3 in the plane through
; the launch site and its local north, thrust = 4 g * mass; engine off when the apoapsis
; reaches 1000 km, then halt: the rocket flies on.

        call guide_set_plane        ; on the pad: the ascent plane, through the local north
        fset f0, 1000.0
        call guide_ascent           ; until the apoapsis is 1000 km; engine off
        halt                        ; the rocket coasts on; the air at perigee does the rest

        include "guidance.asm"
