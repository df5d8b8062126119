#!/usr/bin/env bash
# The bad-input corpus: every deck in tests/data/bad_decks must exit 2, name its file and line (or the
# key of an empty deck), print the message in its '# expect:' line, and write nothing.
set -uo pipefail
exe=$1; dir=$2; work=$3
rm -rf "$work"; mkdir -p "$work"
fail=0; n=0
for deck in "$dir"/*.yaml; do
  n=$((n + 1))
  name=$(basename "$deck" .yaml)
  expect=$(head -1 "$deck" | sed 's/^# expect: //')
  "$exe" run "$deck" --out "$work/$name" > /dev/null 2> "$work/$name.err"; rc=$?
  msg=$(grep "crush: error" "$work/$name.err" | head -1)
  ok=1
  [ $rc -eq 2 ] || { echo "FAIL $name: exit $rc, expected 2"; ok=0; }
  grep -qF -- "$expect" <<< "$msg" || { echo "FAIL $name: message lacks '$expect': $msg"; ok=0; }
  grep -qE "$name\.yaml:[0-9]+:[0-9]+: key '|$name\.yaml:[0-9]+:[0-9]+: malformed|$name\.yaml:1:1: the deck" <<< "$msg" \
    || { echo "FAIL $name: message lacks file:line:col and key: $msg"; ok=0; }
  [ ! -e "$work/$name" ] && [ ! -e "$work/$name.partial" ] || { echo "FAIL $name: something was written"; ok=0; }
  [ $ok -eq 1 ] && echo "ok   $name: $msg" || fail=1
done
echo "$n bad decks checked"
exit $fail
