; attitude_hold.asm — steering with the engine's gimbal when the attitude obeys torques
; (scenario "earth-dynamic": ofs-1 with its centre of pressure ahead of its centre of mass, so
; that the air turns it away from its flight path unless the engine holds it).
;
; What it does: climbs on leo.asm's pitch programme, theta = 90° (h / 80 km)^0.3 from the
; local vertical toward the east (straight up on the pad), through max-Q, until the apoapsis
; reaches 250 km; then the engine is off and the program halts.
;
; How: a PD controller on the attitude, every 12 ms (three ticks: its two commands, and the
; occasional thrust command, leave the bus as fast as they come, so none waits in its queue):
;   - the error is e = d x t, the thrust axis d (TM_DIR_*) to the programme's direction t: a
;     rotation about e by about |e| radians takes d onto t;
;   - the gimbal turns the rocket about its body X and Z axes, so e is taken along them:
;     gimbal = KP e - KD rate, in degrees, with the body rates TM_RATE_X and TM_RATE_Z;
;   - the telemetry gives the thrust axis (body Y) but not body X and Z: the program carries
;     body X along itself. On the pad it is the reference attitude's X turned the shortest way
;     onto d (as the engine places the rocket); each cycle it is turned the shortest way from
;     the last d to the new one (the rocket does not roll: no torque acts about its long axis).
; Every 0.1 s the programme's direction is worked out again and the thrust is set to 4 g at
; most (the library's guide_pitch and guide_full_thrust).

        call guide_set_plane        ; on the pad: the ascent plane, through the local north
        call att_init               ; body X on the pad
        call att_guide              ; the first direction; the engine lit
att.loop:
        set r0, TM_TIMESTAMP
        fld f0, r0
        set r1, att.next
        fld f1, r1
        fcmp f0, f1
        jc att.pace                 ; not yet time for the programme
        call att_guide
att.pace:
        set r0, TM_TIMESTAMP
        fld f0, r0
        set r1, att.step_next
        fld f1, r1
        fcmp f0, f1
        jc att.loop                 ; not yet time for a step
        set r2, att.period
        fld f1, r2
        fadd f0, f1
        fst r1, f0
        call att_step
        set r0, TM_APOGEE
        set r1, att.goal
        call guide_at_least
        set r1, 0
        cmp r0, r1
        jz att.loop
        call guide_engine_off
        halt                        ; the apoapsis is 250 km; the rocket coasts on

; att_guide: the programme's direction at this altitude into att.target, the thrust for 4 g,
; and the time of the next update. Cost about 1,470 (pow is most of it).
att_guide:
        set r0, TM_TIMESTAMP
        fld f0, r0
        fset f1, 100.0
        fadd f0, f1
        set r0, att.next
        fst r0, f0
        set r0, TM_ALTITUDE
        fld f0, r0
        fset f1, 80.0
        fdiv f0, f1                 ; x = h / 80 km
        fset f1, 1.0
        fcmp f0, f1
        jc att.guide_low
        fmov f0, f1                 ; above 80 km: horizontal
att.guide_low:
        fset f1, 0.0
        fcmp f1, f0
        jc att.guide_pow            ; x > 0
        fset f0, 0.0                ; on the ground: straight up
        jmp att.guide_angle
att.guide_pow:
        fset f1, 0.3
        call pow
att.guide_angle:
        fset f1, 1.5707963267948966
        fmul f0, f1                 ; theta, radians
        set r0, att.target
        call guide_pitch
        jmp guide_full_thrust       ; tail call

; att_init: d = the thrust axis now, and body X = the reference X turned the shortest way from
; body Y (0, 1, 0) onto d.
att_init:
        call att.read_dir           ; att.d = d
        set r0, att.bx
        set r1, att.x_axis
        call att.copy
        set r0, att.last
        set r1, att.y_axis
        call att.copy
        jmp att.carry               ; tail call: from (0, 1, 0) to d

; att_step: one cycle of the PD controller. Cost 737 with its two commands: it fits its 12 ms
; (1,200 instructions at 100 kHz).
att_step:
        set r0, att.last
        set r1, att.d
        call att.copy               ; the last cycle's d
        call att.read_dir
        call att.carry              ; body X follows d
        set r0, att.bz
        set r1, att.bx
        set r2, att.d
        call vec3_cross             ; body Z = X x Y
        set r0, att.e
        set r1, att.d
        set r2, att.target
        call vec3_cross             ; e = d x t
        set r0, att.e
        set r1, att.bx
        call vec3_dot
        set r0, TM_RATE_X
        fld f1, r0
        set r0, CMD_ROT_X
        call att.command            ; the gimbal about body X
        set r0, att.e
        set r1, att.bz
        call vec3_dot
        set r0, TM_RATE_Z
        fld f1, r0
        set r0, CMD_ROT_Z
        jmp att.command             ; tail call: about body Z

; cmd r0 with KP * f0 (radians, in degrees) - KD * f1 (deg/s).
att.command:
        fset f2, 57.29577951308232
        fmul f0, f2
        set r1, att.kp
        fld f2, r1
        fmul f0, f2
        set r1, att.kd
        fld f2, r1
        fmul f1, f2
        fsub f0, f1
        cmd r0, f0
        ret

; att.d = the thrust axis (TM_DIR_*).
att.read_dir:
        set r0, TM_DIR_X
        fld f1, r0
        set r0, TM_DIR_Y
        fld f2, r0
        set r0, TM_DIR_Z
        fld f3, r0
        set r0, att.d
        jmp vec3_store

; The vector at r0 = the one at r1.
att.copy:
        push r0
        mov r0, r1
        call vec3_load
        pop r0
        jmp vec3_store

; Body X turned the shortest way from a = att.last to b = att.d: for X at right angles to a,
; X - (X.b) / (1 + a.b) (a + b); then made square to b again and of unit length.
att.carry:
        set r0, att.last
        set r1, att.d
        call vec3_dot
        fset f1, 1.0
        fadd f0, f1
        set r0, att.tmp
        fst r0, f0                  ; 1 + a.b
        set r0, att.bx
        set r1, att.d
        call vec3_dot
        set r0, att.tmp
        fld f1, r0
        fdiv f0, f1
        fpush f0                    ; (X.b) / (1 + a.b)
        set r0, att.sum
        set r1, att.last
        set r2, att.d
        call vec3_add
        fpop f0
        set r0, att.sum
        set r1, att.sum
        call vec3_scale
        set r0, att.bx
        set r1, att.bx
        set r2, att.sum
        call vec3_sub
        set r0, att.bx
        set r1, att.d
        call vec3_dot               ; what is left along b
        set r0, att.sum
        set r1, att.d
        call vec3_scale
        set r0, att.bx
        set r1, att.bx
        set r2, att.sum
        call vec3_sub
        set r0, att.bx
        set r1, att.bx
        jmp vec3_normalize          ; tail call

        include "guidance.asm"

; ---------------------------------------------------------------------------------------------
att.kp:     dd 1.2                  ; gimbal degrees per degree of error
att.kd:     dd 0.45                 ; gimbal degrees per degree a second of rate
att.goal:   dd 250.0                ; km: the apoapsis that ends the climb
att.period: dd 12.0                 ; ms between steps
att.step_next: dd 0.0               ; TM_TIMESTAMP of the next step
att.next:   dd 0.0                  ; TM_TIMESTAMP of the next programme update
att.tmp:    dd 0.0
att.x_axis: dd 1.0, 0.0, 0.0
att.y_axis: dd 0.0, 1.0, 0.0
att.target: dd 0.0, 0.0, 0.0        ; the programme's direction
att.d:      dd 0.0, 0.0, 0.0        ; the thrust axis (body Y)
att.last:   dd 0.0, 0.0, 0.0        ; the last cycle's
att.bx:     dd 0.0, 0.0, 0.0        ; body X, carried along
att.bz:     dd 0.0, 0.0, 0.0        ; body Z
att.e:      dd 0.0, 0.0, 0.0        ; the error d x t
att.sum:    dd 0.0, 0.0, 0.0
