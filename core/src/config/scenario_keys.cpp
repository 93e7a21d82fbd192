// The dotted path of every scenario key, from the same field list the reader and writer use.
#include "scenario_fields.hpp"
#include "skylink/config/load_scenario.hpp"

namespace skylink {

namespace {

class KeyCollector {
 public:
  KeyCollector(std::vector<std::string>& keys, std::string prefix)
      : keys_(keys), prefix_(std::move(prefix)) {}

  template <class T>
  void field(const char* key, T&) {
    keys_.push_back(prefix_ + key);
  }

  template <class Section>
  void section(const char* key, Section& config) {
    KeyCollector nested(keys_, prefix_ + key + ".");
    config_detail::visit_fields(config, nested);
  }

 private:
  std::vector<std::string>& keys_;
  std::string prefix_;
};

}  // namespace

std::vector<std::string> scenario_key_paths() {
  std::vector<std::string> keys;
  Scenario scenario;
  KeyCollector collector(keys, "");
  config_detail::visit_fields(scenario, collector);
  return keys;
}

}  // namespace skylink
