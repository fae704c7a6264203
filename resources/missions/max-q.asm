; max-q — starter. Full thrust all the way up: the rocket reaches space, but low in the
; thick air it goes so fast that the dynamic pressure (TM_QBAR, kPa) passes 30 kPa.
; Watch TM_QBAR in the loop and throttle back (a smaller CMD_THRUST) while it is high.
        set r1, TM_ALTITUDE
        set r2, CMD_THRUST
        fset f2, 0.3        ; MN
        cmd r2, f2
        fset f1, 100.0      ; km
climb:  fld f0, r1
        ; TODO: read TM_QBAR here and command less thrust while it is above about 25 kPa,
        ; full thrust again once it has fallen (send a command only when it changes).
        fcmp f0, f1
        jc climb
        fset f2, 0.0
        cmd r2, f2
        halt
