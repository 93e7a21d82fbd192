#include "option_checks.hpp"

#include <algorithm>
#include <cctype>

namespace skylink::cli {

CLI::Validator whole_number() {
  return CLI::Validator(
      [](const std::string& text) -> std::string {
        const bool digits = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
          return std::isdigit(static_cast<unsigned char>(c)) != 0;
        });
        return digits ? std::string() : "got " + text + ", allowed a whole number >= 0";
      },
      "INT >= 0");
}

}  // namespace skylink::cli
