#!/usr/bin/env bash
# Installs what sinew needs to build, test and compare on Debian 12 (run as root).
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config
  libopenimageio-dev openimageio-tools libpng-dev zlib1g-dev libfreetype-dev libfontconfig-dev libjpeg62-turbo-dev fonts-urw-base35
  libedit-dev libgtest-dev libgmock-dev libbenchmark-dev libharfbuzz-dev
  # the Python bindings (python/)
  python3-dev pybind11-dev python3-numpy
  # sinew serve (cli/serve.cpp) and the JSON of the server and of sinew batch's report
  libcpp-httplib-dev nlohmann-json3-dev
)
test_packages=(ghostscript poppler-utils librsvg2-bin qpdf clang-14 libfuzzer-14-dev libclang-rt-14-dev hyperfine python3-pytest
  # sinew.dask on a local cluster (python.dask)
  python3-distributed
  # the producers of testsuite/producers (real-world PostScript, compared page by page with gs)
  groff enscript a2ps python3-cairo python3-matplotlib imagemagick texlive-latex-base
  texlive-pictures texlive-fonts-recommended lmodern fonts-dejavu-core fonts-noto-cjk)
# The man page is written from the docs by a Python script (packaging/md2man.py).
packages+=(python3)
# cpack -G DEB (dpkg-shlibdeps) and the install tests: the .deb in a debootstrap chroot
# (install.debian_package, skipped without debootstrap), the installed man page (install.layout).
test_packages+=(dpkg-dev debootstrap curl file man-db)
# The browser editor (web/): node and npm bundle it (npm ci fetches its pinned packages from the
# npm registry); its browser tests drive Debian's Chromium. node and npm are wanted as commands:
# a node from elsewhere (e.g. NodeSource's nodejs, which brings its own npm) will do.
test_packages+=(chromium)
want=("${packages[@]}")
command -v node >/dev/null || want+=(nodejs)
command -v npm >/dev/null || want+=(npm)
if [ "${1:-}" = "--test" ]; then want+=("${test_packages[@]}"); fi
missing=()
for p in "${want[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq "${missing[@]}"
fi
# The editor's packages, as the lockfile pins them (web/package-lock.json).
web="$(cd "$(dirname "$0")/../web" && pwd)"
if [ ! -d "$web/node_modules" ] || [ "$web/package-lock.json" -nt "$web/node_modules/.package-lock.json" ]; then
  (cd "$web" && npm ci --no-audit --no-fund)
fi
