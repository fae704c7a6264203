; first-orbit — starter. Straight up and down again: to stay up you must go sideways, fast
; (about 7.8 km/s at 200 km), not only high. The plan that works, step by step:
;   1. climb, and pitch the thrust axis over from vertical as you go (CMD_ROT_X a little at a
;      time, or by the altitude: the higher, the more horizontal);
;   2. cut the engine once TM_APOGEE (the top of the orbit you are on) is about 250 km;
;   3. coast up to the apogee (TM_VSPEED turns from positive to negative there);
;   4. burn horizontally until TM_PERIGEE (the orbit's lowest point) is above 150 km.
; programs/leo.asm does all of it: read it once you have tried.
        set r1, TM_APOGEE
        set r2, CMD_THRUST
        fset f2, 0.3        ; MN
        cmd r2, f2
        fset f1, 250.0      ; km
climb:  fld f0, r1          ; TODO: pitch over while climbing (step 1)
        fcmp f0, f1
        jc climb
        fset f2, 0.0
        cmd r2, f2          ; step 2 done: now steps 3 and 4
        halt
