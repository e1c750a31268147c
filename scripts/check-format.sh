#!/usr/bin/env bash
# Checks that every C++ file git tracks is formatted by the project's .clang-format.
# Prints the files that differ and exits 1; `scripts/check-format.sh --fix` formats them.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

if ! command -v clang-format >/dev/null 2>&1; then
    echo "check-format: clang-format not found (scripts/install-deps.sh installs it)" >&2
    exit 1
fi
mapfile -t files < <(git ls-files '*.cpp' '*.h')
if [[ "${1:-}" == "--fix" ]]; then
    clang-format -i "${files[@]}"
    exit 0
fi
off=()
for f in "${files[@]}"; do
    if ! clang-format --dry-run --Werror "$f" >/dev/null 2>&1; then
        off+=("$f")
    fi
done
if [[ ${#off[@]} -gt 0 ]]; then
    echo "check-format: ${#off[@]} file(s) differ from .clang-format" \
         "(scripts/check-format.sh --fix formats them):" >&2
    printf '  %s\n' "${off[@]}" >&2
    exit 1
fi
echo "check-format: ${#files[@]} files formatted by .clang-format"
