#!/usr/bin/env bash
# Regenerate the generated parts of docs/deck-reference.md: the deck keys (`crush keys --markdown`),
# the state fields (`crush fields`), final_zones.csv's columns (`crush columns`) and the exit
# statuses (`crush exit-codes`). tests/cli/check_deck_docs.sh fails when they drift.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
exe=${1:-build/openmp/crush}
[ -x "$exe" ] || { echo "build first: cmake --workflow --preset openmp (or bash ci/test.sh)"; exit 1; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
"$exe" keys --markdown > "$tmp/deck-keys"
"$exe" fields > "$tmp/fields"
"$exe" columns > "$tmp/columns"
"$exe" exit-codes > "$tmp/exit-codes"
python3 - "$tmp" <<'PY'
import re, sys
tmp = sys.argv[1]
page = "docs/deck-reference.md"
text = open(page).read()
for block in ("deck-keys", "fields", "columns", "exit-codes"):
    body = open(f"{tmp}/{block}").read()
    pat = re.compile(r"(<!-- %s:begin -->\n).*?(<!-- %s:end -->)" % (block, block), re.S)
    if not pat.search(text):
        sys.exit(f"{page}: no <!-- {block}:begin --> ... <!-- {block}:end --> block")
    text = pat.sub(lambda m: m.group(1) + body + m.group(2), text)
open(page, "w").write(text)
PY
echo "docs/deck-reference.md regenerated"
