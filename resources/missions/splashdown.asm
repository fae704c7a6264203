; splashdown — starter. A sounding-rocket flight that tilts its thrust axis 10 degrees at
; 1.5 km: it comes down some 270 km away. Tilt it more to land farther (TM_DOWNRANGE says
; how far from the launch site the point below the rocket is, km).
        set r1, TM_ALTITUDE
        set r2, CMD_THRUST
        fset f2, 0.3        ; MN
        cmd r2, f2
        fset f1, 1.5        ; km: tilt here, clear of the pad
climb:  fld f0, r1
        fcmp f0, f1
        jc climb
        set r3, CMD_ROT_X
        fset f3, 10.0       ; TODO: the tilt, degrees
        cmd r3, f3
        fset f1, 100.0      ; km: engine off in space
coast:  fld f0, r1
        fcmp f0, f1
        jc coast
        fset f2, 0.0
        cmd r2, f2
        halt
