; canaveral.asm — due east from LC-39A into a low orbit on a turning Earth (scenario
; "earth-rotating").
;
; What it does: the same guided ascent as leo.asm, flown from Cape Canaveral (28.6°N) on an
; Earth that turns: the rocket stands on ground that already moves east at 408 m/s, so a launch
; due east keeps that speed for free. It ends in an orbit of about 250 km with its perigee above
; 180 km and an inclination of 28.6°, the latitude of the pad: a launch due east puts the orbit's
; northernmost point over the site's own latitude, and no launch from here can go lower without
; turning the orbit's plane in flight.
;
; How: the telemetry is inertial (the planet-centred frame that does not turn), and so is the
; guidance of programs/lib/guidance.asm:
;   - on the pad, the ascent plane through the site and its local north: an eastward launch,
;     which is also the way the ground carries the rocket;
;   - pitch from the local vertical: theta = 90° * (h / 80 km)^0.3, horizontal above 80 km;
;   - thrust = 4 g * mass, so the acceleration never exceeds 4 g;
;   - engine off when the apoapsis reaches 250 km; coast until the radial speed turns negative;
;   - then burn horizontally until the periapsis is within 30 km of the apoapsis.
; The 408 m/s the ground gave shows at the end as propellant left over: compare TM_PROPELLANT
; with leo.asm's in "earth" (30°N on a planet that stands still).

        call guide_set_plane        ; on the pad: the ascent plane, through the local north
        fset f0, 250.0
        call guide_ascent           ; the gravity turn until the apoapsis is 250 km; engine off
        call guide_coast_to_apoapsis
        fset f0, 30.0
        call guide_circularise      ; until the periapsis is within 30 km of the apoapsis
        halt                        ; in orbit; the rocket flies on

        include "guidance.asm"
