; leo2.asm — a two-stage ascent to a 200 km orbit (scenario "earth-2stage", the ofs-2 rocket).
;
; What it does: the gravity turn of leo.asm (programs/lib/guidance.asm) on the first stage;
; when a stage's tank is dry and a stage is left above it, CMD_STAGE releases it, and the
; next guidance cycle lights the upper stage's engine (guide_throttle lights an engine that is
; off). Then it coasts to the apoapsis and circularises there, ending in an orbit of about
; 200 km with its perigee above 180 km and most of the upper stage's tank still full.
; The released first stage falls back on its own: its impact is an event of the flight.

        call guide_set_plane        ; on the pad: the ascent plane, through the local north
        fset f0, 200.0
        set r0, guide.goal
        fst r0, f0
        set r0, ascent_cycle
        set r1, guide.apoapsis_reached
        fset f0, 100.0
        call guide_fly              ; the gravity turn until the apoapsis is 200 km
        call guide_engine_off
        call guide_coast_to_apoapsis
        fset f0, 20.0
        set r0, guide.goal
        fst r0, f0
        set r0, circularise_cycle
        set r1, guide.circular
        fset f0, 100.0
        call guide_fly              ; until the periapsis is within 20 km of the apoapsis
        call guide_engine_off
        halt                        ; in orbit; the rocket flies on

; Each guidance cycle: stage first if the tank is dry, then the phase's own cycle.
ascent_cycle:
        call stage_when_dry
        jmp guide.ascent_cycle
circularise_cycle:
        call stage_when_dry
        jmp guide.burn_ahead

; stage_when_dry: CMD_STAGE when the propellant reads 0 and the active stage is the first
; (TM_STAGE 1). Cost 11 (13 with the command).
stage_when_dry:
        set r0, TM_PROPELLANT
        fld f0, r0
        fset f1, 0.0
        fcmp f1, f0
        jc stage.done               ; propellant left
        set r0, TM_STAGE
        fld f0, r0
        fset f1, 1.5
        fcmp f0, f1
        jnc stage.done              ; already on the upper stage
        set r0, CMD_STAGE
        cmd r0, f0
stage.done:
        ret

        include "guidance.asm"
