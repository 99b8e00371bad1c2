#!/usr/bin/env bash
# A soak of the window under Xvfb with random input: clicks, drags, wheel turns and keys all over
# it (so combos, pane add/remove buttons, the scene picker and the views get hit), for SECONDS
# (default 300). It fails when the window dies, and prints its resident memory at the start (once
# the first frames are in) and every minute, so growth over time shows. Needs xvfb and xdotool
# (Debian packages); not part of the test command, which stays short.
#   scripts/soak_gui.sh [SECONDS] [SEED]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-300}"
seed="${2:-1}"
exe=build/bin/workbench
command -v xdotool > /dev/null || { echo "soak: needs xdotool (apt-get install xdotool)" >&2; exit 2; }
[ -x "$exe" ] || { echo "soak: build first ($exe)" >&2; exit 2; }

display=":$((90 + RANDOM % 9))"
Xvfb "$display" -screen 0 1400x900x24 -nolisten tcp > /dev/null 2>&1 &
xvfb=$!
trap 'kill "$xvfb" 2> /dev/null || true; [ -n "${gui:-}" ] && kill "$gui" 2> /dev/null || true' EXIT
sleep 1
export DISPLAY="$display"
"$exe" gui --scenes scenes --scene scenes/default.json --size 1400x900 > build/soak_gui.log 2>&1 &
gui=$!
sleep 5
rss() { awk '/VmRSS/ {print $2}' "/proc/$gui/status"; }
alive() { kill -0 "$gui" 2> /dev/null; }
alive || { echo "soak: the window did not start"; cat build/soak_gui.log; exit 1; }
window=$(xdotool search --sync --onlyvisible --pid "$gui" | head -1)
start_rss=$(rss)
echo "soak: window $window, pid $gui, RSS at start ${start_rss} kB"

RANDOM=$seed
keys=(Tab Return Escape space Up Down Left Right Page_Up Page_Down Home End BackSpace a z 1 9 Delete ctrl+z)
events=0
deadline=$((SECONDS + seconds))
next_report=$((SECONDS + 60))
while [ "$SECONDS" -lt "$deadline" ]; do
  x=$((RANDOM % 1400)); y=$((RANDOM % 900))
  case $((RANDOM % 10)) in
    0|1|2|3) xdotool mousemove --window "$window" "$x" "$y" click 1 ;;
    4) xdotool mousemove --window "$window" "$x" "$y" mousedown 1 \
         mousemove --window "$window" $(((x + RANDOM % 300) % 1400)) $(((y + RANDOM % 200) % 900)) mouseup 1 ;;
    5) xdotool mousemove --window "$window" "$x" "$y" click $((4 + RANDOM % 2)) ;;
    6) xdotool mousemove --window "$window" "$x" "$y" click 3 ;;
    *) xdotool key --window "$window" "${keys[$((RANDOM % ${#keys[@]}))]}" ;;
  esac
  events=$((events + 1))
  sleep 0.05
  alive || { echo "soak: the window died after $events events"; tail -20 build/soak_gui.log; exit 1; }
  if [ "$SECONDS" -ge "$next_report" ]; then
    echo "soak: ${SECONDS} s, $events events, RSS $(rss) kB"
    next_report=$((SECONDS + 60))
  fi
done
end_rss=$(rss)
echo "soak: $events events in $seconds s, no crash; RSS ${start_rss} kB at start, ${end_rss} kB at the end"
