; circular-250 — starter: programs/leo.asm as shipped. It reaches a 250 x 220 km orbit:
; the perigee is 30 km too low. Find where it decides the orbit is circular enough (the
; margin it gives guide_circularise, in km) and make it finish the job.
;
        call guide_set_plane        ; on the pad: the ascent plane, through the local north
        fset f0, 250.0
        call guide_ascent           ; the gravity turn until the apoapsis is 250 km; engine off
        call guide_coast_to_apoapsis
        fset f0, 30.0
        call guide_circularise      ; until the periapsis is within 30 km of the apoapsis
        halt                        ; in orbit; the rocket flies on

        include "guidance.asm"
