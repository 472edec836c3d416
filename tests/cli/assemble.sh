#!/bin/bash
# assemble --model axi as users run it: outputs, same bytes through pipes/files/threads,
# exit codes and messages on bad input, no half-written -o files, the --help examples.
set -u
A="$EW_BIN/assemble"
P="$EW_BIN/profile2mesh"
M="$EW_BIN/matinfo"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
cd "$T" || exit 1
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

# expect CODE PATTERN -- command...: exit code and a stderr message containing PATTERN.
expect() {
    local code=$1 pattern=$2
    shift 3
    "$@" > out.bin 2> err.txt
    local rc=$?
    [ "$rc" = "$code" ] || fail "'$*' exited $rc, expected $code ($(head -c 300 err.txt))"
    grep -qF -- "$pattern" err.txt || fail "'$*': stderr lacks '$pattern': $(head -c 300 err.txt)"
}

for t in "$A" "$P" "$M"; do [ -x "$t" ] || { echo "FAIL: $t missing"; exit 1; }; done

"$P" > mesh.mat || { echo "FAIL: profile2mesh failed"; exit 1; }
nodes=$("$M" mesh.mat | awk '$1 == "nodes" {split($3, s, "x"); print s[1]}')
dof=$((3 * nodes))

# Default run on a pipe: kind, harmonics 0..10, every block per harmonic, square sizes.
"$P" | "$A" > wheel.axi.mat || fail "profile2mesh | assemble failed"
"$M" wheel.axi.mat > info.txt || fail "matinfo cannot read the output"
grep -q '^kind: axi-matrices' info.txt || fail "kind is not axi-matrices: $(head -2 info.txt)"
grep -Eq '^harmonics +int64 +11x1' info.txt || fail "default harmonics are not 0:10"
for v in M SC Mj B1 K_0 Kg_0 B2_0 Gs_0 Ks_0 K_10 Kg_10 B2_10 Gs_10 Ks_10; do
    grep -Eq "^$v +sparse +${dof}x${dof} " info.txt || fail "$v missing or not ${dof}x${dof}"
done
for v in c u1; do grep -Eq "^$v +double +${dof}x1" info.txt || fail "$v missing or not ${dof}x1"; done
grep -Eq '^mesh_nodes +double' info.txt || fail "the mesh is not carried (mesh_nodes)"
grep -q 'K_11' info.txt && fail "K_11 written without being asked for"
"$M" --dump --var stiffening wheel.axi.mat | grep -q '"prestress"' || fail "default stiffening is not prestress"
"$M" --dump --var kinematics wheel.axi.mat | grep -q '"exact"' || fail "default kinematics is not exact"

# Same bytes: pipe, -i/-o files, thread counts.
"$A" -i mesh.mat -o f.mat --threads 1 || fail "-i/-o run failed"
cmp -s f.mat wheel.axi.mat || fail "-i/-o output differs from the pipe"
"$A" --threads 3 < mesh.mat | cmp -s - wheel.axi.mat || fail "--threads 3 changes the bytes"

# Options are recorded and change what they should.
"$A" --harmonics 0,2,5 --stiffening paper --kinematics paper < mesh.mat > p.mat || fail "paper variant failed"
"$M" p.mat > pinfo.txt
grep -Eq '^harmonics +int64 +3x1' pinfo.txt || fail "--harmonics 0,2,5 did not give 3 harmonics"
grep -Eq '^K_5 ' pinfo.txt && ! grep -Eq '^K_1 ' pinfo.txt || fail "--harmonics 0,2,5: wrong blocks"
"$M" --dump --var stiffening p.mat | grep -q '"paper"' || fail "--stiffening paper not recorded"
"$M" --dump --var kinematics p.mat | grep -q '"paper"' || fail "--kinematics paper not recorded"
grep -q 'assemble --harmonics 0,2,5 --stiffening paper --kinematics paper' pinfo.txt || fail "command not recorded"
# Same mesh and material: M identical, the K_2 blocks identical, Gs differs (h M vs h M - SC).
"$M" --dump --var M p.mat > a.txt; "$M" --dump --var M wheel.axi.mat | cmp -s - a.txt || fail "M depends on the variant"
"$M" --dump --var K_2 p.mat > a.txt; "$M" --dump --var K_2 wheel.axi.mat | cmp -s - a.txt || fail "K_2 depends on the variant"
"$M" --dump --var Gs_2 p.mat > a.txt; "$M" --dump --var Gs_2 wheel.axi.mat | cmp -s - a.txt && fail "Gs_2 equal for exact and paper kinematics"
# Material: M scales with rho.
"$A" --harmonics 0 --rho 15700 < mesh.mat | "$M" --dump --var rho | grep -q '15700' || fail "--rho not recorded"

