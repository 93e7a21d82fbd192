#include "skylink/client/output_files.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "skylink/config/load_scenario.hpp"

namespace skylink::client {

void ensure_directory(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create output folder " + dir + ": " + ec.message());
}

void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path);
}

void write_json_file(const std::string& path, const nlohmann::json& json) {
  write_text_file(path, json.dump(2) + "\n");
}

void write_effective_scenario(const std::string& dir, const Scenario& scenario) {
  write_text_file(dir + "/scenario.yaml", scenario_to_yaml(scenario));
}

}  // namespace skylink::client
