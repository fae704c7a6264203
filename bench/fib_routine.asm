; The recursive fib routine that bench/fib.asm and bench/fib_loop.asm include: the same function
; as bench/fib.lua (call/ret/push/pop).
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
