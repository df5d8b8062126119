#!/usr/bin/env bash
# crush: the host binaries contain no fused multiply-add instruction. The build asks for none
# (-ffp-contract=off, -fno-tree-slp-vectorize), because one fused a*b+c rounds once instead of
# twice and the sugar case turns that into 1e-3 gauge differences between builds; GCC 12's SLP
# vectoriser fused anyway until told not to. x86 only (exit 77, skipped, elsewhere).
# usage: check_fma_free.sh BINARY...
set -uo pipefail
command -v objdump >/dev/null || { echo "objdump not found: skipped"; exit 77; }
case "$(uname -m)" in x86_64|i?86) ;; *) echo "not x86: skipped"; exit 77 ;; esac
rc=0
for b in "$@"; do
  objdump -d "$b" >/dev/null || { echo "FAIL: cannot disassemble $b"; rc=1; continue; }
  hits=$(objdump -d --no-show-raw-insn -C "$b" | awk '/^[0-9a-f]+ <.*>:$/ { f = $0 }
    /\tv?fn?m(add|sub)(sub|add)?[0-9]*[ps][sd]/ { print f " " $2 }' | sort | uniq -c)
  if [ -n "$hits" ]; then
    echo "FAIL: $b has FMA instructions (count, function, mnemonic):"
    echo "$hits" | head -20
    rc=1
  else
    echo "ok: $b has no FMA instruction"
  fi
done
exit $rc
