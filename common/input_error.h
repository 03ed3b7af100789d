#pragma once
// Invalid user input: names the offending field (or file:line) and its value.
// The CLI prints what() on one line and exits with status 2: what()
// quotes the field, the value and the reason through printable()
// (common/message_text.h), escaped and the value cut to 200 bytes; field()
// and value() keep them as given.
#include <stdexcept>
#include <string>

#include "common/message_text.h"

namespace synth {

class InputError : public std::runtime_error {
 public:
  InputError(std::string field, std::string value, const std::string& why)
      : std::runtime_error(printable(field, 1000) + (value.empty() ? "" : " = " + printable(value)) + ": " +
                           printable(why, 4000)),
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

// `why` with each option it refers to in backquotes (`height_m`) named by
// `name` (as a flag, as section.key); one it names "" stays as it is.
template <typename Name>
std::string with_keys_named(const std::string& why, Name&& name) {
  std::string out;
  size_t at = 0;
  for (size_t open; (open = why.find('`', at)) != std::string::npos;) {
    const size_t close = why.find('`', open + 1);
    if (close == std::string::npos) break;
    const std::string renamed = name(why.substr(open + 1, close - open - 1));
    out += why.substr(at, open - at) + (renamed.empty() ? why.substr(open, close - open + 1) : renamed);
    at = close + 1;
  }
  return out + why.substr(at);
}

// A dead end deep inside a computation (a linkage that does not close, a
// roller that loses its cam): thrown there, and turned into an infeasible
// Outcome by the stage that called it (outcome_of, common/outcome.h). The
// command line reports one that reaches it as infeasible (exit 3).
class InfeasibleError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace synth
