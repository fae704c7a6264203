; vec3.asm — vectors of three doubles in memory: x at the address, y at +8, z at +16.
;
; Calling convention (every library file): arguments in r0-r3 / f0-f3, results in r0 / f0;
; a routine may clobber r0-r7 and f0-f7 and preserves everything else (r8-r15, f8-f15, the
; memory outside its own data and its destination). `call NAME`; it returns with `ret`.
; Vectors are passed by address: r0 is the destination where there is one, then the operands.
; A destination may be one of the operands (vec3_add r0 = r1 = v adds in place).
; Costs are instructions executed, call and ret included (tests/vm/test_library.cpp).
; vec3_norm and vec3_normalize call math.asm's sqrt:
        include "math.asm"

; vec3_load: f1, f2, f3 = the vector at r0 (three results: the one exception to "f0").
; Clobbers r7. Cost 9.
vec3_load:
        fld f1, r0
        set r7, 8
        add r0, r7
        fld f2, r0
        add r0, r7
        fld f3, r0
        ret

; vec3_store: the vector at r0 = f1, f2, f3. Clobbers r7. Cost 9.
vec3_store:
        fst r0, f1
        set r7, 8
        add r0, r7
        fst r0, f2
        add r0, r7
        fst r0, f3
        ret

; vec3_dot: f0 = a . b = (ax bx + ay by) + az bz, with r0 = &a, r1 = &b. Cost 32.
vec3_dot:
        mov r2, r1
        mov r1, r0
        call vec3.load_pair
        fmov f0, f1
        fmul f0, f4
        fmul f2, f5
        fadd f0, f2
        fmul f3, f6
        fadd f0, f3
        ret

; vec3_cross: the vector at r0 = a x b, with r1 = &a, r2 = &b. Cost 48.
vec3_cross:
        mov r3, r0
        call vec3.load_pair
        fmov f0, f2
        fmul f0, f6
        fmov f7, f3
        fmul f7, f5
        fsub f0, f7                 ; ay bz - az by
        fmul f3, f4
        fmov f7, f1
        fmul f7, f6
        fsub f3, f7                 ; az bx - ax bz
        fmul f1, f5
        fmul f2, f4
        fsub f1, f2                 ; ax by - ay bx
        fmov f2, f3
        fmov f3, f1
        fmov f1, f0
        mov r0, r3
        jmp vec3_store              ; tail call

; f1..f3 = the vector at r1, f4..f6 = the one at r2. Clobbers r0, r7.
vec3.load_pair:
        mov r0, r2
        call vec3_load
        fmov f4, f1
        fmov f5, f2
        fmov f6, f3
        mov r0, r1
        jmp vec3_load

; vec3_scale: the vector at r0 = f0 * (the vector at r1). Cost 23.
vec3_scale:
        mov r3, r0
        mov r0, r1
        call vec3_load
        fmul f1, f0
        fmul f2, f0
        fmul f3, f0
        mov r0, r3
        jmp vec3_store

; vec3_add: the vector at r0 = a + b; vec3_sub: a - b; r1 = &a, r2 = &b. Cost 41 (sub 40).
vec3_add:
        set r4, 0
        jmp vec3.add_sub
vec3_sub:
        set r4, 1
vec3.add_sub:
        mov r3, r0
        call vec3.load_pair
        set r5, 0
        cmp r4, r5
        jnz vec3.sub
        fadd f1, f4
        fadd f2, f5
        fadd f3, f6
        mov r0, r3
        jmp vec3_store
vec3.sub:
        fsub f1, f4
        fsub f2, f5
        fsub f3, f6
        mov r0, r3
        jmp vec3_store

; vec3_norm: f0 = |a| = sqrt(a . a), with r0 = &a (no scaling: |a| above 1e154 overflows).
; Clobbers r0-r7, f1-f7. Cost at most 177.
vec3_norm:
        mov r1, r0
        call vec3_dot
        jmp sqrt

; vec3_normalize: the vector at r0 = a / |a| and f0 = |a|, with r1 = &a. The zero vector
; stays zero (f0 = 0). Clobbers r0-r7, f1-f7. Cost at most 205.
vec3_normalize:
        push r0
        push r1
        mov r0, r1
        call vec3_norm
        pop r0
        call vec3_load
        pop r0
        fset f4, 0.0
        fcmp f0, f4
        jz vec3_store               ; the zero vector: a copy of it
        fdiv f1, f0
        fdiv f2, f0
        fdiv f3, f0
        jmp vec3_store
