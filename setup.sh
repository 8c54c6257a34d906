#!/usr/bin/env bash
# The one entry point: install what is missing, build, then run the main job or the tests.
#   bash setup.sh run            install, build (release), run the main job
#   bash setup.sh test           install, build (release), run the whole test suite (CTest)
#   bash setup.sh test --preset asan   the same under AddressSanitizer + UBSan
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"

usage() { echo "usage: bash setup.sh run|test|build [--preset release|asan|debug|fuzz]" >&2; exit 2; }
[ $# -ge 1 ] || usage
action=$1; shift
preset=release
while [ $# -gt 0 ]; do
  case $1 in
    --preset) [ $# -ge 2 ] || usage; preset=$2; shift 2 ;;
    *) usage ;;
  esac
done
case $preset in release|asan|debug|fuzz) ;; *) usage ;; esac

install_packages() {
  local missing=()
  while read -r pkg; do
    [ -z "$pkg" ] || [ "${pkg#\#}" != "$pkg" ] && continue
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed' || missing+=("$pkg")
  done < tools/packages.txt
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "setup: installing ${missing[*]}"
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "setup: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
    sudo=(sudo)
  fi
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

build() {
  # Paths relative to the checkout, so that ccache hits across clones (CI builds a fresh one).
  export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true
  cmake --preset "$preset" >/dev/null
  if [ "$preset" = fuzz ]; then
    cmake --build --preset fuzz --target ssl_fuzzers  # the suites themselves run in the other presets
  else
    cmake --build --preset "$preset"
  fi
}

install_packages
build
case $action in
  build) ;;
  test) ctest --preset "$preset" ;;
  run) bash tools/main_job.sh "build/$preset" ;;
  *) usage ;;
esac
