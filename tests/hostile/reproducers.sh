#!/usr/bin/env bash
# The reproducers of the hardening issue (22), run against a built `snnc`, one line each:
# exit code, wall time, peak RSS and the first line of the diagnostic. Every case must end
# with a clear error (or succeed where it should) in seconds and well under a few hundred
# MB; the regression tests for each are in tests/tests/hostile_inputs.rs,
# compiler/cli/tests/cli.rs and the malformed corpus.
#
#   cargo build --release -p snnc-cli && tests/hostile/reproducers.sh [path/to/snnc]
set -u
snnc=$(realpath "${1:-target/release/snnc}")
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir"

printf '%-40s %4s %8s %8s  %s\n' case exit time "max RSS" "first line of the output"
run() { # name, then the command
    local name=$1
    shift
    /usr/bin/time -f "%e %M" -o time.txt timeout 120 "$@" >/dev/null 2>err.txt
    local rc=$?
    read -r secs kb < <(tail -1 time.txt)
    printf '%-40s %4s %7ss %5d MB  %s\n' "$name" "$rc" "$secs" $((kb / 1024)) \
        "$(grep -v '^ *[|=0-9]' err.txt | head -1 | cut -c1-120)"
}

py() { python3 -c "$1" >"$2"; }

run "check /dev/zero" "$snnc" check /dev/zero
mkfifo fifo
run "check a FIFO (nobody writes)" "$snnc" check fifo
run "check /dev/stdin fed by yes" bash -c "yes | '$snnc' check /dev/stdin"
printf 'ensemble big { neurons = 100000 }\n' >big.snn
run "build a 100 000-neuron ensemble" "$snnc" build big.snn
py "
print('fn f0(x) = x + x')
for i in range(1, 61): print(f'fn f{i}(x) = f{i-1}(x) + f{i-1}(x)')
print('input a\nnode n { size_in = 1, function = (t, x) => f60(x) }\na -> n')" fn60.snn
run "fn f(x) = g(x) + g(x), 60 deep" "$snnc" check fn60.snn
py "
print('template t0() { }')
for i in range(1, 31): print(f'template t{i}() {{ net l = t{i-1}()  net r = t{i-1}() }}')
print('net root = t30()')" tree30.snn
run "binary template tree, 30 deep" "$snnc" check tree30.snn
py "
for i in range(1000000): print(f'ensemble e{i} {{ neurons = 1 }}')" million.snn
run "check 1 000 000 one-neuron ensembles" "$snnc" check million.snn
printf 'ensemble a { neurons = 100, dims = 1024 }\n' >d1024.snn
run "build dims = 1024" "$snnc" build d1024.snn
printf 'ensemble a { neurons = 100, dims = 4096 }\n' >d4096.snn
run "build dims = 4096" "$snnc" build d4096.snn
printf 'input u\nensemble a { neurons = 50 }\nu -> a\nprobe a\n' >small.snn
run "simulate --steps u64::MAX" "$snnc" simulate small.snn --steps 18446744073709551615
run "simulate 3 000 000 steps to /dev/null" "$snnc" simulate small.snn --steps 3000000 --probe-out /dev/null
# As root: a device node of its own (the machine's /dev/null is not put at risk).
if mknod null c 1 3 2>/dev/null; then
    run "simulate --probe-out a device node" "$snnc" simulate small.snn --steps 10 --probe-out null
    test -c null && echo "    ... the device node is still a device" || echo "    ... THE DEVICE NODE WAS REPLACED"
fi
printf '[[rows]]\nname = "a-b"\n[[rows]]\nname = "a_b"\n' >rows.toml
printf 'table t = "rows.toml"\ninput x[t.rows]\n' >rows.snn
run "rows a-b and a_b (one identifier)" "$snnc" check rows.snn
printf 'input u\nensemble e { neurons = 20 }\nu -> e\nprobe e\n' >inf.snn
printf 'u\n0\n1e308\n0\n' >inf.csv
run "simulate one input row of 1e308" "$snnc" simulate inf.snn --steps 4 --input inf.csv --probe-out inf_out.csv
