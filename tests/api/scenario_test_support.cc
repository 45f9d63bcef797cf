#include "tests/api/scenario_test_support.h"

namespace slopesph::api::testing {

std::vector<std::string> pointers(const ParsedScenario& parsed) {
  std::vector<std::string> list;
  for (const FieldError& e : parsed.errors) list.push_back(e.pointer);
  return list;
}

std::string message_at(const ParsedScenario& parsed, const std::string& pointer) {
  for (const FieldError& e : parsed.errors)
    if (e.pointer == pointer) return e.message;
  return "";
}

std::string describe(const ParsedScenario& parsed) { return errors_to_json(parsed.errors).dump(1); }

}  // namespace slopesph::api::testing
