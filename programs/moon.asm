; moon.asm — from a parking orbit to the Moon (scenario "moon-flyby"; about five days: run it
; with --t-max 420000, or in the window at the highest warp).
;
; What it does: the trans-lunar injection. In the moon-flyby scenario the rocket circles the
; Earth 200 km up, in the plane of the Moon's orbit, with the Moon 117° ahead. A burn along
; the velocity at once stretches the orbit until its apogee nearly reaches the Moon's distance
; (370,000 km; the Moon is at 384,400). The coast out takes about 4.6 days, while the Moon
; moves on some 60°; it arrives where the rocket does, and the rocket flies past about 1,400 km
; above its surface (the event "perilune"). The Moon's pull swings it out into a far wider orbit.
;
; How: the thrust axis already points along the velocity (the scenario says so), and the burn
; is short (45 s, about 3° of the orbit), so the program needs no steering: full thrust, watch
; the apogee (TM_APOGEE) every tick, engine off, halt. TM_MOON_DIST tells how far the Moon is.

        set r2, CMD_THRUST
        fset f2, 0.5                ; MN: full thrust
        cmd r2, f2
        set r1, TM_APOGEE
        fset f1, 370000.0           ; km
burn:   fld f0, r1
        fcmp f0, f1
        jc burn                     ; until the apogee reaches 370,000 km
        fset f2, 0.0
        cmd r2, f2                  ; engine off
        halt                        ; the rocket coasts to the Moon
