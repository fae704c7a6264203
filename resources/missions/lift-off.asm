; lift-off — starter. The engine is commanded over the bus: code CMD_THRUST, value in MN.
; The rocket weighs about 10 t × 9.81 m/s² ≈ 0.098 MN: the thrust must be more than that.
; The maximum is 0.5 MN.
        set r2, CMD_THRUST  ; which command
        fset f2, 0.0        ; TODO: how many MN? 0 leaves the engine off
        cmd r2, f2          ; send it
        halt                ; the program may stop: the engine keeps its setting
