#!/usr/bin/env bash
# builds the libraries, brio and the unit and fuzz tests with AddressSanitizer and UndefinedBehaviorSanitizer
# (preset asan: optimised, so that the physics tests stay fast), and runs them; any report fails the run
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset asan >/dev/null
targets=(test_physics test_maze_format test_board_mechanism test_learning_task test_net test_qlearning test_committee
  test_agent_file test_fuzz_parsers brio_cli)
cmake --build --preset asan -j2 --target "${targets[@]}"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --preset asan -R '^(test_physics|test_maze_format|test_board_mechanism|test_learning_task|test_net|test_qlearning|test_committee|test_agent_file|test_fuzz_parsers|test_sweep_shards)$'
