; deorbit.asm — into orbit, round, back down (scenario "earth"): the original design's third demo.
;
; What it does: flies leo.asm's guided ascent into a 250 x 220 km orbit, coasts ten minutes,
; turns the rocket round with gyroscope commands (CMD_GYRO_*), brakes until the perigee is
; 40 km up, and re-enters: the air slows it and it comes down about half an orbit later.
;
; How: the ascent, the coast to the apoapsis and the circularisation are leo.asm's, from the
; library (programs/lib/guidance.asm). Then, with its routines:
;   - coast ten minutes;
;   - turn round in 10° steps, pitching down through the nadir: step k points at
;     cos(10k°) ahead - sin(10k°) up, three 0.1 s corrections a step, with the gyroscopes;
;   - burn against the direction of flight at 4 g at most until the perigee is 40 km up.
; Registers: only what the library's calling convention allows (r0-r7, f0-f7); the state of
; the turn lives in the data block at the end.

        call guide_set_plane        ; on the pad: the ascent plane, through the local north
        fset f0, 250.0
        call guide_ascent           ; the gravity turn until the apoapsis is 250 km
        call guide_coast_to_apoapsis
        fset f0, 30.0
        call guide_circularise      ; a 250 x 220 km orbit
        fset f0, 600000.0
        call guide_wait             ; ten minutes in orbit

        set r0, turn_step           ; turn round: a correction every 0.1 s
        set r1, turn_done
        fset f0, 100.0
        call guide_fly
        set r0, brake_step          ; brake until the perigee is in the air
        set r1, brake_done
        fset f0, 100.0
        call guide_fly
        call guide_engine_off
        halt                        ; the air does the rest: re-entry and impact

; One correction of the turn: every third one starts the next step, 10° further.
turn_step:
        set r0, turn_left
        ld r1, r0
        set r2, 0
        cmp r1, r2
        jnz turn_same
        set r2, turn_angle
        fld f0, r2
        fset f1, 0.17453292519943295 ; 10°
        fadd f0, f1
        fst r2, f0
        set r1, 3
turn_same:
        set r2, 1
        sub r1, r2
        st r0, r1
        set r0, turn_angle
        fld f0, r0
        call sincos
        fpush f0                    ; sin
        fpush f1                    ; cos
        set r0, ahead
        call guide_ahead            ; and guide.up = up
        fpop f0
        set r0, ahead
        set r1, ahead
        call vec3_scale             ; cos * ahead
        fpop f0
        set r0, target
        set r1, guide.up
        call vec3_scale             ; sin * up
        set r0, target
        set r1, ahead
        set r2, target
        call vec3_sub
        set r0, target
        set r1, CMD_GYRO_X
        jmp guide_point
; r0 = 1 after the last correction of the 180° step.
turn_done:
        set r0, turn_angle
        set r1, half_turn
        call guide_at_least
        set r2, turn_left
        ld r1, r2
        set r2, 0
        cmp r1, r2
        jz turn_over
        set r0, 0
turn_over:
        ret

; Thrust against the direction of flight, 4 g at most.
brake_step:
        set r0, target
        call guide_ahead
        set r0, target
        set r1, target
        fset f0, -1.0
        call vec3_scale             ; behind
        set r0, target
        set r1, CMD_ROT_X
        call guide_point
        jmp guide_full_thrust
brake_done:
        set r0, TM_PERIGEE
        set r1, entry_perigee
        jmp guide_at_most

        include "guidance.asm"

entry_perigee: dd 40.0              ; km: braking ends when the perigee is this low
half_turn:     dd 3.0543261909900767 ; 175°: the last step's angle is above it
turn_angle:    dd 0.0               ; the current step's angle, radians
turn_left:     dw 0                 ; corrections left in this step
ahead:         dd 0.0, 0.0, 0.0
target:        dd 0.0, 0.0, 0.0
