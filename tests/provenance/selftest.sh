#!/usr/bin/env bash
# check_provenance.sh on small trees made here: one clean, and one for each
# sign of a copy, each of which must fail it; and a stale excuse list.
set -uo pipefail
check=$(dirname "$0")/check_provenance.sh
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

tree() {
  rm -rf "$work/t"
  mkdir -p "$work/t/app"
  printf '// ours\nint main() { return 0; }\n' >"$work/t/app/main.cpp"
  printf '{"Copyright": "the EXIF tag name is not a header"}\n' >"$work/t/app/tags.json"
}

expect() {
  local want=$1 what=$2
  shift 2
  "$check" "$work/t" "$@" >"$work/out" 2>&1
  local got=$?
  if ((got != want)); then
    echo "selftest: $what: exit $got, expected $want"
    cat "$work/out"
    exit 1
  fi
}

tree
expect 0 "a clean tree"
tree; printf 'x\n' >"$work/t/app/imgui.cpp"
expect 1 "a vendored file name"
tree; printf 'x\n' >"$work/t/app/dtl.h"
expect 1 "dtl.h"
tree; printf 'x\n' >"$work/t/LICENSE.txt"
expect 1 "a licence file"
tree; printf 'x\n' >"$work/t/app/Roboto-Medium.ttf"
expect 1 "a font"
tree; printf '// Copyright (c) 2014 Someone Else\nint f();\n' >"$work/t/app/widget.h"
expect 1 "a copyright header"
tree; printf '/* SPDX-License-Identifier: MIT */\n' >"$work/t/app/x.c"
expect 1 "an SPDX line"
tree; mkdir -p "$work/t/old"; printf 'x\n' >"$work/t/old/imgui.h"; printf 'old/\n' >"$work/allow"
expect 0 "an excused copy" "$work/allow"
tree; printf 'gone/\n' >"$work/allow"
expect 1 "an excuse for a copy that is gone" "$work/allow"
echo "selftest: check_provenance.sh caught every planted copy"
