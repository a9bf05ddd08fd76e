#!/usr/bin/env bash
# Installs what the build needs on a Debian machine, or says how to.
#   tests/ensure_deps.sh           install what is missing (make deps)
#   tests/ensure_deps.sh --check   only print the missing packages, one
#                                  line, nothing when all is present; the
#                                  Makefile runs `make deps` only then
set -u
need=()
have_cmd() { command -v "$1" >/dev/null 2>&1; }
have_pkg() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q 'install ok installed'; }

have_cmd gfortran   || need+=(gfortran)
have_cmd gcc        || need+=(gcc)
have_cmd make       || need+=(make)
have_cmd pkg-config || need+=(pkg-config)
have_cmd objcopy    || need+=(binutils)
have_cmd gnuplot    || need+=(gnuplot-nox)
if have_cmd dpkg-query; then
  have_pkg libgsl-dev  || need+=(libgsl-dev)
  have_pkg libhdf5-dev || need+=(libhdf5-dev)
fi

[ ${#need[@]} -eq 0 ] && exit 0
if [ "${1:-}" = --check ]; then echo "${need[*]}"; exit 0; fi
cmd="apt-get install -y --no-install-recommends ${need[*]}"
if [ "$(id -u)" -eq 0 ] && have_cmd apt-get; then
  echo "ensure_deps: installing ${need[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  { apt-get update -qq && $cmd -qq; } >/tmp/msph-apt.log 2>&1 || {
    echo "ensure_deps: apt-get failed (log: /tmp/msph-apt.log); run as root: apt-get update && $cmd" >&2
    exit 1; }
else
  echo "ensure_deps: missing ${need[*]}; run as root:" >&2
  echo "  apt-get update && $cmd" >&2
  exit 1
fi
