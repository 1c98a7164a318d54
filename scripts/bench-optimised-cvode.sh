#!/usr/bin/env bash
# An experiment, not part of the build or the tests: how fast hstdyn runs on an optimised CVODE.
#
# Debian 12's libsundials is compiled at -O0. This script fetches Debian's own source of the same
# release (sundials 6.4.1+dfsg1, with apt-get source and a private source list under build/, the
# system's apt configuration untouched), builds CVODE alone in Release (a few seconds), builds hstdyn
# against it in build-optimised-cvode/ and runs the benchmarks there. The solver's results are the
# same bits; only the time changes (docs/performance.md).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
work="$root/build/optimised-cvode"
mkdir -p "$work/apt/lists/partial" "$work/apt/cache/archives/partial" "$work/src"
echo "deb-src http://deb.debian.org/debian bookworm main" > "$work/apt/sources.list"
apt_opts=(-o "Dir::Etc::sourcelist=$work/apt/sources.list" -o Dir::Etc::sourceparts=/nonexistent
          -o "Dir::State::Lists=$work/apt/lists" -o "Dir::Cache=$work/apt/cache"
          -o Debug::NoLocking=1)
version=$(dpkg-query -W -f='${Version}' libsundials-dev)
if [ ! -d "$work/src/sundials-6.4.1" ]; then
  apt-get "${apt_opts[@]}" update -qq
  (cd "$work/src" && apt-get "${apt_opts[@]}" source --download-only "sundials=$version")
  tar -C "$work/src" -xf "$work/src"/sundials_*.orig.tar.xz
fi
cmake -S "$work/src/sundials-6.4.1" -B "$work/build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_INSTALL_PREFIX="$work/prefix" -DBUILD_ARKODE=OFF -DBUILD_CVODES=OFF -DBUILD_IDA=OFF \
  -DBUILD_IDAS=OFF -DBUILD_KINSOL=OFF -DBUILD_STATIC_LIBS=OFF -DEXAMPLES_ENABLE_C=OFF \
  -DEXAMPLES_INSTALL=OFF >/dev/null
cmake --build "$work/build" -j2 >/dev/null
cmake --install "$work/build" >/dev/null
cmake -S "$root" -B "$root/build-optimised-cvode" -DCMAKE_BUILD_TYPE=Release \
  -DSUNDIALS_DIR="$work/prefix/lib/cmake/sundials" >/dev/null
cmake --build "$root/build-optimised-cvode" -j2 --target hstdyn_bench hstdyn_cli
ldd "$root/build-optimised-cvode/bench/hstdyn_bench" | grep sundials_cvode
"$root/build-optimised-cvode/bench/hstdyn_bench" "$@"
