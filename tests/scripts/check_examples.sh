#!/usr/bin/env bash
# Every example configuration validates (`magsph check`) and every sweep file plans
# (`magsph sweep --dry-run`, which also validates each run's configuration), so a renamed key
# or a changed default cannot leave a broken example behind. Usage: check_examples.sh MAGSPH ROOT
set -uo pipefail
magsph=$1
root=$2
failed=0
count=0
while IFS= read -r -d '' f; do
  count=$((count + 1))
  if grep -q '^base *=' "$f"; then
    out=$("$magsph" sweep "$f" --dry-run 2>&1)
  else
    out=$("$magsph" check "$f" 2>&1)
  fi
  if [ $? -ne 0 ]; then
    echo "FAIL $f"
    echo "$out" | head -20
    failed=$((failed + 1))
  fi
done < <(find "$root/examples" -name '*.toml' -print0 | sort -z)
echo "$count example files, $failed failed"
[ "$count" -gt 0 ] && [ "$failed" -eq 0 ]
