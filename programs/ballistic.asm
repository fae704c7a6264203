; ballistic.asm — a sounding-rocket flight: Listing 9.1 of the paper OFS grew from.
; Waits 1 s on the pad, lights the engine, tilts the thrust axis 10 degrees at 1.5 km,
; shuts the engine down above 100 km and halts; the rocket coasts up and falls back.
; Telemetry is read by address, as in the paper (65432 = timestamp ms, 65440 = altitude km).
        set r0, 65432       ; address of the timestamp
        set r1, 65440       ; address of the altitude
        fset f1, 1000.0     ; lift-off time, ms
wait:   fld f0, r0
        fcmp f0, f1
        jc wait             ; until t >= 1 s
        set r2, 1           ; thrust command
        fset f2, 0.3        ; MN
        cmd r2, f2
        fset f1, 1.5        ; tilt altitude, km
climb:  fld f0, r1
        fcmp f0, f1
        jc climb
        set r2, 2           ; rotate about X
        fset f2, 10.0       ; degrees
        cmd r2, f2
        fset f1, 100.0      ; cut-off altitude, km
coast:  fld f0, r1
        fcmp f0, f1
        jc coast
        set r2, 1
        fset f2, 0.0
        cmd r2, f2          ; engine off
        halt
