#!/usr/bin/env bash
# crush pack holds its folder to the run directories' rule, and starts no shell:
#  1. a user's folder that merely holds a packing.json (no .crush_packing marker) is refused, kept;
#  2. an --out holding a quote and a shell command: no command runs, the packing and its picture
#     are written (the picture through an argv, not a shell);
#  3. --out a file or a dangling symlink: exit 2 naming it, never an abort;
#  4. a rerun into crush's own packing replaces it (marker present, nothing foreign); a user's file
#     dropped into it is refused and kept.
#   check_pack.sh CRUSH SOURCE_DIR SCRATCH
set -uo pipefail
exe=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work"
fail=0
bad() { echo "FAIL $*"; fail=1; }
ok() { echo "ok   $*"; }
cat > small.yaml <<'SPEC'
length: 0.06
width: 0.06
grain: 0.012
porosity: 0.4
seed: 1
SPEC
# 1
mkdir u; echo '{"my": 1}' > u/packing.json; echo 'hand-edited' > u/packing.csv
"$exe" pack small.yaml --out u >/dev/null 2>e1; rc=$?
[ $rc -eq 2 ] && grep -q hand-edited u/packing.csv && grep -q "not a folder crush wrote" e1 \
  && ok "a user's folder with a packing.json: refused (exit 2), kept" || bad "user folder: rc $rc $(cat e1)"
# 2
"$exe" pack small.yaml --out "x'; touch PWNED; echo '" >/dev/null 2>e2; rc=$?
[ $rc -eq 0 ] && [ ! -e PWNED ] && [ -f "x'; touch PWNED; echo '/packing.csv" ] \
  && ok "an --out with a quote and a command: no shell (nothing touched), the packing written" \
  || bad "quoted --out: rc $rc, PWNED $( [ -e PWNED ] && echo exists || echo absent ) $(tail -2 e2)"
"$exe" pack small.yaml --out "bob's packing" >/dev/null 2>e2b; rc=$?
[ $rc -eq 0 ] && [ -f "bob's packing/packing.csv" ] && { [ -f "bob's packing/packing.png" ] || grep -q "not drawn: " e2b; } \
  && ! grep -q "Syntax error" e2b && ok "an --out with an apostrophe: written" || bad "apostrophe: rc $rc $(cat e2b)"
# 3
echo data > afile
"$exe" pack small.yaml --out afile >/dev/null 2>e3; rc=$?
[ $rc -eq 2 ] && grep -q "not a directory" e3 && grep -q data afile && ok "--out a file: exit 2, the file kept" \
  || bad "--out file: rc $rc $(cat e3)"
ln -s "$work/nowhere/deeper" dangling
"$exe" pack small.yaml --out dangling >/dev/null 2>e3b; rc=$?
[ $rc -eq 2 ] && [ -L dangling ] && ok "--out a dangling symlink: exit 2, the link kept" || bad "dangling: rc $rc $(cat e3b)"
# 4
"$exe" pack small.yaml --out own >/dev/null 2>&1 && [ -f own/.crush_packing ] || bad "first packing"
"$exe" pack small.yaml --out own >/dev/null 2>e4; rc=$?
[ $rc -eq 0 ] && [ -f own/packing.csv ] && [ -z "$(ls -d own.crush-* 2>/dev/null)" ] \
  && ok "a rerun into crush's own packing replaces it" || bad "own rerun: rc $rc $(cat e4)"
echo mine > own/notes.txt
"$exe" pack small.yaml --out own >/dev/null 2>e4b; rc=$?
[ $rc -eq 2 ] && grep -q notes.txt e4b && [ -f own/notes.txt ] && ok "a user's file in crush's packing: refused, kept" \
  || bad "notes in packing: rc $rc $(cat e4b)"
exit $fail
