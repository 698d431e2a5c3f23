#!/usr/bin/env bash
# the tests on a fresh Debian 12 machine (README; CI runs exactly this): install what is missing, build, run every
# ctest case (the house rules among them), then the whole suite again under ASan and UBSan, the threaded tests
# under TSan, and the fuzzers (scripts/sanitizer-tests.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-debian.sh
cmake --preset default -DBRIO_PYTHON=ON
cmake --build --preset default -j2
ctest --preset default
bash scripts/sanitizer-tests.sh
