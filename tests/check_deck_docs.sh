#!/usr/bin/env bash
# The README's deck reference (between the deck-keys markers) must equal `crush keys --markdown`.
set -euo pipefail
exe=$1; readme=$2
want=$("$exe" keys --markdown)
have=$(sed -n '/<!-- deck-keys:begin -->/,/<!-- deck-keys:end -->/p' "$readme" | sed '1d;$d')
if [ "$want" != "$have" ]; then
  echo "README deck reference is out of date: run ci/update-docs.sh"
  diff <(echo "$want") <(echo "$have") | head -20
  exit 1
fi
echo "README deck reference matches the schema"
