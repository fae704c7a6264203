; circular-250 — reference solution: programs/leo.asm with circular_margin 4 km instead of 30.
;
; leo.asm — a guided ascent to a low Earth orbit (scenario "earth").
;
; What it does: climbs out of the atmosphere on a pitch program, coasts to the apoapsis and
; circularises there, ending in an orbit of about 250 km with its perigee above 180 km.
;
; How: every 0.1 s it works out where the thrust should point from the telemetry alone, no
; timetable (the gravity turn checked as a point mass in docs/design.md, section 7.2):
;   - pitch from the local vertical: theta = 90° * (h / 80 km)^0.3, horizontal above 80 km;
;   - the turn stays in the plane through the launch site and its local north (an eastward
;     launch, inclination = launch latitude);
;   - thrust = 4 g * mass, so the acceleration never exceeds 4 g;
;   - engine off when the apoapsis reaches 250 km; coast until the radial speed turns negative;
;   - then burn horizontally until the periapsis is within 30 km of the apoapsis.
; Pointing: the rotation that takes the thrust axis d onto the target t is about d x t by the
; angle between them; for small angles it is d x t itself, split into rotations about X, Y, Z
; (CMD_ROT_*, in degrees). Each cycle corrects what the last one left, so the errors of the
; small-angle split do not add up.
; The VM has no sqrt or trig: sqrt and x^0.3 are Newton iterations, sin/cos Taylor series.
;
; Registers: subroutines return through r15 (jmpr r15) and use f0-f9; r7 holds the rotation
; command family point steers with (CMD_ROT_X or CMD_GYRO_X); the main code keeps
; vectors in f10-f15. Variables live in the data block at the end.

; ---------------------------------------------------------------------------------------------
; On the pad: the plane of the ascent. Its normal N is the launch site's local north:
; N = (Y - uy*u) / |Y - uy*u|, with u the unit vector up.
        set r7, CMD_ROT_X          ; steer with the thrust-vector rotations
        set r15, start1
        jmp unit_position          ; f10..f12 = u
start1: fset f0, 0.0
        fsub f0, f11               ; -uy
        fmov f13, f0
        fmul f13, f10              ; -uy*ux
        fmov f14, f0
        fmul f14, f11
        fset f1, 1.0
        fadd f14, f1               ; 1 - uy*uy
        fmov f15, f0
        fmul f15, f12              ; -uy*uz
        fmov f0, f14               ; |N|^2 = 1 - uy^2
        set r15, start2
        jmp sqrt
start2: fdiv f13, f0
        fdiv f14, f0
        fdiv f15, f0
        set r1, normal
        fst r1, f13
        set r1, normal_y
        fst r1, f14
        set r1, normal_z
        fst r1, f15

; ---------------------------------------------------------------------------------------------
; Ascent: guidance every cycle, the apoapsis watched every tick.
ascent: set r15, asc1
        jmp pitch_target           ; f10..f12 = where the thrust should point
asc1:   set r15, asc2
        jmp point
asc2:   set r15, asc3
        jmp throttle_4g
asc3:   set r15, asc4
        jmp next_cycle
asc4:   set r0, TM_APOGEE
        fld f0, r0
        set r1, apoapsis_target
        fld f1, r1
        fcmp f0, f1
        jnc meco                   ; apoapsis >= 250 km
        set r0, TM_TIMESTAMP
        fld f0, r0
        set r1, next_time
        fld f1, r1
        fcmp f0, f1
        jc asc4                    ; not yet time for the next cycle
        jmp ascent

meco:   set r2, CMD_THRUST
        fset f2, 0.0
        cmd r2, f2
        set r1, cycle_ms
        fset f0, 2000.0            ; coasting: a correction every 2 s is plenty
        fst r1, f0

; ---------------------------------------------------------------------------------------------
; Coast to the apoapsis, pointing the thrust axis horizontally ahead for the burn.
coast:  set r15, coa1
        jmp horizontal_target
coa1:   set r15, coa2
        jmp point
coa2:   set r15, coa3
        jmp next_cycle