# Bad input data: exit 3, nothing on stdout.
expect 3 "expected a section-mesh on stdin, got kind 'axi-matrices'" -- "$A" < wheel.axi.mat
[ -s out.bin ] && fail "wrong kind: something was written to stdout"
expect 3 "empty" -- "$A" < /dev/null
printf 'hello\n' > text.txt
expect 3 "not a MAT-file" -- "$A" < text.txt
printf '0 0\n20 0\n20 100\n0 100\n' | "$P" --profile - > axis.mat || fail "axis mesh not made"
"$A" < axis.mat > axis.axi.mat || fail "a section reaching the axis (a solid cylinder) was refused"

# Usage errors: exit 2.
expect 2 "unknown option" -- "$A" --bogus
expect 2 "--harmonics" -- "$A" --harmonics 3:1
expect 2 "--harmonics" -- "$A" --harmonics 0:201
expect 2 "--harmonics" -- "$A" --harmonics a
expect 2 "--harmonics" -- "$A" --harmonics 1,1
expect 2 "--nu" -- "$A" --nu 0.5
expect 2 "--E" -- "$A" --E 0
expect 2 "--rho" -- "$A" --rho -1
expect 2 "--stiffening" -- "$A" --stiffening lagrange
expect 2 "--kinematics" -- "$A" --kinematics fast
expect 3 "--model fe3d needs a solid-mesh" -- "$A" --model fe3d -i mesh.mat
expect 2 "--kinematics" -- "$A" --model fe3d --kinematics paper -i mesh.mat
expect 2 "--model" -- "$A" --model foo

# A failing run leaves no -o file.
expect 3 "got kind" -- "$A" -i wheel.axi.mat -o bad1.mat
[ -e bad1.mat ] && fail "wrong kind left bad1.mat behind"
expect 2 "--harmonics" -- "$A" --harmonics 9:1 -i mesh.mat -o bad2.mat
[ -e bad2.mat ] && fail "usage error left bad2.mat behind"
expect 3 "not a MAT-file" -- "$A" -i text.txt -o bad3.mat
[ -e bad3.mat ] && fail "data error left bad3.mat behind"
ls -a | grep -q 'bad[123]' && fail "temporary -o files left: $(ls -a)"

# --help and every example in it.
"$A" --help > help.txt || fail "--help failed"
grep -q 'prestress' help.txt && grep -q 'consistent linearisation' help.txt || fail "--help does not explain the defaults"
PATH="$EW_BIN:$PATH"
while IFS= read -r ex; do
    bash -c "$ex" > /dev/null 2> ex.err || fail "example failed: $ex ($(head -c 300 ex.err))"
done < <(awk '/^EXAMPLES/ {on = 1; next} on && /^  \$ / {sub(/^  \$ /, ""); print}' help.txt)
[ "$(awk '/^EXAMPLES/ {on = 1; next} on && /^  \$ / {n++} END {print n + 0}' help.txt)" -ge 3 ] || fail "examples not found in --help"
[ -s wheel.axi.mat ] && [ -s paper.axi.mat ] || fail "the examples did not write their files"

[ "$fails" = 0 ] && echo "assemble: all checks passed"
exit $((fails > 0))
