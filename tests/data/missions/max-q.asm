; max-q — reference solution: full thrust, throttled back while the dynamic pressure is high.
        set r0, TM_QBAR
        set r1, TM_ALTITUDE
        set r2, CMD_THRUST
        fset f3, 0.3        ; MN, full
        fset f4, 0.12       ; MN, throttled: still more than the weight
        fset f5, 25.0       ; kPa: throttle back above this, 5 below the limit
        fset f6, 100.0      ; km
        cmd r2, f3
        set r3, 0           ; 1 while throttled
        set r4, 1
loop:   fld f0, r1
        fcmp f0, f6
        jnc done            ; above 100 km
        fld f0, r0
        fcmp f0, f5
        jc low              ; qbar below 25 kPa
        cmp r3, r4
        jz loop             ; already throttled
        cmd r2, f4
        set r3, 1
        jmp loop
low:    cmp r3, r4
        jnz loop            ; already at full thrust
        cmd r2, f3
        set r3, 0
        jmp loop
done:   fset f0, 0.0
        cmd r2, f0
        halt
