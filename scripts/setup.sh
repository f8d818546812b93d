#!/usr/bin/env bash
# Installs the Debian packages vakhum needs to build and test.
# Idempotent: when every package is already installed it does nothing.
#   scripts/setup.sh          build and test dependencies
#   scripts/setup.sh --bench  also the peers the benchmarks compare against
#   scripts/setup.sh --fuzz   also the clang fuzzing toolchain (scripts/fuzz.sh)
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev          # small fixed-size linear algebra (rotations, frames)
  libcli11-dev           # command-line parsing of the `vakhum` CLI
  nlohmann-json3-dev     # --json output
  zlib1g-dev             # gzip-compressed VRML (.wrl.gz), .nii.gz
  libgdcm-dev            # DICOM reading and decoding of the CT datasets (guide chapter II)
  libpng-dev             # CT slice images (vakhum ct slice)
  libzip-dev             # the DATA section's .zip archives, read in place (guide chapter I)
  libsqlite3-dev         # the repository catalog (SQLite with FTS5 full-text search)
  libpqxx-dev            # the catalog's second backend, PostgreSQL, shared by several `vakhum serve` (docs/deployment.md)
  postgresql             # the throwaway PostgreSQL 15 cluster scripts/test.sh starts for that backend's tests
  libssl-dev             # SHA-256 of every catalog entry (OpenSSL EVP)
  libtiff-dev            # the TIFF image of each FE mesh (guide chapter IV: vakhum fe render)
  libfreetype-dev        # text on rendered pictures (titles, colour-bar labels)
  libboost-dev           # the website's HTTP server, Boost.Beast (header-only; vakhum serve)
  curl                   # the server's API tests drive it over HTTP (tests/cli/serve_cli_tests.sh)
  fonts-dejavu-core      # the font of that text (DejaVu Sans)
  libcmark-gfm-dev libcmark-gfm-extensions-dev  # the website's DOC pages from markdown (GFM tables)
  libgtest-dev libgmock-dev  # unit tests
  python3                # CLI tests compare against small Python checks
  python3-dev pybind11-dev  # the Python module vakhum (python/, docs/python.md)
  python3-pytest python3-numpy  # its tests (tests/python), and the arrays it returns
  python3-meshio         # independent STL reader the conformance tests compare with
  python3-pydicom        # independent DICOM decoder the CT conformance tests compare with
  python3-nibabel        # independent NIfTI reader for the CT export test (skipped without it)
  python3-scipy          # scipy.signal.filtfilt, the reference of the smoothing test
  python3-vtk9           # VTK reads back the NRRD export and the bake's .pvd series (a skip fails with CI=true)
  view3dscene            # its tovrmlx3d parses the synthetic subject's VRML and H-Anim files (tests/cli/demo_cli_tests.sh)
  chromium               # the browser the website's tests drive (tests/browser, playwright-core)
  nodejs                 # runs those tests; npm installs web/'s pinned packages (three, uplot, playwright-core)
)
if [[ " $* " == *" --bench "* ]]; then
  packages+=(libbenchmark-dev python3-numpy python3-vtk9 libmeshoptimizer-dev
             wrk nginx-light)  # bench/serve_bench.sh: load on vakhum serve side by side with nginx
fi
if [[ " $* " == *" --fuzz "* ]]; then
  packages+=(
    clang                # clang 14: the fuzz build (ASan + UBSan + libFuzzer) in build-fuzz/
    libfuzzer-14-dev     # libFuzzer, the engine of the harnesses in tests/fuzz/
    libclang-rt-14-dev   # clang's sanitizer runtimes (ASan, UBSan)
    ccache               # the fuzz build reuses its objects from one run to the next
    ninja-build          # its generator: the harnesses compile beside the library's last batches
  )
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [[ ${#missing[@]} -gt 0 ]]; then
  echo "setup: installing ${missing[*]}" >&2
  if [[ $(id -u) -ne 0 ]]; then SUDO=sudo; else SUDO=; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  # Debian's nodejs comes without npm (NodeSource's includes it, and conflicts with Debian's npm package).
  command -v npm >/dev/null || $SUDO apt-get install -y -qq --no-install-recommends npm >/dev/null
fi

# The website's JavaScript packages at the versions of web/package-lock.json,
# into web/node_modules (served by `vakhum serve` as /vendor/...). Skipped when
# node_modules was installed from this very lock file.
web=$(cd "$(dirname "$0")/../web" && pwd)
stamp=$web/node_modules/.vakhum-lock.sha256
lock_sum=$(sha256sum "$web/package-lock.json" | cut -d' ' -f1)
if [[ ! -f $stamp || $(cat "$stamp") != "$lock_sum" ]]; then
  echo "setup: npm ci in web/" >&2
  npm ci --prefix "$web" --no-audit --no-fund --loglevel=error >/dev/null
  echo "$lock_sum" > "$stamp"
fi
