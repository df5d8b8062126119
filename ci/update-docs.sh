#!/usr/bin/env bash
# Regenerate the README's deck reference from the schema (`crush keys --markdown`).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
exe=${1:-build/openmp/crush}
[ -x "$exe" ] || { echo "build first: cmake --workflow --preset openmp (or bash ci/test.sh)"; exit 1; }
"$exe" keys --markdown > /tmp/crush-keys.md
/usr/bin/python3 - "$exe" <<'PY'
import re
readme = open("README.md").read()
keys = open("/tmp/crush-keys.md").read()
new = re.sub(r"(<!-- deck-keys:begin -->\n).*?(<!-- deck-keys:end -->)", lambda m: m.group(1) + keys + m.group(2),
             readme, flags=re.S)
open("README.md", "w").write(new)
PY
echo "README deck reference updated"
