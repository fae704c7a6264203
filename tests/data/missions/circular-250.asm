; circular-250 — reference solution: programs/leo.asm with a circularising margin of 4 km
; instead of 30.
;
        call guide_set_plane        ; on the pad: the ascent plane, through the local north
        fset f0, 250.0
        call guide_ascent           ; the gravity turn until the apoapsis is 250 km; engine off
        call guide_coast_to_apoapsis
        fset f0, 4.0
        call guide_circularise      ; until the periapsis is within 4 km of the apoapsis
        halt                        ; in orbit; the rocket flies on

        include "guidance.asm"
