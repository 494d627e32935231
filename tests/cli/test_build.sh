#!/usr/bin/env bash
# The build (Makefile): a second make does nothing; make gives a bin/ copy
# that lost its mode 755 back; CFLAGS on the command line keep the include
# paths (make CFLAGS=-O0 builds, into its own variant directory, the one
# rebuild of the tree here); the version: --version and the history lines
# carry 0.1.0+`git describe` (else a VERSION file, else "unknown"), and a new
# version recompiles only the files that use it. Runs once, with the release
# build (tests/check.sh runs every CLI test for each build directory).
suite=build
. "$(dirname "$0")/lib.sh"
case ${PV_BIN:-} in
    "" | */build/rel/bin) ;;
    *) echo "# build checks run with the release build only"; exit 0 ;;
esac
unset MAKEFLAGS MAKELEVEL MFLAGS # a make of our own, not a sub-make of make check
mk() { make -C "$top" --no-print-directory "$@"; }
release=$(sed -n 's/^#define PV_RELEASE "\(.*\)"$/\1/p' "$top/lib/base/pv_common.h")
tools=$(cd "$top/tools" && ls *.c | sed 's/\.c$//')

# ---- a second make does nothing: no command, no file touched
mk > make1.log 2>&1
touch stamp
mk > make2.log 2>&1
rc=$?
check second-make-is-silent sh -c '[ "$1" -eq 0 ] && [ ! -s make2.log ]' _ "$rc"
[ -s make2.log ] && sed 's/^/#   /' make2.log | head -5
touched=$(find "$top/build/rel" "$top/bin" -newer stamp | head -5)
check second-make-touches-nothing test -z "$touched"

# ---- make restores bin/pvload's mode
chmod a-x "$top/bin/pvload"
mk > make3.log 2>&1
check make-restores-bin-mode-755 test "$(stat -c %a "$top/bin/pvload")" = 755
check bin-copy-is-the-build cmp -s "$top/bin/pvload" "$top/build/rel/bin/pvload"
chmod 755 "$top/bin/pvload"

# ---- make CFLAGS=-O0 (into build/check-o0, removed at the end)
V=check-o0
rm -rf "$top/build/$V"
trap 'rm -rf "$T" "$top/build/$V"' EXIT
mk -j2 VARIANT=$V CFLAGS=-O0 tools > o0.log 2>&1
rc=$?
n=0
for t in $tools; do [ -x "$top/build/$V/bin/$t" ] && n=$((n + 1)); done
check cflags-O0-builds sh -c '[ "$1" -eq 0 ] && [ "$2" -eq "$3" ]' _ "$rc" "$n" "$(echo $tools | wc -w)"
[ "$rc" -eq 0 ] || grep -m3 -E 'error|No such' o0.log | sed 's/^/#   /'
# a fresh build's second make compiles nothing (no intermediate objects deleted)
mk VARIANT=$V CFLAGS=-O0 tools > o0b.log 2>&1
check fresh-build-second-make-compiles-nothing sh -c '! grep -q -- " -c " o0b.log && ! grep -q "^rm " o0.log'
cline=$(grep -E -- '-c lib/frames/frame\.c ' o0.log)
check cflags-O0-used sh -c 'case " $1 " in *" -O0 "*) ;; *) exit 1 ;; esac; case " $1 " in *" -O2 "*) exit 1 ;; esac' _ "$cline"
check cflags-O0-keeps-include-paths sh -c 'case " $1 " in *" -Ilib/base "*) ;; *) exit 1 ;; esac' _ "$cline"

# ---- the version
ver=$(mk -s version)
if git -C "$top" rev-parse --is-inside-work-tree > /dev/null 2>&1; then
    check version-is-git-describe test "$ver" = "$(git -C "$top" describe --always --dirty --tags)"
fi
bad=""
for t in $tools; do
    [ "$("$top/build/rel/bin/$t" --version)" = "$t (porovib) $release+$ver" ] || bad="$bad $t"
done
check version-printed-by-every-tool test -n "$ver" -a -n "$release" -a -z "$bad"
"$top/build/rel/bin/pvgen" n1=2 | "$top/build/rel/bin/pvinfo" > info.txt
check history-carries-version has info.txt "history: pvgen $release+$ver n1=2"
# a new version recompiles what uses it (and relinks), nothing else; the same one nothing
mk VARIANT=$V CFLAGS=-O0 PV_BUILD_VERSION=check.1 tools > v1.log 2>&1
compiled=$(awk '{ for (i = 1; i < NF; i++) if ($i == "-c") print $(i + 1) }' v1.log | sort | tr '\n' ' ')
check new-version-recompiles-its-users test "$compiled" = "lib/cli/cli_man.c lib/cli/tool.c lib/frames/frame.c "
check new-version-printed test "$("$top/build/$V/bin/pvcat" --version)" = "pvcat (porovib) $release+check.1"
mk VARIANT=$V CFLAGS=-O0 PV_BUILD_VERSION=check.1 tools > v2.log 2>&1
check same-version-rebuilds-nothing sh -c '! grep -q -- " -c " v2.log && ! grep -q "^ar " v2.log'
# without git: the VERSION file (one word), else "unknown"
mkdir nogit && cp "$top/Makefile" nogit/
printf '1.2.3 (from a tarball)\nsecond line\n' > nogit/VERSION
check version-from-VERSION-file test "$(make -s -C nogit --no-print-directory version)" = "1.2.3fromatarball"
rm nogit/VERSION
check version-fallback-unknown test "$(make -s -C nogit --no-print-directory version)" = unknown
