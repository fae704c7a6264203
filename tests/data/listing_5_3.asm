; listing_5_3.asm — Listing 5.3 of the paper OFS grew from exactly as printed, typo included:
; line 7 says vxnz where vxor is meant. The assembler must reject it with a hint.
; (programs/hello_world.asm is the corrected listing.)
        set r0, msg         ; where the string is
        set r1, 256         ; where it goes
        set r3, 1           ; step
        vxnz r4, r4         ; r4 = 0: the byte that ends the string
loop:   bld r2, r0          ; r2 = byte at r0
        bst r1, r2          ; ... stored at r1
        add r0, r3
        add r1, r3
        cmp r2, r4
        jnz loop            ; until the zero has been copied
        halt
msg:    db Hello world