coa3:   set r0, TM_VSPEED
        fld f0, r0
        fset f1, 0.0
        fcmp f0, f1
        jbe circ                   ; at the apoapsis: the radial speed turns negative
        set r0, TM_TIMESTAMP
        fld f0, r0
        set r1, next_time
        fld f1, r1
        fcmp f0, f1
        jc coa3
        jmp coast

; ---------------------------------------------------------------------------------------------
; Circularise: horizontal thrust at 4 g until the periapsis is within 30 km of the apoapsis.
circ:   set r1, cycle_ms
        fset f0, 100.0
        fst r1, f0
cir0:   set r15, cir1
        jmp horizontal_target
cir1:   set r15, cir2
        jmp point
cir2:   set r15, cir3
        jmp throttle_4g
cir3:   set r15, cir4
        jmp next_cycle
cir4:   set r0, TM_APOGEE
        fld f0, r0
        set r1, circular_margin
        fld f1, r1
        fsub f0, f1                ; apoapsis - 30 km
        set r0, TM_PERIGEE
        fld f2, r0
        fcmp f2, f0
        jnc orbit                  ; periapsis >= apoapsis - 30 km
        set r0, TM_TIMESTAMP
        fld f0, r0
        set r1, next_time
        fld f1, r1
        fcmp f0, f1
        jc cir4
        jmp cir0

orbit:  set r2, CMD_THRUST
        fset f2, 0.0
        cmd r2, f2
        halt                       ; in orbit; the rocket flies on

; =============================================================================================
; Subroutines. Each returns with jmpr r15.

; next_time = now + cycle_ms
next_cycle:
        set r0, TM_TIMESTAMP
        fld f0, r0
        set r1, cycle_ms
        fld f1, r1
        fadd f0, f1
        set r1, next_time
        fst r1, f0
        jmpr r15

; f10..f12 = unit vector from the planet's centre to the rocket. Uses f0-f5; keeps r14.
unit_position:
        mov r14, r15
        set r0, TM_POS_X
        fld f10, r0
        set r0, TM_POS_Y
        fld f11, r0
        set r0, TM_POS_Z
        fld f12, r0
        fmov f0, f10
        fmul f0, f10
        fmov f1, f11
        fmul f1, f11
        fadd f0, f1
        fmov f1, f12
        fmul f1, f12
        fadd f0, f1                ; |r|^2
        set r15, unit1
        jmp sqrt
unit1:  fdiv f10, f0
        fdiv f11, f0
        fdiv f12, f0
        jmpr r14

; f10..f12 = the horizontal direction ahead, N x u. Uses f0-f9, f13-f15.
horizontal_target:
        mov r13, r15
        set r15, hor1
        jmp unit_position
hor1:   set r15, hor2
        jmp normal_cross_up        ; f13..f15 = N x u
hor2:   fmov f10, f13
        fmov f11, f14
        fmov f12, f15
        jmpr r13

; f13..f15 = N x (f10..f12).
normal_cross_up:
        set r1, normal
        fld f0, r1
        set r1, normal_y
        fld f1, r1
        set r1, normal_z
        fld f2, r1
        fmov f13, f1
        fmul f13, f12
        fmov f3, f2
        fmul f3, f11
        fsub f13, f3               ; Ny*uz - Nz*uy
        fmov f14, f2
        fmul f14, f10
        fmov f3, f0
        fmul f3, f12
        fsub f14, f3               ; Nz*ux - Nx*uz
        fmov f15, f0
        fmul f15, f11
        fmov f3, f1
        fmul f3, f10
        fsub f15, f3               ; Nx*uy - Ny*ux
        jmpr r15

; f10..f12 = cos(theta)*u + sin(theta)*(N x u), theta = 90° * (h / 80 km)^0.3.
pitch_target:
        mov r13, r15
        set r0, TM_ALTITUDE
        fld f0, r0
        fset f1, 80.0
        fdiv f0, f1                ; x = h / 80 km
        fset f1, 1.0
        fcmp f0, f1
        jc pit_low
        fmov f0, f1                ; above 80 km: horizontal
pit_low:
        fset f1, 0.0
        fcmp f1, f0
        jc pit_pow                 ; x > 0
        fset f0, 0.0               ; on the ground: straight up
        jmp pit_angle
