#!/usr/bin/env bash
# The browser tests' tree: the synthetic subject written into the build
# folder and catalogued (the CTest fixture browser_tree). Written again when
# either binary is newer than it, so that it is always the current
# writer's subject. Usage: write_tree.sh VAKHUM TREE [WRITER]
# WRITER, when given, is the vakhum binary that writes the subject; VAKHUM
# catalogues it. The sanitized suite (docs/building.md) passes the Release
# binary: under ASan + UBSan the writer takes over 15 minutes.
set -euo pipefail
vakhum=$1
tree=$2
writer=${3:-$1}
if [[ -f $tree/.written && $tree/.written -nt $vakhum && $tree/.written -nt $writer ]]; then
  echo "browser tree: $tree is up to date"
  exit 0
fi
rm -rf "$tree"
"$writer" demo --subject --fe-levels 1,2,3 --fe-bones femur_r,tibia_l --mkdir --quiet -o "$tree"
"$vakhum" db index "$tree" --quiet >/dev/null
touch "$tree/.written"
echo "browser tree: wrote and catalogued $tree"
