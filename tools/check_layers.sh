#!/bin/bash
# The layering rule of docs/architecture.md, checked from the sources: a
# file of a layer folder includes vppsim headers of its own layer or of the
# layers below it, never above. The layers, lowest first, are the CMake
# libraries of the top-level CMakeLists.txt in the same order; each links
# only the one before it.
#   tools/check_layers.sh [SOURCE_DIR]
# Prints each upward include as FILE:LINE and exits 1 if there is one.
set -euo pipefail
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
layers=(bodies controllers forces events sim analysis scenario study output app)

rank_of() {
  local i
  for i in "${!layers[@]}"; do
    if [[ ${layers[$i]} == "$1" ]]; then
      echo "$i"
      return
    fi
  done
  echo -1
}

status=0
for layer in "${layers[@]}"; do
  own=$(rank_of "$layer")
  for file in "$root/$layer"/*.h "$root/$layer"/*.cpp; do
    [[ -e $file ]] || continue
    while IFS=: read -r line target; do
      folder=${target%%/*}
      their=$(rank_of "$folder")
      if ((their < 0)); then
        echo "${file#"$root"/}:$line: includes \"$target\", which is in no layer"
        status=1
      elif ((their > own)); then
        echo "${file#"$root"/}:$line: $layer includes \"$target\" from the higher layer $folder"
        status=1
      fi
    done < <(grep -no '^#include "[^"]*/[^"]*"' "$file" | sed 's/#include "\(.*\)"/\1/')
  done
done
# The plain parts: the scenario reader, and the law interface a plugin law
# implements (controllers/*.h), reach no Simbody header through any chain of
# vppsim includes.
reaches_simbody() {  # FILE: prints the include chain to Simbody, if any
  local file=$1 chain=$2 target
  [[ -n ${seen[$file]:-} ]] && return 1
  seen[$file]=1
  if grep -q '^#include <\(Simbody\|SimTK\)' "$root/$file"; then
    echo "$chain$file"
    return 0
  fi
  for target in $(grep -o '^#include "[^"]*/[^"]*"' "$root/$file" | sed 's/#include "\(.*\)"/\1/'); do
    [[ -e $root/$target ]] || continue
    reaches_simbody "$target" "$chain$file -> " && return 0
  done
  return 1
}
for file in "$root"/scenario/*.h "$root"/scenario/*.cpp "$root"/controllers/*.h; do
  [[ -e $file ]] || continue
  declare -A seen=()
  if path=$(reaches_simbody "${file#"$root"/}" ""); then
    echo "${file#"$root"/}: reaches Simbody, which the plain layers must not: $path"
    status=1
  fi
  unset seen
done
if ((status == 0)); then
  echo "layers: every include points down (${layers[*]}); scenario/ and the law headers reach no Simbody"
fi
exit $status
