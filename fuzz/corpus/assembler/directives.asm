set r0, 1
loop: add r0, r0
jmp loop
db "x;y"
equ K, 5
org 300
dw K, loop
dd 1.5e3
