; hohmann-800 — reference solution: the two burns of a Hohmann transfer, 400 km to 800 km.
        set r0, TM_APOGEE
        set r1, TM_PERIGEE
        set r2, CMD_THRUST
        set r4, TM_VSPEED
        set r5, TM_ALTITUDE
        fset f5, 0.05       ; MN: 5 m/s² on 10 t, easy to stop at the right moment
        fset f6, 0.0
        fset f1, 800.0      ; km
        cmd r2, f5
raise:  fld f0, r0
        fcmp f0, f1
        jc raise            ; burn 1: until the apogee reaches 800 km
        cmd r2, f6
        fset f1, 600.0
high:   fld f0, r5
        fcmp f0, f1
        jc high             ; well on the way up
        set r3, CMD_ROT_Y
        fset f3, 180.0
        cmd r3, f3          ; at the apogee the motion is opposite to the start's
        fset f1, 0.0
top:    fld f0, r4
        fcmp f0, f1
        jnc top             ; climbing until the apogee
        cmd r2, f5
        fset f1, 797.0
round:  fld f0, r1
        fcmp f0, f1
        jc round            ; burn 2: until the perigee is 797 km
        cmd r2, f6
        halt
