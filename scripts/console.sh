#!/usr/bin/env bash
# Installs what is missing, builds the release preset and starts the operator console on
# the simulated rig (no robot, no camera). Extra arguments go to `needlesteer`.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)" --target needlesteer
if [[ -z "${DISPLAY:-}" && -z "${WAYLAND_DISPLAY:-}" && -z "${QT_QPA_PLATFORM:-}" ]]; then
    echo "console: no display found; starting under xvfb-run (nothing will be visible)." \
         "Set DISPLAY, or QT_QPA_PLATFORM=offscreen, to choose." >&2
    exec xvfb-run -a -s "-screen 0 1600x1000x24" build/release/app/needlesteer "$@"
fi
exec build/release/app/needlesteer "$@"
