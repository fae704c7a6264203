; math.asm — elementary functions in double precision, in the flight computer's own code.
;
; Deterministic: only the VM's IEEE operations (+ - * /, compares) and bit moves through
; memory, so every run on every host gives the same bits. The polynomials and the splits of
; pi/2 and ln 2 are the published coefficients of Sun's fdlibm (freely distributable).
;
; Calling convention (every library file): arguments in r0-r3 / f0-f3, results in r0 / f0;
; a routine may clobber r0-r7 and f0-f7 and preserves everything else (r8-r15, f8-f15, the
; memory outside its own data). `call NAME` and the routine returns with `ret`.
; Include it at the end of a program, after its last instruction:  include "math.asm"
;
; Accuracy (measured against the host's long double on >= 10,000 points a function, see
; tests/vm/test_library.cpp): sqrt is correctly rounded; the others are within 1e-12
; relative or 1e-15 absolute over the ranges given in each header.
; Cost: instructions executed, call and ret included (the VM runs 400 a tick at 100 kHz).

; ---------------------------------------------------------------------------------------------
; sqrt: f0 = sqrt(f0), correctly rounded, all doubles. sqrt(-0) = -0, sqrt(+inf) = +inf,
; sqrt(x < 0) = NaN, sqrt(NaN) = NaN. Clobbers r0-r7, f1-f7. Cost at most 146.
; How: x = m * 4^j with m in [1, 4); four Newton steps from a linear start give y within an
; ulp of sqrt(m); Tuckerman's test, with exact products (Dekker), picks the right neighbour.
sqrt:   fset f1, 0.0
        fcmp f0, f1
        jz sqrt.done                ; +-0
        jc math.nan                 ; x < 0
        fcmp f0, f0
        jnz sqrt.done               ; NaN
        fset f1, inf
        fcmp f0, f1
        jz sqrt.done                ; +inf
        set r0, 0                   ; the result's exponent correction
        fset f1, 2.2250738585072014e-308
        fcmp f0, f1
        jnc sqrt.normal
        fset f1, 0x1p108            ; a subnormal: scale up by 4^54 first
        fmul f0, f1
        set r0, -54
