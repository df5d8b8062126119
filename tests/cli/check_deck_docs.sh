#!/usr/bin/env bash
# The generated blocks of docs/deck-reference.md (keys, fields, final_zones.csv columns, exit
# statuses) must equal what the crush executable prints from its one table of each.
set -euo pipefail
exe=$1; page=$2
rc=0
check() {  # check BLOCK COMMAND...
  local block=$1; shift
  local want have
  want=$("$exe" "$@")
  have=$(sed -n "/<!-- $block:begin -->/,/<!-- $block:end -->/p" "$page" | sed '1d;$d')
  if [ -z "$have" ]; then echo "$page: no '$block' block"; rc=1; return; fi
  if [ "$want" != "$have" ]; then
    echo "$page: the '$block' block is out of date (crush $*): run ci/update-docs.sh"
    diff <(echo "$want") <(echo "$have") | head -20
    rc=1
  fi
}
check deck-keys keys --markdown
check fields fields
check columns columns
check exit-codes exit-codes
[ $rc -eq 0 ] && echo "$page matches the schema, the field registry, the column table and the exit codes"
exit $rc
