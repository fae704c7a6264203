#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Puts the licence's SPDX line (GPL-3.0-or-later, see LICENSE) into every source file that lacks
# one: `// SPDX-License-Identifier: GPL-3.0-or-later` as the first line of each .h and .cpp under
# vm/ pl0/ engine/ ide/ app/ tests/ bench/ fuzz/, and `# SPDX-License-Identifier: …` as the first
# line of every CMakeLists.txt and *.cmake, or the line after the shebang of every script (a
# file starting with `#!`). Idempotent: a file whose first line (a script's first two) already
# holds `SPDX-License-Identifier:` is left alone, so a second run changes nothing.
# The files are those git knows or would add (tracked, plus untracked that are not ignored), so
# build folders are never touched. `--check` changes nothing and lists the files that lack it
# (exit status 1 when any does). tests/app/test_licence.cpp holds the tree to this.
set -euo pipefail
cd "$(dirname "$0")/.."

check=0
if [[ ${1:-} == --check ]]; then
  check=1
elif [[ $# -gt 0 ]]; then
  echo "usage: scripts/spdx.sh [--check]" >&2
  exit 2
fi

readonly ID="SPDX-License-Identifier: GPL-3.0-or-later"
missing=0
changed=0

# has_spdx FILE LINES: whether one of FILE's first LINES lines names a licence.
has_spdx() { head -n "$2" -- "$1" | grep -q 'SPDX-License-Identifier:'; }

# add FILE LINE AFTER: insert LINE into FILE after its first AFTER lines (0 or 1), keeping the
# file's mode (sed -i writes a new file with the old one's permissions).
add() {
  local file=$1 line=$2 after=$3
  if [[ $check -eq 1 ]]; then
    echo "$file"
    missing=$((missing + 1))
    return
  fi
  if [[ ! -s $file ]]; then
    printf '%s\n' "$line" >"$file"
  elif [[ $after -eq 0 ]]; then
    sed -i "1i\\$line" -- "$file"
  else
    sed -i "1a\\$line" -- "$file"
  fi
  changed=$((changed + 1))
}

files() { git ls-files --cached --others --exclude-standard -z "$@"; }

# C++ sources of the code folders.
while IFS= read -r -d '' f; do
  [[ -f $f ]] || continue # deleted in the worktree but still in the index
  has_spdx "$f" 1 || add "$f" "// $ID" 0
done < <(files -- 'vm/*.h' 'vm/*.cpp' 'pl0/*.h' 'pl0/*.cpp' 'engine/*.h' 'engine/*.cpp' \
  'ide/*.h' 'ide/*.cpp' 'app/*.h' 'app/*.cpp' 'tests/*.h' 'tests/*.cpp' 'bench/*.h' \
  'bench/*.cpp' 'fuzz/*.h' 'fuzz/*.cpp')

# CMake files: the first line.
while IFS= read -r -d '' f; do
  [[ -f $f ]] || continue
  has_spdx "$f" 1 || add "$f" "# $ID" 0
done < <(files -- 'CMakeLists.txt' '*/CMakeLists.txt' '*.cmake')

# Scripts: any other file that starts with a shebang, the line after it.
while IFS= read -r -d '' f; do
  [[ -f $f ]] || continue
  case $f in *.h | *.cpp | CMakeLists.txt | */CMakeLists.txt | *.cmake) continue ;; esac
  [[ $(head -c 2 -- "$f" | tr -d '\0') == '#!' ]] || continue
  has_spdx "$f" 2 || add "$f" "# $ID" 1
done < <(files)

if [[ $check -eq 1 ]]; then
  if [[ $missing -gt 0 ]]; then
    echo "spdx: $missing file(s) above lack '$ID' (run scripts/spdx.sh)" >&2
    exit 1
  fi
  exit 0
fi
echo "spdx: added the line to $changed file(s)" >&2
