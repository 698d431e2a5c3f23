#pragma once
// a tiny test harness: CHECK prints the failing expression with file and line; main returns failures().

#include <cmath>
#include <cstdio>
#include <string>

namespace test {

inline int& failure_count() {
  static int n = 0;
  return n;
}

inline void fail(const char* file, int line, const std::string& what) {
  std::fprintf(stderr, "%s:%d: check failed: %s\n", file, line, what.c_str());
  ++failure_count();
}

inline int finish(const char* name) {
  if (failure_count() == 0) {
    std::printf("%s: all checks passed\n", name);
    return 0;
  }
  std::printf("%s: %d check(s) failed\n", name, failure_count());
  return 1;
}

}  // namespace test

#define CHECK(expr)                                       \
  do {                                                    \
    if (!(expr)) ::test::fail(__FILE__, __LINE__, #expr); \
  } while (0)

// checks |actual - expected| <= tolerance and prints the numbers when it is not
#define CHECK_NEAR(actual, expected, tolerance)                                                                      \
  do {                                                                                                               \
    const double a_ = (actual), e_ = (expected), t_ = (tolerance);                                                   \
    if (!(std::abs(a_ - e_) <= t_)) {                                                                                \
      ::test::fail(__FILE__, __LINE__,                                                                               \
                   std::string(#actual) + " = " + std::to_string(a_) + ", expected " + std::to_string(e_) + " +- " + \
                       std::to_string(t_));                                                                          \
    }                                                                                                                \
  } while (0)

// checks that the statement throws an exception of type E
#define CHECK_THROWS(E, statement)                                                      \
  do {                                                                                  \
    bool thrown_ = false;                                                               \
    try {                                                                               \
      statement;                                                                        \
    } catch (const E&) {                                                                \
      thrown_ = true;                                                                   \
    }                                                                                   \
    if (!thrown_) ::test::fail(__FILE__, __LINE__, "expected " #E " from " #statement); \
  } while (0)
