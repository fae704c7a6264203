; karman-line — starter. Lights the engine, then shuts it down when the altitude passes a
; limit. As written it stops far too early, and the rocket falls back long before space.
; Read TM_ALTITUDE (km) with fld, compare with fcmp, loop with jc.
        set r1, TM_ALTITUDE
        set r2, CMD_THRUST
        fset f2, 0.3        ; MN: three times the weight
        cmd r2, f2
        fset f1, 5.0        ; TODO: the engine-off altitude, km
climb:  fld f0, r1          ; f0 = altitude now
        fcmp f0, f1
        jc climb            ; below the limit: keep climbing
        fset f2, 0.0
        cmd r2, f2          ; engine off
        halt
