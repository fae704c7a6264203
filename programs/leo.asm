; leo.asm — a guided ascent to a low Earth orbit (scenario "earth").
;
; What it does: climbs out of the atmosphere on a pitch program, coasts to the apoapsis and
; circularises there, ending in an orbit of about 250 km with its perigee above 180 km.
;
; How: every 0.1 s it works out where the thrust should point from the telemetry alone, no
; timetable (the gravity turn checked as a point mass in docs/design.md, section 7.2):
;   - pitch from the local vertical: theta = 90° * (h / 80 km)^0.3, horizontal above 80 km;
;   - the turn stays in the plane through the launch site and its local north (an eastward
;     launch, inclination = launch latitude);
;   - thrust = 4 g * mass, so the acceleration never exceeds 4 g;
;   - engine off when the apoapsis reaches 250 km; coast until the radial speed turns negative;
;   - then burn horizontally until the periapsis is within 30 km of the apoapsis.
; The steering, the pointing and the phases are routines of the library (programs/lib/
; guidance.asm, on vec3.asm and math.asm); docs/isa.md, "Library", lists them.

        call guide_set_plane        ; on the pad: the ascent plane, through the local north
        fset f0, 250.0
        call guide_ascent           ; the gravity turn until the apoapsis is 250 km; engine off
        call guide_coast_to_apoapsis
        fset f0, 30.0
        call guide_circularise      ; until the periapsis is within 30 km of the apoapsis
        halt                        ; in orbit; the rocket flies on

        include "guidance.asm"
