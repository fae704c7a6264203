; deorbit — reference solution: turn round, burn until the perigee is 30 km up, coast down.
        set r3, CMD_ROT_Y
        fset f3, 180.0
        cmd r3, f3          ; the thrust axis against the motion
        set r2, CMD_THRUST
        fset f2, 0.5
        cmd r2, f2
        set r0, TM_PERIGEE
        fset f1, 30.0       ; km
burn:   fld f0, r0
        fcmp f0, f1
        jnc burn            ; while the perigee is at or above 30 km
        fset f2, 0.0
        cmd r2, f2
        halt
