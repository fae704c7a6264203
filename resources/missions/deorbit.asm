; deorbit — starter. You are in a 400 km circular orbit (scenario leo-400), nose forward
; (along the velocity). To come down, slow down: point the engine backwards and burn until
; the perigee (TM_PERIGEE, km) is deep in the air; the air does the rest.
        set r3, CMD_ROT_Y
        fset f3, 180.0      ; turn round: the thrust axis now points against the motion
        cmd r3, f3
        ; TODO: CMD_THRUST on, wait in a loop until TM_PERIGEE is below about 30 km, then off.
        halt
