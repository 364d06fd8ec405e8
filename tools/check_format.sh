#!/usr/bin/env bash
# Fails if a C++ source of the repository is not formatted by .clang-format (clang-format >= 14).
# Checks tracked files and new ones that git does not ignore. Fix: tools/check_format.sh --fix
set -euo pipefail
cd "$(dirname "$0")/.."
clang_format="${CLANG_FORMAT:-clang-format}"
mapfile -t files < <(git ls-files --cached --others --exclude-standard -- '*.hpp' '*.cpp' '*.h' '*.cc')
if [[ "${1:-}" == "--fix" ]]; then
    "$clang_format" -i "${files[@]}"
    exit 0
fi
if ! "$clang_format" --dry-run -Werror "${files[@]}"; then
    echo "check_format: the files above are not formatted; run tools/check_format.sh --fix" >&2
    exit 1
fi
echo "check_format: ${#files[@]} files formatted ($("$clang_format" --version | head -n 1))"