sqrt.normal:
        set r6, math.lo
        set r7, math.hi
        fst r6, f0
        ld r1, r7                   ; the high word
        mov r2, r1
        set r3, 20
        vshr r2, r3                 ; E, the biased exponent
        set r3, 1
        vand r3, r2                 ; E & 1
        set r5, 1024
        sub r5, r3                  ; m's exponent: 1023 for an odd E, 1024 for an even one
        sub r2, r5
        set r3, 2046
        add r2, r3
        set r3, 1
        vshr r2, r3                 ; (E - m's exponent) / 2 + 1023
        add r2, r0                  ; R: the result's exponent field
        set r3, 0x000FFFFF
        vand r1, r3
        set r3, 20
        vshl r5, r3
        vor r1, r5
        st r7, r1
        fld f0, r6                  ; m in [1, 4), kept at math.lo for sqrt.cmp
        fset f1, 0.34314575050761980  ; y0 = b*(2 + m): within 3% of sqrt(m)
        fset f2, 2.0
        fadd f2, f0
        fmul f1, f2
        fset f7, 0.5
        fmov f2, f0
        fdiv f2, f1
        fadd f1, f2
        fmul f1, f7                 ; y = (y + m/y) / 2: 3e-2 -> 4e-4
        fmov f2, f0
        fdiv f2, f1
        fadd f1, f2
        fmul f1, f7                 ; -> 1e-7
        fmov f2, f0
        fdiv f2, f1
        fadd f1, f2
        fmul f1, f7                 ; -> 5e-15
        fmov f2, f0
        fdiv f2, f1
        fadd f1, f2
        fmul f1, f7                 ; -> an ulp
        ; y is right iff y(y - u) < m <= y(y + u), u = 2^-52 the spacing in [1, 2).
        fset f4, 0x1p-52
        fadd f4, f1
        call sqrt.cmp
        jnc sqrt.not_up             ; m <= y(y + u)
        fset f4, 0x1p-52
        fadd f1, f4
        jmp sqrt.scale
sqrt.not_up:
        fset f4, -0x1p-52
        fadd f4, f1
        call sqrt.cmp
        jc sqrt.scale               ; m > y(y - u): y is right
        fset f4, 0x1p-52
        fsub f1, f4
sqrt.scale:
        fst r6, f1                  ; y in [1, 2): put R in its exponent field
        ld r1, r7
        set r3, 0x000FFFFF
        vand r1, r3
        set r3, 20
        vshl r2, r3
        vor r1, r2
        st r7, r1
        fld f0, r6
sqrt.done:
        ret
; CF set iff m (at r6) > y * b exactly, for y = f1, b = f4 in [1, 2]: p + e = y*b (Dekker's
; product; Veltkamp's split by 2^27 + 1), and m - p is exact (Sterbenz). Keeps f1, r0-r7.
sqrt.cmp:
        fmov f0, f1
        fmul f0, f4                 ; p
        fset f6, 134217729.0
        fmov f2, f1
        fmul f2, f6
        fmov f3, f2
        fsub f3, f1
        fsub f2, f3                 ; yh
        fmov f3, f1
        fsub f3, f2                 ; yl
        fmov f5, f4
        fmul f5, f6
        fmov f7, f5
        fsub f7, f4
        fsub f5, f7                 ; bh
        fsub f4, f5                 ; bl
        fmov f7, f2
        fmul f7, f5
        fsub f7, f0                 ; yh*bh - p
        fmov f6, f2
        fmul f6, f4
        fadd f7, f6                 ; + yh*bl
        fmov f6, f3
        fmul f6, f5
        fadd f7, f6                 ; + yl*bh
        fmov f6, f3
        fmul f6, f4
        fadd f7, f6                 ; + yl*bl: e
        fld f6, r6
        fsub f6, f0                 ; m - p
        fcmp f7, f6                 ; e < m - p?
        ret

; ---------------------------------------------------------------------------------------------
; sin: f0 = sin(f0). cos: f0 = cos(f0). Within tolerance for |x| <= 1.6e6 (2^20 * pi/2);
; NaN beyond that, and for +-inf and NaN. sin(-0) = -0. Clobbers r0-r7, f1-f7.
; Cost at most 127 (cos, tan 129). sincos: f0 = sin, f1 = cos of the same f0, for the cost of
; one. tan: f0 = tan(f0) = sin/cos, same range.
; How: Cody-Waite reduction x = n*pi/2 + r with pi/2 in three 33-bit parts (exact products for
; |n| < 2^20), r carried as r + rlo; fdlibm's kernels on [-pi/4, pi/4]; the quadrant n mod 4.
sin:    jmp sincos                  ; sincos leaves sin in f0
cos:    call sincos
        fmov f0, f1
        ret
tan:    call sincos
        fdiv f0, f1
        ret
sincos: fcmp f0, f0
        jnz sincos.nan              ; NaN
        fset f1, 1647099.3291652855 ; 2^20 * pi/2
        fcmp f0, f1
        jnc sincos.nan
        fset f1, -1647099.3291652855
        fcmp f1, f0
        jnc sincos.nan
        call sincos.reduce          ; f0 + f1 = r, r0 = n mod 4
        call sincos.kernels         ; f2 = sin r, f3 = cos r
        set r1, 1
        cmp r0, r1
        jz sincos.q1
        set r1, 2
        cmp r0, r1
        jz sincos.q2
        set r1, 3
        cmp r0, r1
        jz sincos.q3
        fmov f0, f2                 ; n = 0: (sin r, cos r)
        fmov f1, f3
        ret
sincos.q1:
        fmov f0, f3                 ; (cos r, -sin r)
        fset f1, -1.0
        fmul f1, f2
        ret
sincos.q2:
        fset f1, -1.0
        fmov f0, f2
        fmul f0, f1                 ; (-sin r, -cos r)
        fmul f1, f3
        ret
sincos.q3:
        fset f0, -1.0
        fmul f0, f3                 ; (-cos r, sin r)
        fmov f1, f2
        ret
sincos.nan:
        fset f0, nan
        fset f1, nan
        ret
; f0 = x, |x| < 2^20 pi/2 -> f0 + f1 = x - n*pi/2 (|f0| <= pi/4), r0 = n mod 4.
sincos.reduce:
        fset f1, 0.0
        set r0, 0
        fset f2, 0.78539816339744828
        fcmp f2, f0
        jc sincos.far               ; x > pi/4
        fset f2, -0.78539816339744828
        fcmp f0, f2
        jnc sincos.near             ; x >= -pi/4: nothing to reduce
sincos.far:
        fset f2, 0.63661977236758138 ; 2/pi
        fmul f2, f0
        fset f3, 6755399441055744.0 ; 1.5 * 2^52: the sum rounds to an integer
        fadd f2, f3
        set r6, math.lo
        fst r6, f2
        ld r0, r6                   ; n, two's complement in the low word
        fsub f2, f3                 ; n as a double
        fset f3, 1.57079632673412561417 ; pio2_1
        fmul f3, f2
        fsub f0, f3                 ; t = x - n*pio2_1, exact
        fset f4, 6.07710050630396597660e-11 ; pio2_2
        fmul f4, f2
        fmov f5, f0
        fsub f0, f4                 ; r = t - n*pio2_2
        fsub f5, f0
        fsub f5, f4                 ; what that subtraction lost
        fset f1, 2.02226624879595063154e-21 ; pio2_2t
        fmul f1, f2
        fsub f1, f5                 ; w = n*pio2_2t - lost
        fset f4, 2.02226624871116645580e-21 ; pio2_3
        fmul f4, f2
        fmov f5, f0
        fsub f0, f4                 ; r = r - n*pio2_3
        fsub f5, f0
        fsub f5, f4
        fset f1, 8.47842766036889956997e-32 ; pio2_3t
        fmul f1, f2
        fsub f1, f5                 ; w = n*pio2_3t - lost
        fmov f3, f0
        fsub f3, f1                 ; y0 = r - w
        fsub f0, f3
        fsub f0, f1                 ; y1 = (r - y0) - w
        fmov f1, f0
        fmov f0, f3
        set r1, 3
        vand r0, r1
sincos.near:
        ret
; f0 + f1 = r, |r| <= pi/4 -> f2 = sin r, f3 = cos r (fdlibm's __kernel_sin, __kernel_cos).
sincos.kernels:
        fmov f4, f0
        fmul f4, f0                 ; z = r^2
        fmov f5, f4
        fmul f5, f0                 ; v = z*r
        fset f6, 1.58969099521155010221e-10
        fmul f6, f4
        fset f7, -2.50507602534068634195e-08
        fadd f6, f7
        fmul f6, f4
        fset f7, 2.75573137070700676789e-06
        fadd f6, f7
        fmul f6, f4
        fset f7, -1.98412698298579493134e-04
        fadd f6, f7
        fmul f6, f4
        fset f7, 8.33333333332248946124e-03
        fadd f6, f7                 ; S2 + z(S3 + z(S4 + z(S5 + z S6)))
        ; sin = r - ((z*(rlo/2 - v*poly) - rlo) - v*S1)
        fmul f6, f5
        fset f7, 0.5
        fmul f7, f1
        fsub f7, f6
        fmul f7, f4
        fsub f7, f1
        fset f6, -1.66666666666666324348e-01
        fmul f6, f5
        fsub f7, f6
        fmov f2, f0
        fsub f2, f7
        ; cos = 1 - (z/2 - (z*poly - r*rlo))
        fset f6, -1.13596475577881948265e-11
        fmul f6, f4
        fset f7, 2.08757232129817482790e-09
        fadd f6, f7
        fmul f6, f4
        fset f7, -2.75573143513906633035e-07
        fadd f6, f7
        fmul f6, f4
        fset f7, 2.48015872894767294178e-05
        fadd f6, f7
        fmul f6, f4
        fset f7, -1.38888888888741095749e-03
        fadd f6, f7
        fmul f6, f4
        fset f7, 4.16666666666666019037e-02
        fadd f6, f7
        fmul f6, f4
        fmul f6, f4                 ; z*poly
        fmov f7, f0
        fmul f7, f1
        fsub f6, f7
        fset f3, 0.5
        fmul f3, f4
        fsub f3, f6
        fset f6, 1.0
        fsub f6, f3
        fmov f3, f6
        ret

; ---------------------------------------------------------------------------------------------
; atan: f0 = atan(f0), all doubles: atan(+-inf) = +-pi/2, atan(-0) = -0, NaN -> NaN.
; Clobbers r5-r6, f1-f7. Cost at most 88.
; How: fdlibm's reduction to |t| < 7/16 around atan(0.5), atan(1), atan(1.5) or atan(inf),
; and its degree-22 odd polynomial in two halves.
atan:   fcmp f0, f0
        jnz atan.done               ; NaN
        set r5, 0
        fset f1, 0.0
        fcmp f0, f1
        jnc atan.abs                ; x >= 0 (and -0)
        fset f1, -1.0
        fmul f0, f1
        set r5, 1                   ; negative: atan is odd
atan.abs:
        fset f1, 0x1p66
        fcmp f0, f1
        jnc atan.inf
        fset f1, 0x1p-29
        fcmp f0, f1
        jc atan.sign                ; tiny: atan x = x
        fset f6, 0.0                ; atan of the reduction point, in two parts
        fset f7, 0.0
        fset f1, 0.4375
        fcmp f0, f1
        jc atan.poly
        fset f1, 0.6875
        fcmp f0, f1
        jnc atan.r1
        fmov f1, f0                 ; 7/16 <= x < 11/16: t = (2x - 1)/(2 + x)
        fadd f1, f0
        fset f2, 1.0
        fsub f1, f2
        fset f2, 2.0
        fadd f2, f0
        fdiv f1, f2
        fmov f0, f1
        fset f6, 4.63647609000806093515e-01
        fset f7, 2.26987774529616870924e-17
        jmp atan.poly
atan.r1:
        fset f1, 1.1875
        fcmp f0, f1
        jnc atan.r2
        fmov f1, f0                 ; 11/16 <= x < 19/16: t = (x - 1)/(x + 1)
        fset f2, 1.0
        fsub f1, f2
        fadd f0, f2
        fdiv f1, f0
        fmov f0, f1
        fset f6, 7.85398163397448278999e-01
        fset f7, 3.06161699786838301793e-17
        jmp atan.poly
atan.r2:
        fset f1, 2.4375
        fcmp f0, f1
        jnc atan.r3
        fmov f1, f0                 ; 19/16 <= x < 39/16: t = (x - 1.5)/(1 + 1.5x)
        fset f2, 1.5
        fsub f1, f2
        fmul f0, f2
        fset f2, 1.0
        fadd f0, f2
        fdiv f1, f0
        fmov f0, f1
        fset f6, 9.82793723247329054082e-01
        fset f7, 1.39033110312309984516e-17
        jmp atan.poly
atan.r3:
        fset f1, -1.0               ; x >= 39/16: t = -1/x
        fdiv f1, f0
        fmov f0, f1
        fset f6, 1.57079632679489655800e+00
        fset f7, 6.12323399573676603587e-17
atan.poly:
        fmov f1, f0
        fmul f1, f0                 ; z = t^2
        fset f3, 1.62858201153657823623e-02
        fmov f2, f1
        fmul f2, f1                 ; w = z^2
        fmul f3, f2
        fset f4, 4.97687799461593236017e-02
        fadd f3, f4
        fmul f3, f2
        fset f4, 6.66107313738753120669e-02
        fadd f3, f4
        fmul f3, f2
        fset f4, 9.09088713343650656196e-02
        fadd f3, f4
        fmul f3, f2
        fset f4, 1.42857142725034663711e-01
        fadd f3, f4
        fmul f3, f2
        fset f4, 3.33333333333329318027e-01
        fadd f3, f4
        fmul f3, f1                 ; s1
        fset f4, -3.65315727442169155270e-02
        fmul f4, f2
        fset f5, -5.83357013379057348645e-02
        fadd f4, f5
        fmul f4, f2
        fset f5, -7.69187620504482999495e-02
        fadd f4, f5
        fmul f4, f2
        fset f5, -1.11111104054623557880e-01
        fadd f4, f5
        fmul f4, f2
        fset f5, -1.99999999998764832476e-01
        fadd f4, f5
        fmul f4, f2                 ; s2
        fadd f3, f4
        fmul f3, f0                 ; t*(s1 + s2)
        fsub f3, f7
        fsub f3, f0
        fsub f6, f3                 ; atan = hi - ((t*(s1 + s2) - lo) - t)
        fmov f0, f6
atan.sign:
        set r6, 0
        cmp r5, r6
        jz atan.done
        fset f1, -1.0
        fmul f0, f1
atan.done:
        ret
atan.inf:
        fset f0, 1.5707963267948966
        jmp atan.sign

; ---------------------------------------------------------------------------------------------
; atan2: f0 = atan2(f0 = y, f1 = x), the angle of (x, y) in [-pi, pi], as C's atan2 for the
; zeros, infinities and NaN (atan2(+-0, -0) = +-pi, atan2(+-0, +0) = +-0). Clobbers r0-r7,
; f1-f7. Cost at most 140.
atan2:  fcmp f0, f0
        jnz atan2.done              ; y NaN
        fcmp f1, f1
        jnz atan2.x                 ; x NaN
        set r6, math.lo
        set r7, math.hi
        fst r6, f0
        ld r2, r7
        fst r6, f1
        ld r3, r7
        set r4, 31
        vshr r2, r4                 ; sign of y
        vshr r3, r4                 ; sign of x
        mov r0, r3
        add r0, r3
        add r0, r2                  ; m = 2 sign(x) + sign(y)
        fmov f3, f1                 ; |x|
        fset f2, 0.0
        fcmp f3, f2
        jnc atan2.ax
        fset f2, -1.0
        fmul f3, f2
atan2.ax:
        fmov f4, f0                 ; |y|
        fset f2, 0.0
        fcmp f4, f2
        jnc atan2.ay
        fset f2, -1.0
        fmul f4, f2
atan2.ay:
        fset f2, 0.0
        fset f0, 0.0
        fcmp f4, f2
        jz atan2.quadrant           ; y = +-0: z = 0
        fset f0, 1.5707963267948966
        fcmp f3, f2
        jz atan2.vertical           ; x = +-0: +-pi/2
        fset f2, inf
        fcmp f3, f2
        jz atan2.xinf
        fcmp f4, f2
        jz atan2.vertical           ; y = +-inf, x finite
        fmov f0, f4
        fdiv f0, f3
        push r0
        call atan                   ; z = atan(|y/x|)
        pop r0
        jmp atan2.quadrant
atan2.xinf:
        fset f0, 0.0
        fcmp f4, f2
        jnz atan2.quadrant          ; x = +-inf, y finite: z = 0
        fset f0, 0.78539816339744828
        jmp atan2.quadrant          ; both infinite: z = pi/4
atan2.vertical:
        set r1, 1
        vand r0, r1                 ; as if x > 0
atan2.quadrant:                     ; m = 0: z, 1: -z, 2: pi - (z - pi_lo), 3: (z - pi_lo) - pi
        set r1, 2
        cmp r0, r1
        jnc atan2.left
        set r1, 0
        cmp r0, r1
        jz atan2.done
        fset f1, -1.0
        fmul f0, f1
        ret
atan2.left:
        fset f1, 1.2246467991473531772e-16
        fsub f0, f1
        fset f1, 3.14159265358979311600
        set r1, 2
        cmp r0, r1
        jnz atan2.q3
        fsub f1, f0
        fmov f0, f1
        ret
atan2.q3:
        fsub f0, f1
        ret
atan2.x:
        fmov f0, f1
atan2.done:
        ret

; ---------------------------------------------------------------------------------------------
; asin: f0 = asin(f0) = atan2(x, sqrt((1 - x)(1 + x))), in [-pi/2, pi/2]; NaN for |x| > 1.
; acos: f0 = acos(f0) = atan2(sqrt((1 - x)(1 + x)), x), in [0, pi]; NaN for |x| > 1.
; Both: all of [-1, 1]. Clobbers r0-r7, f1-f7. Cost at most 290 (acos 292).
asin:   fpush f0
        call asin.root
        fmov f1, f0
        fpop f0
        jmp atan2                   ; tail call: atan2 returns to our caller
acos:   fpush f0
        call asin.root
        fpop f1
        jmp atan2                   ; tail call: atan2(sqrt(1 - x^2), x)
asin.root:                          ; f0 = sqrt((1 - f0)(1 + f0))
        fset f1, 1.0
        fset f2, 1.0
        fsub f1, f0
        fadd f2, f0
        fmul f1, f2
        fmov f0, f1
        jmp sqrt

; ---------------------------------------------------------------------------------------------
; exp: f0 = e^f0, all doubles: +inf above 709.78, +0 below -745.13, exp(-inf) = 0, NaN -> NaN.
; Within tolerance for results above 1e-300 (below, subnormal results round twice).
; Clobbers r0-r7, f1-f7. Cost at most 66.
; How: x = k ln2 + r, |r| <= ln2/2, ln2 in two parts (k*ln2_hi exact); fdlibm's rational
; form of e^r; 2^k added into the exponent field through memory.
exp:    fcmp f0, f0
        jnz exp.done                ; NaN
        fset f1, 709.782712893383973096
        fcmp f1, f0
        jc exp.inf                  ; overflow
        fset f1, -745.13321910194110842
        fcmp f0, f1
        jc exp.zero                 ; underflow
        fset f1, 1.44269504088896338700 ; 1/ln2
        fmul f1, f0
        fset f2, 6755399441055744.0
        fadd f1, f2
        set r6, math.lo
        fst r6, f1
        ld r0, r6                   ; k = round(x / ln2)
        fsub f1, f2
        fset f2, 6.93147180369123816490e-01 ; ln2_hi
        fmul f2, f1
        fsub f0, f2                 ; hi = x - k ln2_hi, exact
        fset f3, 1.90821492927058770002e-10 ; ln2_lo
        fmul f3, f1                 ; lo = k ln2_lo
        fmov f4, f0
        fsub f4, f3                 ; r = hi - lo
        fmov f5, f4
        fmul f5, f4                 ; t = r^2
        fset f6, 4.13813679705723846039e-08
        fmul f6, f5
        fset f7, -1.65339022054652515390e-06
        fadd f6, f7
        fmul f6, f5
        fset f7, 6.61375632143793436117e-05
        fadd f6, f7
        fmul f6, f5
        fset f7, -2.77777777770155933842e-03
        fadd f6, f7
        fmul f6, f5
        fset f7, 1.66666666666666019037e-01
        fadd f6, f7
        fmul f6, f5
        fmov f7, f4
        fsub f7, f6                 ; c = r - t(P1 + t(P2 + ...))
        fmul f4, f7                 ; r c
        fset f6, 2.0
        fsub f6, f7
        fdiv f4, f6                 ; r c / (2 - c)
        fsub f3, f4
        fsub f3, f0
        fset f0, 1.0
        fsub f0, f3                 ; e^r = 1 - ((lo - r c/(2 - c)) - hi)
        set r1, -1021
        cmp r0, r1
        jc exp.tiny
        set r1, 20
        vshl r0, r1
        fst r6, f0
        set r7, math.hi
        ld r1, r7
        add r1, r0                  ; e^r * 2^k: k added to the exponent field
        st r7, r1
        fld f0, r6
        ret
exp.tiny:                           ; k < -1021: 2^(k + 1000), then times 2^-1000
        set r1, 1000
        add r0, r1
        set r1, 20
        vshl r0, r1
        fst r6, f0
        set r7, math.hi
        ld r1, r7
        add r1, r0
        st r7, r1
        fld f0, r6
        fset f1, 0x1p-1000
        fmul f0, f1
        ret
exp.inf:
        fset f0, inf
        ret
exp.zero:
        fset f0, 0.0
exp.done:
        ret

; ---------------------------------------------------------------------------------------------
; ln: f0 = ln(f0), the natural logarithm, all doubles: ln(+-0) = -inf, ln(x < 0) = NaN,
; ln(+inf) = +inf, NaN -> NaN. Clobbers r0-r7, f1-f7. Cost at most 95.
; How: x = 2^k (1 + f), sqrt(2)/2 <= 1 + f < sqrt(2); ln(1 + f) = 2 atanh(f/(2 + f)) with
; fdlibm's polynomial; k ln2 in two parts.
ln:     fcmp f0, f0
        jnz ln.done                 ; NaN
        fset f1, 0.0
        fcmp f0, f1
        jz ln.minf
        jc math.nan                 ; x < 0
        fset f1, inf
        fcmp f0, f1
        jz ln.done                  ; +inf
        set r0, 0                   ; k
        fset f1, 2.2250738585072014e-308
        fcmp f0, f1
        jnc ln.normal
        fset f1, 0x1p54             ; subnormal: scale up
        fmul f0, f1
        set r0, -54
ln.normal:
        set r6, math.lo
        set r7, math.hi
        fst r6, f0
        ld r1, r7                   ; hx
        mov r2, r1
        set r3, 20
        vshr r2, r3
        add r0, r2
        set r3, 1023
        sub r0, r3                  ; k += E - 1023
        set r3, 0x000FFFFF
        vand r1, r3
        set r2, 0x95F64
        add r2, r1
        set r3, 0x100000
        vand r2, r3                 ; 0x100000 when the mantissa >= sqrt(2): halve it
        set r3, 0x3FF00000
        mov r4, r2
        vxor r4, r3
        vor r4, r1
        st r7, r4
        fld f0, r6                  ; 1 + f
        set r3, 20
        vshr r2, r3
        add r0, r2                  ; and count it in k
        fset f1, 1.0
        fsub f0, f1                 ; f
        set r3, 0x80000000          ; k as a double: 0x43300000:(k ^ 2^31) is 2^52 + 2^31 + k
        vxor r0, r3
        st r6, r0
        set r3, 0x43300000
        st r7, r3
        fld f7, r6
        fset f1, 4503601774854144.0
        fsub f7, f1                 ; dk
        fset f1, 2.0
        fadd f1, f0
        fmov f2, f0
        fdiv f2, f1                 ; s = f/(2 + f)
        fmov f3, f2
        fmul f3, f2                 ; z = s^2
        fmov f4, f3
        fmul f4, f3                 ; w = z^2
        fset f5, 1.531383769920937332e-01
        fmul f5, f4
        fset f6, 2.222219843214978396e-01
        fadd f5, f6
        fmul f5, f4
        fset f6, 3.999999999940941908e-01
        fadd f5, f6
        fmul f5, f4                 ; t1 = w(Lg2 + w(Lg4 + w Lg6))
        fset f6, 1.479819860511658591e-01
        fmul f6, f4
        fset f1, 1.818357216161805012e-01
        fadd f6, f1
        fmul f6, f4
        fset f1, 2.857142874366239149e-01
        fadd f6, f1
        fmul f6, f4
        fset f1, 6.666666666666735130e-01
        fadd f6, f1
        fmul f6, f3                 ; t2 = z(Lg1 + w(Lg3 + w(Lg5 + w Lg7)))
        fadd f5, f6                 ; R
        fmov f1, f0
        fmul f1, f0
        fset f6, 0.5
        fmul f1, f6                 ; hfsq = f^2/2
        fadd f5, f1
        fmul f5, f2                 ; s(hfsq + R)
        fset f6, 1.90821492927058770002e-10
        fmul f6, f7
        fadd f5, f6                 ; + dk ln2_lo
        fsub f1, f5
        fsub f1, f0
        fset f0, 6.93147180369123816490e-01
        fmul f0, f7
        fsub f0, f1                 ; dk ln2_hi - ((hfsq - (s(hfsq + R) + dk ln2_lo)) - f)
        ret
ln.minf:
        fset f0, -inf
ln.done:
        ret

; ---------------------------------------------------------------------------------------------
; pow: f0 = f0^f1 (x^y), as C's pow for the zeros, infinities, NaN and negative x (an
; integer y gives the sign of an odd power; any other y NaN). pow(x, 0) = pow(1, y) = 1.
; Within tolerance where |y ln|x|| <= 700 (a finite result above 1e-300). Computed as
; e^(y ln|x|): the error grows with |y ln x|, 2e-13 at worst. Clobbers r0-r7, f1-f7.
; Cost at most 226.
pow:    fset f2, 0.0
        fcmp f1, f2
        jz pow.one                  ; y = +-0
        fset f2, 1.0
        fcmp f0, f2
        jz pow.one                  ; x = 1
        fcmp f0, f0
        jnz pow.done                ; x NaN
        fcmp f1, f1
        jnz pow.y                   ; y NaN
        ; r5: 0 when y is no integer, 1 odd, 2 even; f3 = |y|
        fmov f3, f1
        fset f2, 0.0
        fcmp f3, f2
        jnc pow.ay
        fset f2, -1.0
        fmul f3, f2
pow.ay: set r6, math.lo
        set r5, 2
        fset f2, 0x1p53
        fcmp f3, f2
        jnc pow.parity              ; |y| >= 2^53 (or inf): even
        fset f2, 0x1p52
        fcmp f3, f2
        jc pow.frac
        fst r6, f3                  ; 2^52 <= |y| < 2^53: its last bit is the parity
        ld r0, r6
        jmp pow.bit
pow.frac:
        fmov f4, f3
        fset f2, 6755399441055744.0
        fadd f4, f2
        fst r6, f4
        ld r0, r6
        fsub f4, f2                 ; the nearest integer
        set r5, 0
        fcmp f4, f3
        jnz pow.parity              ; y is no integer
pow.bit:
        set r1, 1
        vand r0, r1
        set r5, 2
        sub r5, r0
pow.parity:
        fset f2, inf
        fcmp f3, f2
        jz pow.yinf
        set r4, 0                   ; 1: negate the result
        fset f2, 0.0
        fcmp f0, f2
        jz pow.x0
        jnc pow.xpos
        set r1, 1                   ; x < 0: an odd power is negative
        cmp r5, r1
        jnz pow.even
        set r4, 1
pow.even:
        fset f2, -1.0
        fmul f0, f2                 ; |x|
        fset f2, inf
        fcmp f0, f2
        jz pow.xpos                 ; -inf: as +inf, signed
        set r1, 0
        cmp r5, r1
        jz math.nan                 ; a negative number to a fractional power
pow.xpos:
        fset f2, inf
        fcmp f0, f2
        jz pow.xinf
        push r4
        fpush f1
        call ln
        fpop f1
        fmul f0, f1                 ; y ln|x|
        call exp
        pop r4
pow.sign:
        set r1, 0
        cmp r4, r1
        jz pow.done
        fset f1, -1.0
        fmul f0, f1
        ret
pow.xinf:                           ; +inf^y: +inf for y > 0, +0 for y < 0
        fset f0, inf
        fset f2, 0.0
        fcmp f1, f2
        jnc pow.sign
        fset f0, 0.0
        jmp pow.sign
pow.x0:                             ; +-0^y: 0 for y > 0, inf for y < 0; an odd y keeps the sign
        set r6, math.lo
        set r7, math.hi
        fst r6, f0
        ld r0, r7
        set r1, 31
        vshr r0, r1                 ; sign of x
        set r1, 1
        cmp r5, r1
        jnz pow.x0_even
        mov r4, r0
pow.x0_even:
        fset f0, 0.0
        fset f2, 0.0
        fcmp f1, f2
        jnc pow.sign
        fset f0, inf
        jmp pow.sign
pow.yinf:                           ; |x| > 1: inf for y = +inf, 0 for -inf; |x| < 1 the reverse
        fset f2, 0.0
        fcmp f0, f2
        jnc pow.ax
        fset f2, -1.0
        fmul f0, f2
pow.ax: fset f2, 1.0
        fcmp f0, f2
        jz pow.one                  ; (-1)^+-inf = 1
        set r0, 0                   ; r0 = 1: the result is inf
        jc pow.below                ; |x| < 1
        set r0, 1
pow.below:
        fset f2, 0.0
        fcmp f1, f2
        jnc pow.yplus
        set r1, 1
        vxor r0, r1                 ; y = -inf: the reverse
pow.yplus:
        fset f0, 0.0
        set r1, 0
        cmp r0, r1
        jz pow.done
        fset f0, inf
        ret
pow.one:
        fset f0, 1.0
        ret
pow.y:  fmov f0, f1
pow.done:
        ret

math.nan:
        fset f0, nan
        ret

; abs: f0 = |f0|. Clobbers f1. Cost 5-7.
abs:    fset f1, 0.0
        fcmp f0, f1
        jnc abs.done
        fset f1, -1.0
        fmul f0, f1
abs.done:
        ret
; min: f0 = the smaller of f0 and f1; max: the larger (either one when one is NaN). Cost 4-5.
min:    fcmp f1, f0
        jnc min.done
        fmov f0, f1
min.done:
        ret
max:    fcmp f0, f1
        jnc max.done
        fmov f0, f1
max.done:
        ret

; The bit moves between f and r registers go through this double.
math.lo: dw 0
math.hi: dw 0
