#pragma once
// JSON from user input, read one way for every document: any parse failure
// (syntax, a number too large for a double, ...), a value nested deeper than
// kMaxJsonDepth and a key given twice in one object are InputErrors naming
// the field (option or file) and value.
#include <string>
#include <unordered_set>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/input_error.h"
#include "common/read_file.h"

namespace synth {

// Deeper than any document synth writes (a design.json is 6 levels deep);
// a limit keeps the parser and every reader after it within the stack.
constexpr int kMaxJsonDepth = 64;

namespace json_reading {

struct Refused {
  std::string why;
};

// Objects and arrays open while parsing, each object with its keys so far.
class Structure {
 public:
  void open(bool object) {
    if (static_cast<int>(open_.size()) >= kMaxJsonDepth) {
      throw Refused{"nested deeper than " + std::to_string(kMaxJsonDepth) + " levels"};
    }
    open_.push_back({object, {}});
  }
  void close() { open_.pop_back(); }
  void key(const std::string& k) {
    if (!open_.back().keys.insert(k).second) throw Refused{"the key \"" + k + "\" is given twice in one object"};
  }

 private:
  struct Open {
    bool object;
    std::unordered_set<std::string> keys;
  };
  std::vector<Open> open_;
};

}  // namespace json_reading

// `text` as JSON; a failure is an InputError(field, value, "not valid JSON: ...").
inline nlohmann::json parse_json_text(const std::string& text, const std::string& field, const std::string& value) {
  using nlohmann::json;
  json_reading::Structure structure;
  const json::parser_callback_t track = [&structure](int, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start: structure.open(true); break;
      case json::parse_event_t::array_start: structure.open(false); break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end: structure.close(); break;
      case json::parse_event_t::key: structure.key(parsed.get<std::string>()); break;
      case json::parse_event_t::value: break;
    }
    return true;
  };
  try {
    return json::parse(text, track);
  } catch (const json::exception& e) {
    throw InputError(field, value, std::string("not valid JSON: ") + e.what());
  } catch (const json_reading::Refused& r) {
    throw InputError(field, value, "not valid JSON: " + r.why);
  }
}

// The file at `path`, given by `option`.
inline nlohmann::json read_json_file(const std::string& path, const std::string& option) {
  return parse_json_text(read_text_file(path, option), option, path);
}

}  // namespace synth
