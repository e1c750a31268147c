#!/bin/sh
# Regenerates the console's pictures in docs/images/ from the console itself: under Xvfb it
# opens the default simulated rig with the paper-single-arc example, plans, starts the
# insertion and saves the window once the needle is DEPTH mm deep (needlesteer --screenshot).
#   scripts/screenshots.sh            # docs/images/console-inserting.png at 40 mm
set -eu
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build build/release --target needlesteer >/dev/null
mkdir -p docs/images
xvfb-run -a -s "-screen 0 1600x1000x24" build/release/app/needlesteer \
    --screenshot docs/images/console-inserting.png --screenshot-depth "${DEPTH:-40}"
xvfb-run -a -s "-screen 0 1600x1000x24" build/release/app/needlesteer \
    resources/scenarios/obstacle-detour.json \
    --screenshot docs/images/console-obstacle-detour.png --screenshot-depth "${DEPTH:-40}"
