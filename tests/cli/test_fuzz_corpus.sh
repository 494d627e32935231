#!/usr/bin/env bash
# The fuzzing seeds of the text parsers through the tools that use them:
# train files through pvload train=FILE, set= texts through pvcat. An ok_*
# seed must work (status 0), a bad_* seed must be a usage error (status 2),
# as test_fuzz_replay finds through the library; no seed may crash a tool
# (the asan variant runs this with the sanitizer build).
suite=fuzz_corpus
. "$(dirname "$0")/lib.sh"

corpus=$top/tests/fuzz/corpus

# status NAME OK_STATUS GOT: how a seed fared, counted into n and wrong.
n=0 wrong=0 wrong_names=
status() {
    local want=$2
    case $1 in bad_*) want=2 ;; ok_*) ;; *) return ;; esac
    n=$((n + 1))
    if [ "$3" -ne "$want" ]; then
        wrong=$((wrong + 1))
        wrong_names="$wrong_names $1($3)"
    fi
}

for f in "$corpus"/train/*; do
    [ -f "$f" ] || continue
    pvload train="$f" print=y >/dev/null 2>&1
    st=$?
    status "$(basename "$f")" 0 $st
done
[ $n -ge 10 ] && [ $wrong -eq 0 ] && pass train-seeds-through-pvload ||
    fail train-seeds-through-pvload "$wrong of $n seeds gave the wrong status:$wrong_names"

pvgen n1=4 label1=x unit1=m > in.pv
n=0 wrong=0 wrong_names=
for f in "$corpus"/set/*; do
    [ -f "$f" ] || continue
    # the seeds with a NUL byte carry frame metadata that pvcat cannot take
    [ "$(tr -d '\000' < "$f" | wc -c)" -eq "$(wc -c < "$f")" ] || continue
    set=$(cat "$f"; printf x) # keeps trailing newlines
    pvcat "set=${set%x}" in.pv > out.pv 2>/dev/null
    st=$?
    if [ $st -eq 0 ]; then # the output reads back (3: axes set= made disagree with the payload)
        pvinfo out.pv > /dev/null 2>&1
        case $? in 0 | 3) ;; *) st=99 ;; esac
    fi
    status "$(basename "$f")" 0 $st
done
[ $n -ge 10 ] && [ $wrong -eq 0 ] && pass set-seeds-through-pvcat ||
    fail set-seeds-through-pvcat "$wrong of $n seeds gave the wrong status:$wrong_names"
