; lift-off — reference solution: 0.3 MN is three times the weight.
        set r2, CMD_THRUST
        fset f2, 0.3
        cmd r2, f2
        halt
