#!/usr/bin/env bash
# Builds the .deb from a configured and built build folder and checks what a user gets:
# the control file declares runtime dependencies, and the package holds the executables,
# the desktop entry, the icon and the example scenarios. Then unpacks it into a scratch
# root and runs the packaged command-line tool from there.
set -euo pipefail
build="$1"
cd "$build"
rm -rf packages
cpack -G DEB --config CPackConfig.cmake >cpack.log 2>&1 || { cat cpack.log; exit 1; }
deb=$(ls packages/needlesteer_*.deb | head -n 1)
echo "built $deb"

control=$(dpkg-deb -f "$deb")
echo "$control"
depends=$(dpkg-deb -f "$deb" Depends)
for lib in libqt5widgets5 libqt5core5a libstdc++6 libc6; do
    grep -q "$lib" <<<"$depends" || { echo "FAIL: Depends lacks $lib: $depends"; exit 1; }
done

files=$(dpkg-deb -c "$deb" | awk '{print $6}')
for f in ./usr/bin/needlesteer ./usr/bin/needlesteer-controller \
         ./usr/share/applications/needlesteer.desktop \
         ./usr/share/icons/hicolor/scalable/apps/needlesteer.svg \
         ./usr/share/metainfo/io.needlesteer.console.metainfo.xml \
         ./usr/share/needlesteer/scenarios/paper-single-arc.json \
         ./usr/share/needlesteer/robots/ur5e.urdf \
         ./usr/lib/needlesteer/robots/libneedlesteer-robot-simulated.so; do
    grep -qx "$f" <<<"$files" || { echo "FAIL: package lacks $f"; exit 1; }
done

root=$(mktemp -d)
trap 'rm -rf "$root"' EXIT
dpkg-deb -x "$deb" "$root"
"$root/usr/bin/needlesteer" --version | grep -q '^needlesteer ' \
    || { echo "FAIL: packaged needlesteer --version"; exit 1; }
# The packaged controller loads the packaged robot plugin (its ABI checked) and runs it: it
# names the plugin as its backend and listens; then it is stopped with SIGTERM, which it
# answers by holding the motion and exiting.
probe_log=$(mktemp)
"$root/usr/bin/needlesteer-controller" \
    --robot plugin:"$root/usr/lib/needlesteer/robots/libneedlesteer-robot-simulated.so" \
    --no-record --listen 127.0.0.1:0 2>"$probe_log" &
controller=$!
for _ in $(seq 1 200); do
    grep -q "robot plugin 'simulated arm'" "$probe_log" && break
    kill -0 "$controller" 2>/dev/null || break
    sleep 0.1
done
kill -TERM "$controller" 2>/dev/null || true
wait "$controller" || true
probe=$(cat "$probe_log")
rm -f "$probe_log"
grep -q "robot plugin 'simulated arm'" <<<"$probe" \
    || { echo "FAIL: packaged needlesteer-controller --robot plugin: $probe"; exit 1; }
echo "package OK: $(wc -l <<<"$files") entries"
