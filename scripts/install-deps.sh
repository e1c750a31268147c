#!/usr/bin/env bash
# Installs the Debian packages listed in scripts/debian-packages.txt that are missing.
# Idempotent and quiet when everything is present; runs `apt-get update` only when a
# missing package has no install candidate in the current package lists.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
list="$here/debian-packages.txt"

if [[ ! -r "$list" ]]; then
    echo "install-deps: cannot read the package list $list" >&2
    exit 1
fi
mapfile -t wanted < <(sed -e 's/#.*//' -e 's/[[:space:]]//g' "$list" | grep -v '^$')

missing=()
for pkg in "${wanted[@]}"; do
    status="$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)"
    [[ "$status" == "install ok installed" ]] || missing+=("$pkg")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

echo "install-deps: installing ${#missing[@]} missing Debian package(s): ${missing[*]}" >&2

if ! command -v apt-get >/dev/null 2>&1; then
    echo "install-deps: apt-get not found; this project expects Debian 12 (bookworm)." \
         "Install these packages by hand: ${missing[*]}" >&2
    exit 1
fi
sudo=()
if [[ $(id -u) -ne 0 ]]; then
    if command -v sudo >/dev/null 2>&1; then
        sudo=(sudo)
    else
        echo "install-deps: not root and sudo is not available; run as root:" \
             "apt-get install ${missing[*]}" >&2
        exit 1
    fi
fi

needs_update=0
for pkg in "${missing[@]}"; do
    candidate="$(apt-cache policy "$pkg" 2>/dev/null | awk '/Candidate:/ {print $2}')"
    if [[ -z "$candidate" || "$candidate" == "(none)" ]]; then
        needs_update=1
        break
    fi
done
if [[ $needs_update -eq 1 ]]; then
    echo "install-deps: refreshing the package lists (apt-get update)" >&2
    if ! "${sudo[@]}" apt-get update -qq >&2; then
        echo "install-deps: apt-get update failed; check the network or the apt sources" >&2
        exit 1
    fi
fi

export DEBIAN_FRONTEND=noninteractive
if ! "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/tmp/needlesteer-apt.log 2>&1; then
    echo "install-deps: apt-get install failed for: ${missing[*]}" >&2
    tail -n 20 /tmp/needlesteer-apt.log >&2
    exit 1
fi
echo "install-deps: done" >&2
