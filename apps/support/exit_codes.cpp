#include "exit_codes.hpp"

#include "usage_error.hpp"

#include <exception>
#include <iostream>
#include <stdexcept>

namespace brio::app {

int report_error(const std::string& program, std::exception_ptr error) {
  try {
    std::rethrow_exception(error);
  } catch (const UsageError& e) {
    std::cerr << program << ": error: " << e.what() << "\n";
    return exit_bad_input;
  } catch (const InstabilityError& e) {
    std::cerr << program << ": error: " << e.what() << "\n";
    return exit_failure;
  } catch (const std::runtime_error& e) {
    // the libraries' errors (bad files, values, shapes): already located messages are printed as they are
    const std::string what = e.what();
    std::cerr << (what.find(": error: ") != std::string::npos ? what : program + ": error: " + what) << "\n";
    return exit_bad_input;
  } catch (const std::exception& e) {
    std::cerr << program << ": internal error: " << e.what() << "\n";
    return exit_failure;
  }
}

int run_main(const std::string& program, CLI::App& app, const std::function<int()>& body,
             const std::string& usage_hint) {
  try {
    return body();
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << program << ": error: " << e.what() << "\n" << usage_hint << "\n";
    return exit_bad_input;
  } catch (...) {
    return report_error(program, std::current_exception());
  }
}

}  // namespace brio::app
