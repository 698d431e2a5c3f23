#!/usr/bin/env bash
# the examples show what they say, one case at a time (test_examples.sh EXAMPLES_DIR CASE)
set -uo pipefail
examples="$1"
case_name="$2"
test_name="test_examples.$case_name"
# shellcheck source=cli_expect.sh
source "$(dirname "$0")/cli_expect.sh"

# the ball rolls down the open floor for more than 5 cm (1 degree about each axis: (5/7) g sin(1 deg) ~ 0.12 m/s^2
# along each, so ~7 cm in a second past the servos' start) and ends in a hole
case_roll_on_classic() {
  expect 0 "" -- "$examples/roll_on_classic"
  grep -q "^after [0-9.]* s: hole [0-9]*$" "$work/out" || fail "roll_on_classic does not end in a hole: $(tail -1 "$work/out")"
  local farthest
  farthest=$(sed -n 's/.*, *\([0-9.]*\) mm from the start.*/\1/p' "$work/out" | sort -n | tail -1)
  python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) > 50 else 1)" "${farthest:-0}" ||
    fail "roll_on_classic's ball rolled only ${farthest:-0} mm"
}

run_case
