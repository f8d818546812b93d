# Sourced by CLI test scripts: make_small_tree ROOT STAGE EXAMPLE_PGD builds a
# small VAKHUM tree (guide chapter I) in ROOT, staging its files in STAGE.
make_small_tree() {
  local root=$1 stage=$2 example=$3
  # The tree: DOC, an STL archive, a registered PGD in smoothed/, a landmarks
  # archive with an alignment, zipped by Python's zipfile (an independent writer).
  mkdir -p "$root/DOC" "$stage/stl" "$stage/pgd/smoothed" "$stage/landmarks"
  printf '%%PDF-1.4\n%%a guide\n' >"$root/DOC/VAKHUM-0-How-To-Use.pdf"
  cat >"$stage/stl/femur_r.stl" <<'EOF'
solid tetra
facet normal 0 0 -1
outer loop
vertex 0 0 0
vertex 0 20 0
vertex 10 0 0
endloop
endfacet
facet normal 0 -1 0
outer loop
vertex 0 0 0
vertex 10 0 0
vertex 0 0 30
endloop
endfacet
facet normal -1 0 0
outer loop
vertex 0 0 0
vertex 0 0 30
vertex 0 20 0
endloop
endfacet
facet normal 1 1 1
outer loop
vertex 10 0 0
vertex 0 20 0
vertex 0 0 30
endloop
endfacet
endsolid tetra
EOF
  cp "$example" "$stage/pgd/smoothed/vakhum_subj006-025jump.pgd"
  printf '1 0 0 12.5\n0 1 0 0\n0 0 1 0\n0 0 0 1\n' >"$stage/landmarks/vakhum_subj006_alignment.txt"
  python3 - "$stage" "$root" <<'PY'
import os, sys, zipfile
stage, root = sys.argv[1], sys.argv[2]
for folder, archive in (("stl", "DATA/vakhum_stl/subj006_femur_r_full.zip"),
                      ("pgd", "DATA/vakhum_pgd_register/subj006-025.zip"),
                      ("landmarks", "DATA/vakhum_landmarks/subj006.zip")):
  target = os.path.join(root, archive)
  os.makedirs(os.path.dirname(target), exist_ok=True)
  with zipfile.ZipFile(target, "w", zipfile.ZIP_DEFLATED) as z:
      base = os.path.join(stage, folder)
      for d, _, files in os.walk(base):
          for name in files:
              z.write(os.path.join(d, name), os.path.relpath(os.path.join(d, name), base))
PY
}
