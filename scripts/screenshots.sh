#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Takes the user guide's window screenshots again (docs/images/), under xvfb-run, from a build
# (default build/app/ofs). Each is `ofs --screenshot`: the window after that much simulated
# time, so the pictures follow the code. Look at them before committing them.
#   scripts/screenshots.sh [OUT_DIR]        (default docs/images)
set -euo pipefail
cd "$(dirname "$0")/.."
OFS=${OFS:-build/app/ofs}
OUT=${1:-docs/images}
mkdir -p "$OUT"

shot() { # NAME THEME SIZE ARGS...
  local name=$1 theme=$2 size=$3; shift 3
  xvfb-run -a -s "-screen 0 1920x1080x24" "$OFS" --screenshot "$OUT/$name.png" \
    --theme "$theme" --size "$size" "$@" 2>/dev/null || echo "screenshots: $name failed" >&2
}

for theme in light dark; do
  for size in 1280x800 1920x1080; do
    w=${size%x*}
    shot "window-$theme-$w" "$theme" "$size" --run-for 300 --plots altitude,speed programs/leo.asm
    shot "orbit-$theme-$w" "$theme" "$size" --run-for 1300 --plots altitude,speed programs/leo.asm
    shot "editor-error-$theme-$w" "$theme" "$size" --raise problems tests/data/listing_5_3.asm
    shot "programs-$theme-$w" "$theme" "$size" --raise programs programs/ballistic.asm
    shot "commands-$theme-$w" "$theme" "$size" --run-for 120 --raise commands \
      --plots altitude,thrust programs/ballistic.asm
    shot "telemetry-$theme-$w" "$theme" "$size" --run-for 100 --raise telemetry \
      --plots altitude,speed programs/ballistic.asm
    shot "memory-hex-$theme-$w" "$theme" "$size" --run-for 7 --raise memory programs/ballistic.asm
    shot "memory-telemetry-$theme-$w" "$theme" "$size" --run-for 7 \
      --raise "memory,telemetry block" programs/ballistic.asm
    shot "debug-breakpoint-$theme-$w" "$theme" "$size" --run-for 5 --break 11 programs/ballistic.asm
    shot "registers-step-$theme-$w" "$theme" "$size" --run-for 5 --break 11 --steps 1 programs/ballistic.asm
  done
done
shot registers-float-light-1920 light 1920x1080 --run-for 5 --break 11 --steps 2 programs/ballistic.asm
shot breakpoints-dock light 1280x800 --run-for 60 --flight-watch "altitude > 10" --raise breakpoints \
  programs/orbital.asm
shot console-light-1280 light 1280x800 --run-for 5 --raise console programs/hello_console.asm
shot time-travel-light-1280 light 1280x800 --run-for 500 --jump-to 60 programs/leo.asm
shot time-travel-dark-1920 dark 1920x1080 --run-for 500 --jump-to 60 --plots altitude,speed \
  programs/leo.asm
# The Mission dock mid-flight: first-orbit flown by leo.asm, its 6,000 s hold filling.
shot mission-objectives light 1920x1080 --mission first-orbit --run-for 2500 --raise mission \
  programs/leo.asm
shot pl0-debugging light 1920x1080 --run-for 400 --break 21 --line-steps 1 \
  --raise variables,generatedAssembly programs/climb.pl0
# The physics sandbox: ofs-2 just after its first stage is released (the spent stage falls
# beside the upper one), the free return's map at its perilune, the booster standing where it
# landed, and the unstable ofs-1 held through max-Q by attitude_hold.asm (the turning rates in
# the Telemetry dock).
shot staging-light-1920 light 1920x1080 --scenario earth-2stage --run-for 107.5 --camera chase \
  programs/leo2.asm
shot free-return-map-light-1920 light 1920x1080 --scenario moon-free-return --run-for 372000 \
  --camera map programs/free_return.asm
shot booster-landed-light-1280 light 1280x800 --scenario booster-landing --run-for 36 \
  --camera chase programs/booster_landing.asm
shot attitude-hold-light-1280 light 1280x800 --scenario earth-dynamic --run-for 30 \
  --raise telemetry --camera chase programs/attitude_hold.asm
