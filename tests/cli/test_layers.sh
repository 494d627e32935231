#!/usr/bin/env bash
# The library's layers (docs/ARCHITECTURE.md) are enforced, not only drawn:
# each folder of lib/ includes only from the layers below it that it may use,
# the physics never reaches the command line or the tool runtime (checked on
# the sources and on the archives' undefined symbols), and only the tools that
# do linear algebra link OpenBLAS.
suite=layers
. "$(dirname "$0")/lib.sh"

# allowed[L]: the layers whose headers a file of layer L may include
declare -A allowed=(
    [base]="base"
    [frames]="base frames"
    [record]="base frames record"
    [ground]="base frames ground"
    [track]="base frames ground track"
    [load]="base frames load"
    [measure]="base frames measure"
    [signal]="base frames measure signal"
    [building]="base frames ground measure building"
    [chain]="base frames ground track load measure signal chain"
    [cli]="base frames cli"
    [study]="base study"
)
declare -A layer_of
dup=""
for h in "$top"/lib/*/*.h; do
    n=$(basename "$h") l=$(basename "$(dirname "$h")")
    [ -n "${layer_of[$n]:-}" ] && dup="$dup $n"
    layer_of[$n]=$l
done
check one-name-one-header test -z "$dup"
stray=$(find "$top/lib" -maxdepth 1 -type f \( -name '*.c' -o -name '*.h' \) | sed "s|$top/||")
check every-file-in-a-layer test -z "$stray"
unknown=$(ls -d "$top"/lib/*/ | xargs -n1 basename | while read -r l; do [ -n "${allowed[$l]:-}" ] || echo "$l"; done)
check every-folder-a-known-layer test -z "$unknown"

bad="" n=0
for f in "$top"/lib/*/*.[ch]; do
    l=$(basename "$(dirname "$f")")
    while read -r inc; do
        n=$((n + 1))
        il=${layer_of[$inc]:-}
        if [ -z "$il" ]; then
            bad="$bad ${f#$top/}:$inc(no-such-header)"
        elif ! case " ${allowed[$l]} " in *" $il "*) true ;; *) false ;; esac; then
            bad="$bad ${f#$top/}->$il/$inc"
        fi
    done < <(sed -n 's/^#include "\([^"]*\)".*/\1/p' "$f")
done
[ -z "$bad" ] && pass "includes-run-one-way" || fail includes-run-one-way "wrong-way includes:$bad"
check includes-were-read test "$n" -gt 50

# The compiled physics: no reference to the command line or the tool runtime.
arch=$(dirname "${PV_BIN:-$top/build/rel/bin}")/lib
for l in ground track load measure signal building record frames base; do
    a=$arch/libpv$l.a
    [ -f "$a" ] || { fail "archive-$l" "no $a"; continue; }
    u=$(nm -u "$a" 2>/dev/null | awk '{ print $NF }' | grep -E '^pv_(tool|args|usage|get_)' | sort -u | tr '\n' ' ')
    [ -z "$u" ] && pass "archive-$l-needs-no-cli" || fail "archive-$l-needs-no-cli" "undefined: $u"
done

# Libraries by need.
for t in pvcat pvdump pvgen pvinfo pvload pvifft pvstat; do
    check "no-openblas/$t" sh -c "! ldd \"\$(command -v $t)\" | grep -q -e openblas -e lapack"
done
for t in pvkernel pvcouple; do
    check "openblas/$t" sh -c "ldd \"\$(command -v $t)\" | grep -q openblas"
done
for t in pvcat pvdump pvgen pvinfo pvload pvkernel pvcouple; do
    check "no-fftw/$t" sh -c "! ldd \"\$(command -v $t)\" | grep -q fftw"
done
for t in pvcat pvdump pvgen pvinfo pvload pvifft pvstat pvassess pvkernel pvcouple; do
    check "no-sndfile-mseed/$t" sh -c "! ldd \"\$(command -v $t)\" | grep -q -e libsndfile -e libmseed"
done
for t in pvimport pvexport; do
    check "sndfile-mseed/$t" sh -c "ldd \"\$(command -v $t)\" | grep -q libsndfile && ldd \"\$(command -v $t)\" | grep -q libmseed"
done

# Every shell script of the suite and the recipes parses: a sourced lib.sh
# with a syntax error stops defining helpers at the error and prints a line
# into every test's output that check.sh would not count.
unparsed=$(find "$top/tests" "$top/.ci" "$top/examples" "$top/pipelines" -name '*.sh' -o -path "$top/.ci/*" -type f 2>/dev/null |
    sort -u | while read -r s; do bash -n "$s" 2>/dev/null || echo "${s#$top/}"; done)
check shell-scripts-parse test -z "$unparsed"
