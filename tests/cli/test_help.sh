#!/usr/bin/env bash
# Self-documentation and command-line errors common to every tool.
suite=help
. "$(dirname "$0")/lib.sh"

for t in pvinfo pvdump pvcat pvgen; do
    run "$t" -h
    expect "$t/help-status" 0
    check "$t/help-usage" has "$T/out" "usage: $t"
    check "$t/help-example" has "$T/out" "example:"
    check "$t/help-parameters" has "$T/out" "parameters"
    run "$t" --version
    expect "$t/version" 0
    check "$t/version-text" has "$T/out" "$t (porovib)"
done

run pvdump formt=csv
expect unknown-suggests 2 "pvdump: unknown parameter 'formt'; did you mean 'format'?"
run pvinfo breif=y
expect unknown-suggests-transposed 2 "did you mean 'brief'?"
run pvdump format=xml
expect bad-choice 2 "format=xml: not one of text, csv, npy"
run pvgen n1=0
expect out-of-range 2 "pvgen: n1=0 is outside the range [1, 1000000000]"
run pvgen n1=3x
expect not-an-integer 2 "n1=3x: not an integer"
run pvgen --frobnicate
expect unknown-option 2 "unknown option '--frobnicate'"
run pvgen stray.pv
expect no-files-for-generator 2 "'stray.pv' is not key=value"
run pvdump a.pv b.pv
expect too-many-files 2 "too many input files"
run pvinfo /nonexistent/in.pv
expect missing-input 1 "pvinfo: cannot open '/nonexistent/in.pv'"

printf 'n1=5\n# a comment\nlabel1=time unit1=s\n' > gen.par
pvgen par=gen.par > p.pv && run pvinfo p.pv
check par-file has "$T/out" "axis 1: time       n=5"

# A terminal where a frame stream belongs: usage or a refusal, never a wait.
# script(1) gives the terminal: a test dependency, whose absence fails.
if command -v script >/dev/null 2>&1 && script -qec true /dev/null </dev/null >/dev/null 2>&1; then
    script -qec "pvinfo" /dev/null </dev/null >tty.out 2>&1; rc=$?
    [ $rc -eq 2 ] && has tty.out "usage: pvinfo" && pass tty-bare-shows-usage ||
        fail tty-bare-shows-usage "status $rc: $(head -c 200 tty.out)"
    script -qec "pvdump format=csv" /dev/null </dev/null >tty.out 2>&1; rc=$?
    [ $rc -eq 2 ] && has tty.out "standard input is a terminal" && pass tty-stdin-refused ||
        fail tty-stdin-refused "status $rc: $(head -c 200 tty.out)"
    script -qec "pvgen n1=3" /dev/null </dev/null >tty.out 2>&1; rc=$?
    [ $rc -eq 2 ] && has tty.out "standard output is a terminal" && pass tty-stdout-refused ||
        fail tty-stdout-refused "status $rc: $(head -c 200 tty.out)"
    # every tool that reads frames, bare on a terminal, prints its help (pvload too,
    # though print=y reads nothing); pvkernel and pvgen refuse the terminal as output
    for t in pvcouple pvload pvifft pvstat pvinfo pvdump pvcat; do
        script -qec "$t" /dev/null </dev/null >tty.out 2>&1; rc=$?
        [ $rc -eq 2 ] && has tty.out "usage: $t" && pass tty-bare-help/$t ||
            fail tty-bare-help/$t "status $rc: $(head -c 200 tty.out)"
    done
    pvgen > g.pv
    script -qec "pvinfo g.pv" /dev/null </dev/null >tty.out 2>&1; rc=$?
    [ $rc -eq 0 ] && has tty.out "1 frame" && pass tty-with-file-runs ||
        fail tty-with-file-runs "status $rc: $(head -c 200 tty.out)"
else
    fail tty-checks "script(1) cannot give a terminal here (util-linux's bsdutils, .ci/deps): the terminal checks need it"
fi
