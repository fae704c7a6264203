; booster-landing — starter. The booster falls from 3 km at 150 m/s, its engine off. Light
; the engine in time and throttle it so that it touches down slower than 5 m/s, upright.
; Full thrust (0.08 MN on 3.5 t) brakes it at about 13 m/s² once gravity is taken off.
        set r0, TM_ALTITUDE
        fset f1, 0.3        ; TODO: 300 m is far too late at 190 m/s: when must it start?
wait:   fld f0, r0
        fcmp f1, f0
        jc wait             ; while 0.3 km < the altitude
        set r1, CMD_THRUST
        fset f2, 0.08       ; full thrust, MN: it never cuts back either
        cmd r1, f2
        halt