pit_pow:
        set r15, pit_angle
        jmp pow03
pit_angle:
        fset f1, 1.5707963267948966
        fmul f0, f1                ; theta, radians
        set r15, pit_trig
        jmp sincos                 ; f0 = sin, f1 = cos
pit_trig:
        set r1, sin_theta
        fst r1, f0
        set r1, cos_theta
        fst r1, f1
        set r15, pit_up
        jmp unit_position          ; f10..f12 = u
pit_up: set r15, pit_ahead
        jmp normal_cross_up        ; f13..f15 = N x u
pit_ahead:
        set r1, sin_theta
        fld f0, r1
        set r1, cos_theta
        fld f1, r1
        fmul f10, f1
        fmul f11, f1
        fmul f12, f1
        fmul f13, f0
        fmul f14, f0
        fmul f15, f0
        fadd f10, f13
        fadd f11, f14
        fadd f12, f15
        jmpr r13

; Turn the thrust axis d (TM_DIR_*) toward the unit vector t = f10..f12: rotate about X, Y
; and Z by the components of d x t, in degrees, skipping those too small to matter. r7 holds
; the X command of the family to use (CMD_ROT_X); Y and Z are the next two codes.
point:  set r0, TM_DIR_X
        fld f0, r0
        set r0, TM_DIR_Y
        fld f1, r0
        set r0, TM_DIR_Z
        fld f2, r0
        fmov f3, f1
        fmul f3, f12
        fmov f4, f2
        fmul f4, f11
        fsub f3, f4                ; dy*tz - dz*ty
        fmov f4, f2
        fmul f4, f10
        fmov f5, f0
        fmul f5, f12
        fsub f4, f5                ; dz*tx - dx*tz
        fmov f5, f0
        fmul f5, f11
        fmov f6, f1
        fmul f6, f10
        fsub f5, f6                ; dx*ty - dy*tx
        fset f6, 57.29577951308232 ; degrees per radian
        fset f7, 0.01              ; smallest turn worth a command, degrees
        fset f8, -0.01
        fmul f3, f6
        fmul f4, f6
        fmul f5, f6
        mov r2, r7                 ; the X command of the family: CMD_ROT_X or CMD_GYRO_X
        set r8, 1
        fmov f9, f3
        set r3, pnt_y
        jmp pnt_send
pnt_y:  add r2, r8                 ; the Y command
        fmov f9, f4
        set r3, pnt_z
        jmp pnt_send
pnt_z:  add r2, r8                 ; the Z command
        fmov f9, f5
        set r3, pnt_end
        jmp pnt_send
pnt_end:
        jmpr r15
; cmd r2, f9 unless |f9| < 0.01°; continues at r3.
pnt_send:
        fcmp f9, f7
        jnc pnt_cmd                ; f9 >= 0.01
        fcmp f8, f9
        jc pnt_skip                ; -0.01 < f9 < 0.01
pnt_cmd:
        cmd r2, f9
pnt_skip:
        jmpr r3

; Keep the acceleration at most 4 g: 4 g0 = 0.0392266 MN per tonne. As the tank empties the
; limit falls; throttle down to 99% of it whenever the thrust is above it (so the acceleration
; stays between 3.96 and 4 g, with one command per 1% instead of one per cycle).
throttle_4g:
        set r0, TM_MASS
        fld f0, r0
        fset f1, 0.0392266
        fmul f0, f1                ; the 4 g thrust
        set r0, TM_THRUST
        fld f1, r0
        fset f2, 0.0
        fcmp f2, f1
        jnc thr_set                ; the engine is off: light it
        fcmp f0, f1
        jnc thr_done               ; at or below the limit
thr_set:
        fset f2, 0.99
        fmul f0, f2
        set r2, CMD_THRUST
        cmd r2, f0
thr_done:
        jmpr r15

; f0 = sqrt(f0), f0 > 0. Newton from (S+1)/2, which is never below the root: the iterates
; fall until they stop falling. Uses f1-f4.
sqrt:   fset f1, 0.5
        fset f2, 1.0
        fmov f3, f0
        fadd f0, f2
        fmul f0, f1
