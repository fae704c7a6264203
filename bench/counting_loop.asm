; The interpreter speed figure (bench/vm_vs_lua.sh): 10^8 iterations, 4*10^8 instructions,
; the same loop as lua5.4 -e 'local s,i,n=0,0,100000000 while i<n do s=s+i i=i+1 end'.
        set r2, 1
        set r3, 100000000
loop:   add r0, r1
        add r1, r2
        cmp r1, r3
        jc loop
        halt
