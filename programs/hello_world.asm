; hello_world.asm — copy the string "Hello world" byte by byte to address 256, terminating zero
; included: Listing 5.3 of the paper OFS grew from. Run it with `ofs-cli exec hello_world.asm
; --dump 256:12` and read the text back.
        set r0, msg         ; where the string is
        set r1, 256         ; where it goes
        set r3, 1           ; step
        vxor r4, r4         ; r4 = 0: the byte that ends the string
loop:   bld r2, r0          ; r2 = byte at r0
        bst r1, r2          ; ... stored at r1
        add r0, r3
        add r1, r3
        cmp r2, r4
        jnz loop            ; until the zero has been copied
        halt
msg:    db Hello world