sqr_loop:
        fmov f4, f3
        fdiv f4, f0
        fadd f4, f0
        fmul f4, f1                ; (x + S/x) / 2
        fcmp f4, f0
        jnc sqr_done
        fmov f0, f4
        jmp sqr_loop
sqr_done:
        jmpr r15

; f0 = f0^0.3 for 0 < f0 <= 1: Newton on y^10 = x^3 from y = 1, above the root, so the
; iterates fall until they stop falling (at most 64 steps). Uses f1-f6, r4-r6.
pow03:  fmov f5, f0
        fmul f5, f0
        fmul f5, f0                ; c = x^3
        fset f0, 1.0
        fset f6, 10.0
        set r4, 64
        set r5, 1
        set r6, 0
pow_loop:
        fmov f1, f0
        fmul f1, f0                ; y^2
        fmul f1, f1                ; y^4
        fmul f1, f1                ; y^8
        fmul f1, f0                ; y^9
        fmov f2, f1
        fmul f2, f0                ; y^10
        fsub f2, f5
        fmul f1, f6
        fdiv f2, f1                ; (y^10 - c) / (10 y^9)
        fmov f3, f0
        fsub f3, f2
        fcmp f3, f0
        jnc pow_done
        fmov f0, f3
        sub r4, r5
        cmp r4, r6
        jnz pow_loop
pow_done:
        jmpr r15

; f0 = sin(f0), f1 = cos(f0) for 0 <= f0 <= pi/2: Taylor series to the 11th and 12th power,
; in Horner form. Uses f2-f4.
sincos: fmov f2, f0
        fmul f2, f0                ; x^2
        ; sin x = x (1 - x²/6 (1 - x²/20 (1 - x²/42 (1 - x²/72 (1 - x²/110)))))
        fset f3, 110.0
        fmov f4, f2
        fdiv f4, f3
        fset f3, 1.0
        fsub f3, f4
        fset f4, 72.0
        fmul f3, f2
        fdiv f3, f4
        fset f4, 1.0
        fsub f4, f3
        fset f3, 42.0
        fmul f4, f2
        fdiv f4, f3
        fset f3, 1.0
        fsub f3, f4
        fset f4, 20.0
        fmul f3, f2
        fdiv f3, f4
        fset f4, 1.0
        fsub f4, f3
        fset f3, 6.0
        fmul f4, f2
        fdiv f4, f3
        fset f3, 1.0
        fsub f3, f4
        fmul f3, f0                ; sin x
        ; cos x = 1 - x²/2 (1 - x²/12 (1 - x²/30 (1 - x²/56 (1 - x²/90 (1 - x²/132)))))
        fset f1, 132.0
        fmov f4, f2
        fdiv f4, f1
        fset f1, 1.0
        fsub f1, f4
        fset f4, 90.0
        fmul f1, f2
        fdiv f1, f4
        fset f4, 1.0
        fsub f4, f1
        fset f1, 56.0
        fmul f4, f2
        fdiv f4, f1
        fset f1, 1.0
        fsub f1, f4
        fset f4, 30.0
        fmul f1, f2
        fdiv f1, f4
        fset f4, 1.0
        fsub f4, f1
        fset f1, 12.0
        fmul f4, f2
        fdiv f4, f1
        fset f1, 1.0
        fsub f1, f4
        fset f4, 2.0
        fmul f1, f2
        fdiv f1, f4
        fset f4, 1.0
        fsub f4, f1
        fmov f1, f4                ; cos x
        fmov f0, f3
        jmpr r15

; ---------------------------------------------------------------------------------------------
; Data.
apoapsis_target: dd 250.0      ; km: engine off when the apoapsis reaches it
circular_margin: dd 4.0        ; km: circular enough when periapsis >= apoapsis - this
cycle_ms:        dd 100.0      ; guidance period, ms: 100 under power, 2000 coasting
next_time:       dd 0.0
sin_theta:       dd 0.0
cos_theta:       dd 0.0
normal:          dd 0.0        ; N, the ascent plane's normal (x)
normal_y:        dd 0.0
normal_z:        dd 0.0
