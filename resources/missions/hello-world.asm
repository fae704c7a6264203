; hello-world — starter. The computer has no screen: a program "prints" by putting bytes in
; memory. This one copies only the first letter of the message to address 256.
; Your job: repeat the copy for every byte of msg, the zero that ends it included.
; Run it with the mission (ofs-cli run hello-world.asm --mission hello-world) or read the
; memory back with ofs-cli exec hello-world.asm --dump 256:12.
        set r0, msg         ; where the string is
        set r1, 256         ; where it goes
        bld r2, r0          ; r2 = the byte at r0
        bst r1, r2          ; ... stored at r1
        ; TODO: step r0 and r1 on by one (add), and go back to the bld until the byte
        ; you copied was the zero (cmp and jnz).
        halt
msg:    db Hello world
