#include "skylink/client/gnuplot.hpp"

#include <spdlog/spdlog.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace skylink::client {

bool run_gnuplot(const std::string& script_path) {
  // Scripts name their data files relative to their own folder.
  const std::filesystem::path script(script_path);
  const std::string folder = script.parent_path().empty() ? "." : script.parent_path().string();
  const std::string command =
      "cd '" + folder + "' && gnuplot '" + script.filename().string() + "' 2>&1";
  const int status = std::system(command.c_str());
  if (status == -1 || !WIFEXITED(status)) {
    spdlog::error("plot: could not run gnuplot for {}", script_path);
    return false;
  }
  const int code = WEXITSTATUS(status);
  if (code == 127) {
    spdlog::error("plot: gnuplot not found; install it with scripts/install-deps.sh");
    return false;
  }
  if (code != 0) {
    spdlog::error("plot: gnuplot exited with {} on {}", code, script_path);
    return false;
  }
  return true;
}

bool write_and_run_gnuplot(const std::string& script_path, const std::string& script) {
  std::ofstream out(script_path);
  out << script;
  out.close();
  if (!out) {
    spdlog::error("plot: cannot write {}", script_path);
    return false;
  }
  return run_gnuplot(script_path);
}

}  // namespace skylink::client
