#!/usr/bin/env bash
# The browser tests' tree: the synthetic subject written into the build
# folder and catalogued (the CTest fixture browser_tree). Written again when
# the vakhum binary is newer than it, so that it is always the current
# writer's subject. Usage: write_tree.sh VAKHUM TREE
set -euo pipefail
vakhum=$1
tree=$2
if [[ -f $tree/.written && $tree/.written -nt $vakhum ]]; then
  echo "browser tree: $tree is up to date"
  exit 0
fi
rm -rf "$tree"
"$vakhum" demo --subject --fe-levels 1,2,3 --mkdir --quiet -o "$tree"
"$vakhum" db index "$tree" --quiet >/dev/null
touch "$tree/.written"
echo "browser tree: wrote and catalogued $tree"
