#!/usr/bin/env bash
# Usage: validate_configs.sh FLOES_EXECUTABLE CONFIG_DIR
# Every scene under CONFIG_DIR (*.yaml) must pass `floes validate` (keys, units, ranges,
# element files). Fails listing each scene that does not, with floes's message.
set -u
floes="$1"
dir="$2"
n=0
bad=0
shopt -s nullglob
for c in "$dir"/*.yaml; do
  n=$((n + 1))
  if ! out="$("$floes" validate "$c" 2>&1)"; then
    echo "FAIL $c: $out"
    bad=$((bad + 1))
  fi
done
echo "validated $n scenes, $bad failed"
[[ $n -gt 0 && $bad -eq 0 ]]
