"""The Python tests' harness, as tests/check.hpp is the C++ tests': each test_NAME function of a file is a ctest case
of its own (tests/CMakeLists.txt), run alone as `python3 FILE --case NAME`; a failing assert or an exception fails
it with its message."""

import sys
import traceback


class Skip(Exception):
    """Raised by a case that cannot run here (a missing optional package): the case exits 77, which ctest reports
    as skipped, with the reason printed."""


def run(namespace):
    """Runs the case named by --case (or every case) of the calling file's namespace; exits 1 on a failure."""
    cases = {k[5:]: v for k, v in namespace.items() if k.startswith("test_") and callable(v)}
    args = sys.argv[1:]
    chosen = [args[args.index("--case") + 1]] if "--case" in args else list(cases)
    failed = skipped = 0
    for name in chosen:
        if name not in cases:
            print(f"no case {name!r}; cases: {', '.join(cases)}", file=sys.stderr)
            sys.exit(2)
        try:
            cases[name]()
            print(f"{name}: passed")
        except Skip as e:
            skipped += 1
            print(f"{name}: skipped: {e}", file=sys.stderr)
        except Exception:
            failed += 1
            traceback.print_exc()
            print(f"{name}: FAILED", file=sys.stderr)
    sys.exit(1 if failed else 77 if skipped == len(chosen) else 0)


def raises(kind, phrase, f, *args, **kwargs):
    """Asserts that f(*args, **kwargs) raises kind with phrase in its message."""
    try:
        f(*args, **kwargs)
    except kind as e:
        assert phrase in str(e), f"{kind.__name__} without {phrase!r}: {e}"
        return str(e)
    except Exception as e:
        raise AssertionError(f"expected {kind.__name__} ({phrase!r}), got {type(e).__name__}: {e}")
    raise AssertionError(f"expected {kind.__name__} ({phrase!r}), nothing raised")
