; The call-heavy speed figure (bench/vm_vs_lua.sh): recursive fib(27) with call/ret/push/pop,
; the same function as bench/fib.lua (local function fib(n) if n < 2 then return n end
; return fib(n-1) + fib(n-2) end). 635,621 calls, 5,084,968 instructions; r0 = 196418 at the halt.
        set r14, 1
        set r15, 2
        set r0, 27
        call fib
        halt
include "fib_routine.asm"
