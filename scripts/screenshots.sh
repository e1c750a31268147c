#!/bin/sh
# Regenerates the console's pictures in docs/images/ from the console itself: under Xvfb it
# opens the default simulated rig with the paper-single-arc example, plans, starts the
# insertion and saves the window once the needle is DEPTH mm deep (needlesteer --screenshot).
#   scripts/screenshots.sh   # console-inserting, console-obstacle-detour, console-tracking,
#                            # calibration-wizard-*.png in docs/images/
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
# Automatic tip tracking on the paper's example: the rig configuration with tip_tracking
# "automatic" (the built-in one otherwise).
tracking_config=$(mktemp --suffix=.json)
trap 'rm -f "$tracking_config"' EXIT
sed 's/"tip_tracking": *"manual"/"tip_tracking": "automatic"/' resources/config/rig.json >"$tracking_config"
xvfb-run -a -s "-screen 0 1600x1000x24" build/release/app/needlesteer --config "$tracking_config" \
    --screenshot docs/images/console-tracking.png --screenshot-depth "${DEPTH:-40}"
# The calibration wizard's pages, from its offscreen walk-through test.
cmake --build build/release --target test_app >/dev/null
NEEDLESTEER_SCREENSHOT_DIR="$PWD/docs/images" QT_QPA_PLATFORM=offscreen \
    build/release/tests/test_app --gtest_filter='CalibrationWizardTest.Walks*' >/dev/null
cmake --build build/release --target test_widgets_calibration >/dev/null
NEEDLESTEER_SCREENSHOT_DIR="$PWD/docs/images" QT_QPA_PLATFORM=offscreen \
    build/release/tests/test_widgets_calibration --gtest_filter='BevelPage.FindsTheRoll*' >/dev/null
