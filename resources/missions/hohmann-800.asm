; hohmann-800 — starter. From 400 km to 800 km the cheap way (a Hohmann transfer): a burn
; forward raises the far side of the orbit (TM_APOGEE) to 800 km; half an orbit later, at
; that apogee, a second burn forward raises the near side (TM_PERIGEE) to 800 km too.
; This program does the first burn only.
        set r0, TM_APOGEE
        set r2, CMD_THRUST
        fset f5, 0.05       ; MN: a gentle burn is easy to stop at the right moment
        fset f6, 0.0
        fset f1, 800.0      ; km
        cmd r2, f5
raise:  fld f0, r0
        fcmp f0, f1
        jc raise            ; until the apogee reaches 800 km
        cmd r2, f6
        ; TODO: coast to the apogee (TM_VSPEED turns negative there), turn round 180 degrees
        ; (CMD_ROT_Y: the motion there is opposite to the start's), and burn until
        ; TM_PERIGEE is within a few km of 800.
        halt
