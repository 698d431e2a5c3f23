#!/usr/bin/env bash
# copies one library's folder out of the tree, builds it on its own, installs it into a temporary prefix, then builds and runs a consumer project
# that finds it with find_package(... CONFIG REQUIRED). usage: run_consumer_test.sh LIBRARY_SOURCE CONSUMER_SOURCE
set -euo pipefail
library_source="$1"
consumer_source="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# the consumer must find installed data, never the source tree's
unset BRIO_DATA_DIR
jobs="$(nproc 2>/dev/null || echo 2)"
# the library is copied out of the tree first: its folder alone must build (nothing from ../cmake or ../VERSION)
cp -r "$library_source" "$work/source"
library_source="$work/source"
cmake -S "$library_source" -B "$work/library-build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$work/prefix" >/dev/null
cmake --build "$work/library-build" -j "$jobs" >/dev/null
cmake --install "$work/library-build" >/dev/null
cmake -S "$consumer_source" -B "$work/consumer-build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/consumer-build" -j "$jobs" >/dev/null
"$work/consumer-build/consumer"
