; The call-heavy loop of bench/vm_vs_lua.sh: recursive fib(27) (bench/fib.asm's routine), 20
; times over, against bench/fib_loop.lua. 12.7 million calls, so a process's start-up (some
; 10 ms) no longer weighs as it does on one fib(27). r0 = 196418 at the halt.
        set r14, 1
        set r15, 2
        set r13, 20             ; repetitions left
again:  set r0, 27
        call fib
        sub r13, r14
        set r12, 0
        cmp r12, r13
        jc again                ; 0 < left: once more
        halt
include "fib_routine.asm"
