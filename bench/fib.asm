; The call-heavy speed figure (bench/vm_vs_lua.sh): recursive fib(27) with call/ret/push/pop,
; the same function as bench/fib.lua (local function fib(n) if n < 2 then return n end
; return fib(n-1) + fib(n-2) end). 635,621 calls, 4,767,170 instructions; r0 = 196418 at the halt.
        set r14, 1
        set r15, 2
        set r0, 27
        call fib
        halt
; r0 = fib(r0); clobbers r1, keeps r14 = 1 and r15 = 2
fib:    cmp r0, r15
        jc done                 ; n < 2: fib(n) = n
        push r0
        sub r0, r14
        call fib                ; r0 = fib(n-1)
        pop r1                  ; n
        push r0
        mov r0, r1
        sub r0, r15
        call fib                ; r0 = fib(n-2)
        pop r1                  ; fib(n-1)
        add r0, r1
done:   ret
