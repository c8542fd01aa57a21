#!/usr/bin/env bash
# Fails when the tree holds code, text or fonts that another project wrote:
# every third-party part is a Debian (or npm) package that setup.sh installs
# by name, never a copy in the repository.
#
#   check_provenance.sh ROOT [STILL_VENDORED]
#
# It looks at the files git tracks under ROOT (every file, when ROOT is not
# a git work tree) for three signs of a copy:
#   - a name that vendored projects ship (imgui.cpp, TextEditor.cpp, dtl.h,
#     stb_*.h, ...), a licence file (LICENSE, COPYING, NOTICE) or a font;
#   - a copyright or licence header in the text (our own files carry none);
# STILL_VENDORED lists path prefixes, one a line, that are known copies on
# their way out; a listed prefix that matches nothing is an error too, so
# the list cannot outlive what it excuses.
set -uo pipefail

root=$1
allow_file=${2:-}
cd "$root" || { echo "check_provenance: no folder $root"; exit 2; }

if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files)
else
  mapfile -t files < <(find . -type f ! -path './.git/*' ! -path './build*' | sed 's|^\./||' | sort)
fi

allowed=()
if [[ -n $allow_file ]]; then
  while IFS= read -r line; do
    [[ -z $line || $line == \#* ]] && continue
    allowed+=("$line")
  done <"$allow_file"
fi

# This checker and its self-test name the signs they look for.
own_prefixes=(tests/provenance/)

is_excused() {
  local f=$1 p
  for p in "${own_prefixes[@]}" "${allowed[@]}"; do [[ $f == "$p"* ]] && return 0; done
  return 1
}

name_pattern='^(imgui|imgui_(demo|draw|tables|widgets|internal|stdlib|freetype)|imgui_impl_[a-z0-9_]+|imconfig|imstb_[a-z]+|stb_[a-z_]+|TextEditor|TextDiff|dtl|tiny_obj_loader|glad|khrplatform)\.(c|cc|cpp|h|hpp)$|^(LICEN[CS]E|COPYING|NOTICE)([._-].*)?$|\.(ttf|otf|woff2?|pfb)$'
header_pattern='Copyright (\([cC]\)|©|[0-9]{4})|SPDX-License-Identifier|Permission is hereby granted|Licensed under the (Apache|MIT|BSD)|THE SOFTWARE IS PROVIDED|GNU (Lesser )?General Public License|SIL Open Font License|Redistribution and use in source and binary forms'

found=0
to_read=()
for f in "${files[@]}"; do
  is_excused "$f" && continue
  base=${f##*/}
  if [[ $base =~ $name_pattern ]]; then
    echo "check_provenance: $f: a vendored project's file name, a licence file or a font"
    found=1
  elif [[ -f $f ]]; then
    to_read+=("$f")
  fi
done
# One grep for all of them: a process per file took half a minute.
if ((${#to_read[@]})); then
  while IFS= read -r hit; do
    echo "check_provenance: ${hit:0:160}"
    found=1
  done < <(printf '%s\0' "${to_read[@]}" | xargs -0 grep -H -I -n -m1 -E "$header_pattern" --)
fi

for p in "${allowed[@]}"; do
  matched=0
  for f in "${files[@]}"; do [[ $f == "$p"* ]] && { matched=1; break; }; done
  if ((!matched)); then
    echo "check_provenance: '$p' is listed in $(basename "$allow_file") but nothing is there any more: take it off the list"
    found=1
  fi
done

if ((found)); then
  echo "check_provenance: the repository must hold only our own code: install the part from Debian instead"
  exit 1
fi
echo "check_provenance: ${#files[@]} files, none of them another project's (${#allowed[@]} known copies excused)"
