#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Bytes of memory (peak resident set) per byte of source that `ofs-cli asm` needs, on generated
# files at the size limits: a 16 MiB assembly file and a 4 MiB Flight PL/0 file of each shape
# below. The goal is at most 25 (a class of 30 graded one at a time then never needs 1 GB).
#   bench/memory_per_source_byte.sh [OFS_CLI]      default: build/app/ofs-cli
# Needs GNU time (/usr/bin/time -v) and python3. Not a timing test: the figures depend only on
# what the assembler and the compiler keep per line and per byte.
set -euo pipefail
cd "$(dirname "$0")/.."
cli=${1:-build/app/ofs-cli}
[[ -x $cli ]] || { echo "memory_per_source_byte: no $cli (build ofs-cli first)" >&2; exit 3; }
[[ -x /usr/bin/time ]] || { echo "memory_per_source_byte: needs GNU time (/usr/bin/time)" >&2; exit 3; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

python3 - "$work" <<'EOF'
import sys
work = sys.argv[1]
ASM = 16 * 1024 * 1024 - 64   # under ofs-cli's 16 MiB
PL0 = 4 * 1024 * 1024 - 64    # under the compiler's 4 MiB

def fill(name, limit, head, unit, tail):
    """head, then unit(i) while it fits, then tail."""
    out, size, i = [head], len(head) + len(tail), 0
    while True:
        u = unit(i)
        if size + len(u) > limit: break
        out.append(u); size += len(u); i += 1
    out.append(tail)
    open(f"{work}/{name}", "w").write("".join(out))

fill("comments+instructions.asm", ASM, "start:\n",
     lambda i: "; a comment about the next line\n" if i % 2 == 0 else "        add r1, r2\n",
     "        jmp start\n")
fill("short-instructions.asm", ASM, "start:\n", lambda i: "vnot r0\n", "        jmp start\n")
fill("labels.asm", ASM, "", lambda i: "l%07d:\n" % i, "        halt\n")
fill("typos.asm", ASM, "", lambda i: "nop\n", "        halt\n")
fill("comment-lines.asm", ASM, "", lambda i: ";\n", "        halt\n")
fill("empty-lines.asm", ASM, "", lambda i: "\n", "        halt\n")
fill("statements+comments.pl0", PL0, "var x, y;\nbegin\n",
     lambda i: "  x := x + %d; { a comment }\n" % (i % 100) if i % 2 == 0
     else "  // a comment line\n", "  y := 1\nend.\n")
fill("comments.pl0", PL0, "var x;\nbegin\n", lambda i: "  { a comment }\n", "  x := 1\nend.\n")
fill("short-statements.pl0", PL0, "var x;\nbegin\n", lambda i: "x:=1;", "x := 1\nend.\n")
EOF

printf '%-28s %10s %12s %10s\n' file bytes max-rss-KiB rss/byte
worst=0
for f in "$work"/*.asm "$work"/*.pl0; do
  bytes=$(stat -c %s "$f")
  # GNU time's report and ofs-cli's errors both go to the file; only the report is read.
  /usr/bin/time -v "$cli" asm "$f" -o /dev/null >/dev/null 2>"$work/err" || true
  rss=$(awk '/Maximum resident set size/ {print $NF}' "$work/err")
  ratio=$(awk -v r="$rss" -v b="$bytes" 'BEGIN {printf "%.1f", r * 1024 / b}')
  printf '%-28s %10d %12d %10s\n' "$(basename "$f")" "$bytes" "$rss" "$ratio"
  worst=$(awk -v a="$worst" -v b="$ratio" 'BEGIN {print (b > a ? b : a)}')
done
echo "worst: $worst bytes of memory per byte of source (goal: at most 25)"
