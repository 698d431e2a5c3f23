#pragma once
// a tiny test harness: named cases (TEST_CASE), each listed by ctest and run alone as `test_x --case NAME`
// (tests/CMakeLists.txt registers every TEST_CASE of a file as test_x.NAME); CHECK prints the failing expression
// with the case, file and line, CHECK_NEAR the values; a case that throws fails with the exception's message.

#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

namespace test {

// one named case of a test executable
struct Case {
  const char* name;
  void (*run)();
};

inline std::vector<Case>& registry() {
  static std::vector<Case> cases;
  return cases;
}

// adds a case to the registry at static initialisation, in the order of the file
struct Registration {
  Registration(const char* name, void (*run)()) { registry().push_back({name, run}); }
};

inline std::string& current_case() {
  static std::string name;
  return name;
}

inline int& failure_count() {
  static int n = 0;
  return n;
}

inline void fail(const char* file, int line, const std::string& what) {
  std::fprintf(stderr, "%s: %s:%d: check failed: %s\n", current_case().c_str(), file, line, what.c_str());
  ++failure_count();
}

// the command line of a test executable: --list, --case NAME (else every case), and the arguments left over
struct Options {
  bool list = false;
  std::string only;
  std::vector<std::string> args;
};

inline Options options(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--list") == 0) {
      o.list = true;
    } else if (std::strcmp(argv[i], "--case") == 0 && i + 1 < argc) {
      o.only = argv[++i];
    } else {
      o.args.emplace_back(argv[i]);
    }
  }
  return o;
}

// runs the case o.only (or every case), each reported by name; 0 when every check passed, 1 when one failed, 2 for
// an unknown case
inline int run_cases(const char* suite, const Options& o) {
  if (o.list) {
    for (const Case& c : registry()) std::printf("%s\n", c.name);
    return 0;
  }
  int ran = 0, failed_cases = 0;
  for (const Case& c : registry()) {
    if (!o.only.empty() && o.only != c.name) continue;
    ++ran;
    current_case() = std::string(suite) + "." + c.name;
    const int before = failure_count();
    try {
      c.run();
    } catch (const std::exception& e) {
      fail(__FILE__, __LINE__, std::string("unexpected exception: ") + e.what());
    } catch (...) {
      fail(__FILE__, __LINE__, "unexpected exception of an unknown type");
    }
    const int failures = failure_count() - before;
    if (failures > 0) ++failed_cases;
    std::printf("%s: %s\n", current_case().c_str(),
                failures == 0 ? "passed" : (std::to_string(failures) + " check(s) failed").c_str());
  }
  if (ran == 0) {
    std::fprintf(stderr, "%s: no case named '%s' (--list names them)\n", suite, o.only.c_str());
    return 2;
  }
  std::printf("%s: %d passed, %d failed\n", suite, ran - failed_cases, failed_cases);
  return failed_cases == 0 ? 0 : 1;
}

}  // namespace test

// a named case: a function that the registry runs, alone with --case NAME
#define TEST_CASE(name)                                                    \
  static void name();                                                      \
  static const ::test::Registration name##_registration_(#name, &(name)); \
  static void name()

// a main that runs the file's cases
#define TEST_MAIN(suite) \
  int main(int argc, char** argv) { return ::test::run_cases(suite, ::test::options(argc, argv)); }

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
