; hello_console.asm — the flight computer's first words, on the console. `out` prints the text
; at an address (up to its zero byte), `outi` an integer register, `outf` a float register; a
; newline byte (\n) ends the line, and each line gets the simulated time it was printed at.
; Press F5 and read the Console dock, or run `ofs-cli exec programs/hello_console.asm`.
        set r0, hello
        out r0                  ; "Hello, world!" and its newline: one line
        set r1, 3               ; the countdown
        set r2, 1
        vxor r3, r3             ; 0, to compare with
count:  set r0, tminus
        out r0                  ; "T minus " ...
        outi r1                 ; ... 3, 2, 1 ...
        set r0, newline
        out r0                  ; ... and the line ends
        sub r1, r2
        cmp r1, r3
        ja count                ; while r1 > 0
        set r0, pi
        out r0                  ; "pi is about " ...
        fset f0, 3.141592653589793
        outf f0                 ; ... the shortest text that reads back the same double
        set r0, newline
        out r0
        halt
hello:  db "Hello, world!\n"
tminus: db "T minus "
pi:     db "pi is about "
newline: db "\n"
