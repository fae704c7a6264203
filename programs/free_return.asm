; free_return.asm — round the Moon and back with one burn (scenario "moon-free-return"; eight
; and a half days: run it as it is, the scenario's time limit is 900,000 s, or in the window at
; the highest warp).
;
; What it does: the trans-lunar injection of moon.asm, to a higher apogee. In the
; moon-free-return scenario the rocket circles the Earth 200 km up, in the plane of the Moon's
; orbit, with the Moon 119.1° ahead. The burn stretches the orbit until its apogee reaches
; 412,000 km, beyond the Moon's distance (384,400): the rocket crosses the Moon's orbit a
; little ahead of the Moon and passes 15,500 km from it (the event "perilune"). Passing in
; front of the Moon, the rocket is slowed by its pull, in the Earth's frame, and turned round:
; it falls back, and 8.65 days after the burn it enters the Earth's air at 11 km/s, with no
; burn after the first. That is a free return: Apollo 8 flew out on one, so that had its
; engine failed at the Moon the crew would still have come home.
;
; moon.asm burns to 370,000 km with the Moon 117° ahead: it passes behind the Moon, which
; speeds it up and throws it out of its Earth orbit instead.

        set r2, CMD_THRUST
        fset f2, 0.5                ; MN: full thrust
        cmd r2, f2
        set r1, TM_APOGEE
        fset f1, 412000.0           ; km
burn:   fld f0, r1
        fcmp f0, f1
        jc burn                     ; until the apogee reaches 412,000 km
        fset f2, 0.0
        cmd r2, f2                  ; engine off
        halt                        ; the rocket coasts round the Moon and back
