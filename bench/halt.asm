; Start-up alone (bench/vm_vs_lua.sh): a program that halts at once, against an empty Lua chunk.
        halt
