#pragma once
// the learning layer's own errors; a front end names them by its flags (brio: cli_support, brio-view: main)

#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

namespace brio::learning {

/// bad input given to the learning layer: input() names it in the layer's terms (a parameter's name, "learner",
/// "area", "measure", "shard", "checkpoint", "agent", ...; empty where detail() names its file and line), detail()
/// says what is wrong; what() is "INPUT: DETAIL"
class InputError : public std::runtime_error {
public:
  InputError(std::string input, std::string detail);
  /// the input in the learning layer's terms; a front end's table maps it to the flag that gave it
  const std::string& input() const noexcept { return input_; }
  /// what is wrong with it, without the input's name
  const std::string& detail() const noexcept { return detail_; }

private:
  std::string input_;
  std::string detail_;
};

/// how a front end names one input: the flag that gives it (empty: none) and what a user does next (may be empty)
struct InputName {
  std::string_view input;
  std::string_view flag;
  std::string_view hint;
};

/// e's message in a front end's words: "FLAG: DETAIL; HINT" for an input the table names, what() otherwise (a
/// parameter's name, as --set, --param and brio parameters spell it, or a file's place)
std::string named_by(const InputError& e, std::span<const InputName> names);

/// true for the errors bad input raises: InputError and the libraries' brio::Error (a maze file's ParseError
/// among them) and qcon::Error, so that a front end that cannot include both libraries tells them apart
bool is_bad_input(const std::exception& e) noexcept;

/// a run that became unstable (a learner or a simulation that diverged); what() names the run and a remedy
struct InstabilityError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace brio::learning
