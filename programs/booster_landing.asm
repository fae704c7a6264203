; booster_landing.asm — the booster-landing mission's reference solution: a PD descent.
;
; The booster starts 3 km up, falling at 150 m/s and drifting 3 m/s east (scenario
; "booster-landing", ground "contact"). Every 20 ms:
;   - up = the unit vector from the planet's centre; v = the velocity in m/s, its vertical
;     part vz = v.up and its drift vh = v - vz up; h = the altitude in metres;
;   - the vertical speed wanted is vd = -(1 + sqrt(2 A (h - 3))), braking at A = 6 m/s² down
;     to 1 m/s at 3 m, and 1 m/s below that;
;   - the acceleration asked of the engine is a = (g + A + Kv (vd - vz)) up - Kh vh (A only
;     above 3 m, where the profile brakes), its
;     horizontal part at most a tenth of the vertical, so the thrust axis stays within 6° of
;     up and comes back up as the drift dies out; the thrust is mass x |a| along a, and the
;     engine is off while a's vertical part is not positive (falling freely costs nothing);
;   - the last metre at 90% of the weight, the thrust axis up: it settles onto the ground at
;     about 1.7 m/s;
;   - on the ground the speed reads exactly 0: engine off, halt.
; Registers: the library may clobber r0-r7 and f0-f7; f8-f12 hold this cycle's state.
cycle:  set r0, TM_TIMESTAMP
        fld f12, r0
        fset f0, 20.0
        fadd f12, f0                ; f12 = when the next cycle starts, ms
        set r0, TM_SPEED
        fld f0, r0
        fset f1, 0.0
        fcmp f0, f1
        jz landed

        set r0, up
        call guide_up               ; up = the unit vector up
        set r0, TM_VEL_X
        fld f1, r0
        set r0, TM_VEL_Y
        fld f2, r0
        set r0, TM_VEL_Z
        fld f3, r0
        set r0, vel
        call vec3_store
        set r0, vel
        set r1, vel
        fset f0, 1000.0
        call vec3_scale             ; vel = v, m/s
        set r0, vel
        set r1, up
        call vec3_dot
        fmov f8, f0                 ; f8 = vz, m/s
        set r0, tmp
        set r1, up
        fmov f0, f8
        call vec3_scale
        set r0, drift
        set r1, vel
        set r2, tmp
        call vec3_sub               ; drift = vh, m/s

        set r0, TM_ALTITUDE
        fld f11, r0
        fset f0, 1000.0
        fmul f11, f0                ; f11 = h, m
        fset f0, 1.0
        fcmp f11, f0
        jc settle                   ; the last metre
        fset f0, -3.0
        fadd f0, f11                ; h - 3: the braking ends 3 m up
        fset f1, 0.0
        fcmp f0, f1
        jnc braking
        fset f0, 0.0
braking:
        fset f1, 12.0               ; 2 A
        fmul f0, f1
        call sqrt
        fset f1, 1.0
        fadd f0, f1
        fset f9, 0.0
        fsub f9, f0                 ; f9 = vd
        fsub f9, f8
        fset f0, 3.0                ; Kv, 1/s
        fmul f9, f0
        fset f0, 9.81
        fadd f9, f0
        fset f0, 3.0
        fcmp f11, f0
        jc no_ff
        fset f0, 6.0                ; the profile's own braking, A, above 3 m
        fadd f9, f0
no_ff:                              ; f9 = a_up, m/s²
        fset f0, 0.0
        fcmp f0, f9
        jnc coast                   ; a_up <= 0

        set r0, drift
        set r1, drift
        fset f0, -0.5               ; Kh, 1/s
        call vec3_scale             ; drift = a_h = -Kh vh
        set r0, drift
        call vec3_norm              ; f0 = |a_h|
        fmov f1, f9
        fset f2, 0.1
        fmul f1, f2                 ; f1 = the most a_h may be
        fcmp f1, f0
        jnc steer                   ; within it
        fdiv f1, f0
        fmov f0, f1
        set r0, drift
        set r1, drift
        call vec3_scale             ; cut down to a tenth of a_up
steer:  set r0, tmp
        set r1, up
        fmov f0, f9
        call vec3_scale
        set r0, accel
        set r1, tmp
        set r2, drift
        call vec3_add               ; accel = a_up up + a_h
        set r0, accel
        set r1, accel
        call vec3_normalize         ; accel = its direction, f0 = |a|
        set r0, TM_MASS
        fld f1, r0
        fmul f0, f1                 ; t m/s² = kN
        fset f1, 0.001
        fmul f0, f1
        fmov f10, f0                ; f10 = thrust, MN
        set r0, accel
        set r1, CMD_ROT_X
        call guide_point
        jmp thrust

coast:  fset f10, 0.0
        jmp point_up
settle: set r0, TM_MASS
        fld f10, r0
        fset f0, 0.0088             ; 90% of g, in MN per tonne
        fmul f10, f0
point_up:
        set r0, up
        set r1, CMD_ROT_X
        call guide_point
thrust: set r1, CMD_THRUST
        cmd r1, f10
        set r0, TM_TIMESTAMP
wait:   fld f0, r0
        fcmp f0, f12
        jc wait
        jmp cycle

landed: set r1, CMD_THRUST
        fset f0, 0.0
        cmd r1, f0
        halt

        include "guidance.asm"

up:     dd 0.0, 0.0, 0.0
vel:    dd 0.0, 0.0, 0.0
drift:  dd 0.0, 0.0, 0.0
tmp:    dd 0.0, 0.0, 0.0
accel:  dd 0.0, 0.0, 0.0
