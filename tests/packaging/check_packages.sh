#!/usr/bin/env bash
# Checks that scripts/install-deps.sh installs every system file the build uses: each header
# the compiler really included (Ninja's dependency log), each library the link lines name,
# and the programs and Vulkan manifests the build and tests run, must belong to a Debian
# package that the list names or that one of them pulls in through Depends/Pre-Depends.
# Recommends do not count: install-deps.sh installs with --no-install-recommends, so a header
# from a Recommends is on the developer's machine and missing on a new user's.
#   usage: check_packages.sh --build DIR [--ninja PATH] [--list-from SCRIPT] [--without PACKAGE]
#                            [--expect-missing PACKAGE] [FILE...]
# FILE...: extra system files to check (the programs CMake found). --without drops a package
# from the list; --expect-missing PACKAGE inverts the result (the break check): it passes
# only when the check, run without PACKAGE, fails and names it.
# Exit 0: covered; 1: something is not covered (one line per file); 77: no dpkg (skipped).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source_dir=$(cd "$here/../.." && pwd)
build="" ninja=ninja list_script="$source_dir/scripts/install-deps.sh" without="" expect_missing=""
extra=()
while [[ $# -gt 0 ]]; do
  case $1 in
    --build) build=$2; shift 2 ;;
    --ninja) ninja=$2; shift 2 ;;
    --list-from) list_script=$2; shift 2 ;;
    --without) without=$2; shift 2 ;;
    --expect-missing) expect_missing=$2; shift 2 ;;
    *) extra+=("$1"); shift ;;
  esac
done
[[ -n "$build" ]] || { echo "check_packages.sh: --build DIR is required" >&2; exit 2; }

if [[ -n "$expect_missing" ]]; then
  output=$("$0" --build "$build" --ninja "$ninja" --list-from "$list_script" --without "$expect_missing" \
             "${extra[@]}" 2>&1) && code=0 || code=$?
  if [[ $code -eq 1 ]] && grep -q -- "$expect_missing" <<<"$output"; then
    echo "check_packages.sh: without $expect_missing the check fails as it should:"
    grep -- "$expect_missing" <<<"$output" | head -n 3
    exit 0
  fi
  [[ $code -eq 77 ]] && { echo "$output"; exit 77; }
  echo "check_packages.sh: removing $expect_missing from the list went unnoticed (exit $code):" >&2
  echo "$output" >&2
  exit 1
fi

command -v dpkg-query >/dev/null || { echo "check_packages.sh: no dpkg here (not Debian): skipped"; exit 77; }
command -v "$ninja" >/dev/null || { echo "check_packages.sh: $ninja not found" >&2; exit 2; }
[[ -f "$build/build.ninja" ]] || { echo "check_packages.sh: $build is not a Ninja build folder" >&2; exit 2; }

# The listed packages, minus --without.
mapfile -t listed < <("$list_script" --list | grep -vx -- "${without:-\$^}")
[[ ${#listed[@]} -gt 0 ]] || { echo "check_packages.sh: $list_script --list printed nothing" >&2; exit 2; }

# Every package the list brings in: the closure over Depends and Pre-Depends of what is
# installed here. Of alternatives "a | b" apt takes the first it can; when that one is
# installed here it is followed alone, else every installed alternative is. A virtual
# name resolves to the installed packages that provide it.
closure=$(
  { printf 'LIST\t%s\n' "${listed[@]}"
    dpkg-query -W -f='PKG\t${db:Status-Abbrev}\t${Package}\t${Provides}\t${Depends}, ${Pre-Depends}\n'
  } | awk -F'\t' '
    function bare(name) {  # "libfoo:amd64 (>= 1.2)" -> "libfoo"
      sub(/^[ \t]+/, "", name); sub(/[ \t(].*$/, "", name); sub(/:.*$/, "", name); return name
    }
    function push(name,   n, i, who) {
      if (name == "") return
      if (name in installed) { if (!(name in seen)) { seen[name] = 1; queue[++tail] = name }; return }
      if (name in providers) {
        n = split(providers[name], who, " ")
        for (i = 1; i <= n; i++) push(who[i])
      }
    }
    $1 == "LIST" { wanted[++nwanted] = $2; next }
    $1 == "PKG" && $2 ~ /^.i/ {
      installed[$3] = 1; depends[$3] = $5
      n = split($4, provided, ",")
      for (i = 1; i <= n; i++) { p = bare(provided[i]); if (p != "") providers[p] = providers[p] " " $3 }
    }
    END {
      for (i = 1; i <= nwanted; i++) push(wanted[i])
      for (head = 1; head <= tail; head++) {
        n = split(depends[queue[head]], items, ",")
        for (i = 1; i <= n; i++) {
          m = split(items[i], alternatives, "|")
          first = bare(alternatives[1])
          if (first in installed || first in providers) { push(first); continue }
          for (j = 2; j <= m; j++) push(bare(alternatives[j]))
        }
      }
      for (name in seen) print name
    }')

# The system files: headers from Ninja's dependency log, libraries from the link lines,
# and the FILE arguments. Files of the source and build trees are the project's own.
mapfile -t files < <(
  { "$ninja" -C "$build" -t deps | sed -n 's/^    //p'
    "$ninja" -C "$build" -t commands | tr ' ' '\n' | grep -E '^/.*\.(so|a)(\.[0-9]+)*$' || true
    printf '%s\n' "${extra[@]}"
  } | grep '^/' | grep -v -e "^$source_dir/" -e "^$(cd "$build" && pwd)/" | sort -u)
[[ ${#files[@]} -gt 0 ]] || { echo "check_packages.sh: no system files found in $build (not built yet?)" >&2; exit 2; }

# Owners: dpkg -S knows a file by the path its package installed, so a path reached through
# a symlink ("../lib/gcc/.." in an include path) is also looked up by its real path.
mapfile -t reals < <(realpath -m -- "${files[@]}")
declare -A owners
while IFS= read -r line; do
  path=${line##*: } who=${line%: *}
  owners[$path]="${owners[$path]:-} ${who//,/ }"
done < <(printf '%s\n' "${files[@]}" "${reals[@]}" | sort -u |
           xargs -d '\n' dpkg-query -S 2>/dev/null | grep -v '^diversion' || true)

declare -A covered
for name in $closure; do covered[$name]=1; done
problems=0
for i in "${!files[@]}"; do
  file=${files[i]} real=${reals[i]}
  declare -A names=()
  ok=0
  for package in ${owners[$file]:-} ${owners[$real]:-}; do
    package=${package%%:*}
    names[$package]=1
    [[ -n "${covered[$package]:-}" ]] && ok=1
  done
  [[ $ok -eq 1 ]] && continue
  problems=$((problems + 1))
  if [[ ${#names[@]} -eq 0 ]]; then
    echo "check_packages.sh: $file belongs to no Debian package (installed by hand?): the build must not use it"
  else
    echo "check_packages.sh: $file is from ${!names[*]}, which scripts/install-deps.sh neither lists nor pulls in by Depends: add it to the list"
  fi
  unset names
done
if [[ $problems -gt 0 ]]; then
  echo "check_packages.sh: $problems of ${#files[@]} system files are not installed by scripts/install-deps.sh" >&2
  exit 1
fi
echo "check_packages.sh: all ${#files[@]} system files come from the ${#listed[@]} listed packages or their Depends (${#covered[@]} packages)"
