#!/usr/bin/env bash
# Fails when a file of the library includes a header of a higher stage (docs/architecture.md):
# support < models < optimizer < problem < evaluation < search < refinement < extremal < solve (the
# front door, solve.hpp: the stages composed into a Solution) < output (writes a Solution).
# A header or source in include/ocp_group/L/ or src/L/ may include ocp_group/K/... only for K <= L;
# the generated version.hpp is below every stage.
set -euo pipefail
root=${1:-$(dirname "$0")/..}
cd "$root"
layers=(support models optimizer problem evaluation search refinement extremal solve output)
rank() {  # the stage of a path below include/ocp_group/ or src/; -1 for a file in no stage folder
  local p=$1 i
  [[ $p == version.hpp ]] && { echo 0; return; }
  [[ $p == solve.* ]] && { echo 8; return; }
  for i in "${!layers[@]}"; do [[ $p == ${layers[$i]}/* ]] && { echo "$i"; return; }; done
  echo -1
}
bad=0 checked=0
while IFS= read -r file; do
  rel=${file#include/ocp_group/}; rel=${rel#src/}
  own=$(rank "$rel")
  while IFS= read -r inc; do
    [[ -z $inc ]] && continue
    checked=$((checked + 1))
    if (( $(rank "$inc") > own )); then
      echo "layer violation: $file (stage ${layers[$own]}) includes ocp_group/$inc"
      bad=$((bad + 1))
    fi
  done < <(sed -n 's/^#include "ocp_group\/\([^"]*\)".*/\1/p' "$file")
  if (( own < 0 )); then
    echo "not in a stage folder: $file"; bad=$((bad + 1))
  fi
done < <(find include/ocp_group src -type f \( -name '*.hpp' -o -name '*.cpp' -o -name '*.inc' \) | sort)
echo "layers: $checked includes checked, $bad violations"
(( bad == 0 ))
