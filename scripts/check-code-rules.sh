#!/usr/bin/env bash
# the house rules a reviewer would otherwise check by hand (CONTRIBUTING.md), run by ctest as test_code_rules:
#   1. no function is over 120 lines (clang-tidy's readability-function-size; a data table says so with NOLINT);
#   2. std::thread appears only in the one thread pool (apps/learning/work_pool.*);
#   3. the seam: no app file outside apps/learning includes both libraries;
#   4. no committed JSON or CSV records a scratch path of the machine it ran on (/tmp/...);
#   5. the learning layer throws its own errors (learning_errors.hpp), not the front ends' UsageError, and its
#      messages name no flag: a front end names each input by its flag (learning::named_by).
# usage: check-code-rules.sh BUILD_DIR (a configured build with compile_commands.json)
set -uo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:?usage: check-code-rules.sh BUILD_DIR}"
failures=0
fail() { echo "check-code-rules: FAIL: $*" >&2; failures=$((failures + 1)); }
cd "$root" || exit 1

if ! command -v clang-tidy >/dev/null; then
  fail "clang-tidy is missing (Debian: apt-get install clang-tidy; scripts/setup-debian.sh installs it)"
elif [ ! -f "$build/compile_commands.json" ]; then
  fail "$build/compile_commands.json is missing: configure the build first"
else
  mapfile -t sources < <(python3 -c '
import json, sys
print("\n".join(sorted({e["file"] for e in json.load(open(sys.argv[1])) if "/build/" not in e["file"]})))' \
    "$build/compile_commands.json")
  report="$(mktemp)"
  trap 'rm -f "$report"' EXIT
  printf '%s\n' "${sources[@]}" | xargs -P "$(nproc)" -n 4 clang-tidy -p "$build" --quiet \
    -checks='-*,readability-function-size' \
    -config='{CheckOptions: [{key: readability-function-size.LineThreshold, value: 120}]}' 2>/dev/null |
    grep 'warning: function' | sort -u >"$report"
  while read -r line; do fail "over 120 lines: ${line#"$root"/}"; done <"$report"
fi

while read -r file; do
  fail "$file uses std::thread: run work on learning::WorkPool (apps/learning/work_pool.hpp)"
done < <(git ls-files '*.cpp' '*.hpp' '*.h' | grep -v '^apps/learning/work_pool\.' | xargs grep -l 'std::thread\b')

while read -r file; do
  if grep -q '#include <brio/' "$file" && grep -q '#include <qcon/' "$file"; then
    fail "$file includes both libraries: only apps/learning may (docs/architecture.md, the seam)"
  fi
done < <(git ls-files 'apps/*.cpp' 'apps/*.hpp' | grep -v '^apps/learning/')

while read -r file; do
  fail "$file records a scratch path (/tmp/...): write paths relative to the repository"
done < <(git ls-files '*.json' '*.csv' | xargs grep -l '"/tmp/\|,/tmp/' 2>/dev/null)

while read -r file; do
  fail "$file: the learning layer throws learning::InputError, not the front ends' UsageError"
done < <(git ls-files 'apps/learning/*' | xargs grep -l 'UsageError\|usage_error\.hpp')
# an error built with a flag in its text (help texts and the default tables name flags: they are what brio
# parameters shows)
while read -r hit; do
  fail "$hit: an error of the learning layer names a flag; throw learning::InputError with the input's name"
done < <(git ls-files 'apps/learning/*.cpp' | xargs grep -n -A2 'Error(' | grep -Ev '^[^ ]+[-:][0-9]+[-:][[:space:]]*//' |
  grep -e '--[a-z]')

if [ "$failures" -gt 0 ]; then
  echo "check-code-rules: $failures failed" >&2
  exit 1
fi
echo "check-code-rules: passed"
