; guidance.asm — steering a rocket from its telemetry: the building blocks of leo.asm,
; orbital.asm and deorbit.asm, and the flight phases they share.
;
; Calling convention (every library file): arguments in r0-r3 / f0-f3, results in r0 / f0;
; a routine may clobber r0-r7 and f0-f7 and preserves everything else (r8-r15, f8-f15, the
; memory outside its own data and its destination). `call NAME`; it returns with `ret`.
; Vectors are three doubles in memory (vec3.asm), passed by address.
; Costs are instructions executed, call and ret included; the VM runs 400 a tick (4 ms) at
; the default clock, so a guidance cycle of about 900 takes three ticks.
;
; The ascent plane: guide_set_plane, on the pad, stores N, the launch site's local north, as
; the plane's normal. Steering in the plane through the site and N is an eastward launch
; (inclination = the site's latitude); "ahead" is N x up, horizontal, in that plane.
; Pointing: the rotation that takes the thrust axis d onto the target t is about d x t by the
; angle between them; for small angles it is d x t itself, split into rotations about X, Y
; and Z (in degrees). Each cycle corrects what the last one left, so the errors of the
; small-angle split do not add up.
        include "vec3.asm"          ; and math.asm

; guide_up: the vector at r0 = the unit vector up, from the planet's centre to the rocket.
; Cost 205.
guide_up:
        set r1, TM_POS_X
        jmp vec3_normalize          ; tail call

; guide_set_plane: N = the local north here, (Y - uy u) / |Y - uy u|, kept as the plane's
; normal for guide_ahead and guide_pitch. Call it on the pad. Cost 437.
guide_set_plane:
        set r0, guide.up
        call guide_up
        set r0, guide.up
        call vec3_load              ; f1..f3 = u
        fset f0, 0.0
        fsub f0, f2                 ; -uy
        fmul f1, f0
        fmul f3, f0
        fmul f2, f0
        fset f4, 1.0
        fadd f2, f4                 ; 1 - uy^2
        set r0, guide.normal
        call vec3_store
        set r0, guide.normal
        set r1, guide.normal
        jmp vec3_normalize

; guide_ahead: the vector at r0 = N x up, the horizontal direction of flight in the ascent
; plane (east on the pad); guide.up is left holding up. Cost 259.
guide_ahead:
        push r0
        set r0, guide.up
        call guide_up
        pop r0
        set r1, guide.normal
        set r2, guide.up
        jmp vec3_cross

; guide_pitch: the vector at r0 = cos(f0) up + sin(f0) ahead: the direction f0 radians from
; the vertical, towards ahead. Cost 448.
guide_pitch:
        push r0
        call sincos
        fpush f0                    ; sin
        fpush f1                    ; cos
        set r0, guide.ahead
        call guide_ahead
        fpop f0
        set r0, guide.up
        set r1, guide.up
        call vec3_scale
        fpop f0
        set r0, guide.ahead
        set r1, guide.ahead
        call vec3_scale
        pop r0
        set r1, guide.up
        set r2, guide.ahead
        jmp vec3_add

; guide_point: turn the thrust axis d (TM_DIR_*) toward the unit vector at r0, with the
; rotation commands from r1 on (CMD_ROT_X, or CMD_GYRO_X for the gyroscopes): about X, Y and
; Z by the components of d x t in degrees, each skipped when below 0.01°. Cost 138, and 4
; a command.
guide_point:
        push r1
        push r0
        set r0, TM_DIR_X
        fld f1, r0
        set r0, TM_DIR_Y
        fld f2, r0
        set r0, TM_DIR_Z
        fld f3, r0
        set r0, guide.dir
        call vec3_store
        set r0, guide.turn
        set r1, guide.dir
        pop r2
        call vec3_cross             ; d x t
        set r0, guide.turn
        set r1, guide.turn
        fset f0, 57.29577951308232  ; degrees per radian
        call vec3_scale
        set r0, guide.turn
        call vec3_load
        pop r2
        fmov f0, f1
        call guide.turn_about
        fmov f0, f2
        call guide.turn_about
        fmov f0, f3
        jmp guide.turn_about
; cmd r2, f0 unless |f0| < 0.01°; then r2 names the next axis. Keeps f1-f3.
guide.turn_about:
        fset f4, 0.01
        fcmp f0, f4
        jnc guide.turn_cmd
        fset f4, -0.01
        fcmp f4, f0
        jc guide.turn_next
guide.turn_cmd:
        cmd r2, f0
guide.turn_next:
        set r3, 1
        add r2, r3
        ret

; guide_throttle: keep the acceleration at most f0 m/s². As the tank empties the limit falls;
; throttle down to 99% of it whenever the thrust is above it (so the acceleration stays
; between 99% and 100% of the limit, with a command per 1% instead of one per cycle), and
; light the engine when it is off. Cost 16 (21 with a command).
guide_throttle:
        set r0, TM_MASS
        fld f1, r0
        fmul f1, f0
        fset f2, 0.001
        fmul f1, f2                 ; the thrust limit, MN (t * m/s² = kN)
        set r0, TM_THRUST
        fld f2, r0
        fset f3, 0.0
        fcmp f3, f2
        jnc guide.throttle_set      ; the engine is off: light it
        fcmp f1, f2
        jnc guide.throttle_done     ; at or below the limit
guide.throttle_set:
        fset f2, 0.99
        fmul f1, f2
        set r0, CMD_THRUST
        cmd r0, f1
guide.throttle_done:
        ret

; guide_engine_off: thrust 0. Cost 5.
guide_engine_off:
        set r0, CMD_THRUST
        fset f0, 0.0
        cmd r0, f0
        ret

; guide_at_least: r0 = 1 when the double at r0 >= the double at r1, else 0.
; guide_at_most: r0 = 1 when the double at r0 <= the double at r1, else 0. Cost 7-8.
guide_at_least:
        fld f0, r0
        fld f1, r1
        jmp guide.ge
guide_at_most:
        fld f1, r0
        fld f0, r1
guide.ge:                           ; r0 = (f0 >= f1)
        set r0, 1
        fcmp f0, f1
        jnc guide.ge_done
        set r0, 0
guide.ge_done:
        ret

; guide_fly: a flight phase. Every f0 ms it calls the routine at r0 (a guidance cycle:
; steer, throttle), and every tick in between the routine at r1, until that one returns
; r0 = 1. Both follow the calling convention; guide_fly keeps its own state in memory.
; Cost: the two routines' plus 11 a cycle and 13 a poll.
guide_fly:
        set r2, guide.cycle
        st r2, r0
        set r2, guide.done
        st r2, r1
        set r2, guide.period
        fst r2, f0
guide.fly_cycle:
        set r0, guide.cycle
        call guide.indirect
        set r0, TM_TIMESTAMP
        fld f0, r0
        set r1, guide.period
        fld f1, r1
        fadd f0, f1
        set r1, guide.next
        fst r1, f0                  ; the next cycle's time
guide.fly_poll:
        set r0, guide.done
        call guide.indirect
        set r1, 0
        cmp r0, r1
        jnz guide.fly_end
        set r0, TM_TIMESTAMP
        fld f0, r0
        set r1, guide.next
        fld f1, r1
        fcmp f0, f1
        jc guide.fly_poll           ; not yet time for the next cycle
        jmp guide.fly_cycle
guide.fly_end:
        ret
; Calls the routine whose address is the word at r0 (call itself takes only a label): the
; routine's ret comes back to guide.indirect's caller.
guide.indirect:
        ld r0, r0
        jmpr r0

; guide_wait: let f0 ms of flight time pass. Cost 7, and 3 a poll.
guide_wait:
        set r0, TM_TIMESTAMP
        fld f1, r0
        fadd f0, f1
guide.wait_poll:
        fld f1, r0
        fcmp f1, f0
        jc guide.wait_poll
        ret

; ---------------------------------------------------------------------------------------------
; The phases of an ascent to orbit (docs/design.md, section 7.2, checked them as a point mass).

; guide_ascent: the gravity turn, until the apoapsis reaches f0 km; then the engine is off.
; Every 0.1 s: pitch from the vertical theta = 90° (h / 80 km)^0.3 (horizontal above 80 km)
; toward ahead, thrust for 4 g at most. Cost about 900 a cycle.
guide_ascent:
        set r0, guide.goal
        fst r0, f0
        set r0, guide.ascent_cycle
        set r1, guide.apoapsis_reached
        fset f0, 100.0
        call guide_fly
        jmp guide_engine_off
guide.ascent_cycle:
        set r0, TM_ALTITUDE
        fld f0, r0
        fset f1, 80.0
        fdiv f0, f1                 ; x = h / 80 km
        fset f1, 1.0
        fcmp f0, f1
        jc guide.ascent_low
        fmov f0, f1                 ; above 80 km: horizontal
guide.ascent_low:
        fset f1, 0.0
        fcmp f1, f0
        jc guide.ascent_pow         ; x > 0
        fset f0, 0.0                ; on the ground: straight up
        jmp guide.ascent_angle
guide.ascent_pow:
        fset f1, 0.3
        call pow
guide.ascent_angle:
        fset f1, 1.5707963267948966
        fmul f0, f1                 ; theta, radians
        set r0, guide.target
        call guide_pitch
        call guide.steer
        jmp guide_full_thrust
guide.apoapsis_reached:
        set r0, TM_APOGEE
        set r1, guide.goal
        jmp guide_at_least

; guide_coast_to_apoapsis: coast until the radial speed turns negative, holding the thrust
; axis horizontal ahead for the burn there (a correction every 2 s).
guide_coast_to_apoapsis:
        set r0, guide.hold_ahead
        set r1, guide.descending
        fset f0, 2000.0
        jmp guide_fly
guide.hold_ahead:
        set r0, guide.target
        call guide_ahead
guide.steer:                        ; point at guide.target with the thrust-vector rotations
        set r0, guide.target
        set r1, CMD_ROT_X
        jmp guide_point
guide.descending:
        set r0, TM_VSPEED
        set r1, guide.zero
        jmp guide_at_most

; guide_circularise: thrust horizontally ahead at 4 g at most until the periapsis is within
; f0 km of the apoapsis; then the engine is off.
guide_circularise:
        set r0, guide.goal
        fst r0, f0
        set r0, guide.burn_ahead
        set r1, guide.circular
        fset f0, 100.0
        call guide_fly
        jmp guide_engine_off
guide.burn_ahead:
        call guide.hold_ahead
guide_full_thrust:
        set r0, guide.max_accel
        fld f0, r0
        jmp guide_throttle
guide.circular:                     ; r0 = 1 when periapsis >= apoapsis - goal
        set r0, TM_APOGEE
        fld f1, r0
        set r1, guide.goal
        fld f2, r1
        fsub f1, f2
        set r0, TM_PERIGEE
        fld f0, r0
        jmp guide.ge

; ---------------------------------------------------------------------------------------------
guide.max_accel: dd 39.2266         ; m/s²: 4 g, the ascent's limit
guide.zero:    dd 0.0
guide.period:  dd 100.0             ; ms between guidance cycles
guide.next:    dd 0.0               ; TM_TIMESTAMP of the next one
guide.goal:    dd 0.0               ; the phase's threshold
guide.cycle:   dw 0                 ; the phase's routines
guide.done:    dw 0
guide.normal:  dd 0.0, 0.0, 0.0     ; N, the ascent plane's normal
guide.up:      dd 0.0, 0.0, 0.0
guide.ahead:   dd 0.0, 0.0, 0.0
guide.target:  dd 0.0, 0.0, 0.0
guide.dir:     dd 0.0, 0.0, 0.0
guide.turn:    dd 0.0, 0.0, 0.0
