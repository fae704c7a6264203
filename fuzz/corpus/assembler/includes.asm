; main file: includes, a repeat, the library, a subroutine
        include "util.asm"
        include "util.asm"
        include "lib/math.asm"
        set r0, 3
        call twice
        push r0
        pop r1
        fpush f0
        fpop f1
        getsp r2
        setsp r2
        halt
=== util.asm
twice:  add r0, r0
        ret
=== lib/math.asm
        include "../prog/util.asm"
square: fmul f0, f0
        ret
=== cycle.asm
        include "cycle.asm"
