#pragma once
// Invalid user input: names the offending field (or file:line) and its value.
// The CLI prints what() on one line and exits with status 2.
#include <stdexcept>
#include <string>

namespace synth {

class InputError : public std::runtime_error {
 public:
  InputError(std::string field, std::string value, const std::string& why)
      : std::runtime_error(field + (value.empty() ? "" : " = " + value) + ": " + why),
        field_(std::move(field)),
        value_(std::move(value)),
        why_(why) {}
  const std::string& field() const { return field_; }
  const std::string& value() const { return value_; }
  const std::string& why() const { return why_; }

 private:
  std::string field_;
  std::string value_;
  std::string why_;
};

// A request that is well formed but has no solution (a bound that was missed).
class InfeasibleError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace synth
