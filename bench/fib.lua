-- The call-heavy speed figure (bench/vm_vs_lua.sh): the same recursive fib(27) as bench/fib.asm.
local function fib(n)
  if n < 2 then return n end
  return fib(n - 1) + fib(n - 2)
end
print(fib(27))
