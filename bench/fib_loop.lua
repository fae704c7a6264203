-- The call-heavy loop of bench/vm_vs_lua.sh: the same recursive fib(27) as bench/fib_loop.asm,
-- 20 times over.
local function fib(n)
  if n < 2 then return n end
  return fib(n - 1) + fib(n - 2)
end
local r
for _ = 1, 20 do r = fib(27) end
print(r)
