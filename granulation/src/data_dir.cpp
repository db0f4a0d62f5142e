#include "sinterbed/granulation/data_dir.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>

#include "sinterbed/granulation/input_error.hpp"
#include "sinterbed/config/message_text.hpp"

#ifndef SINTERBED_GRANULATION_DATA_DIR
#error "SINTERBED_GRANULATION_DATA_DIR must be defined by granulation/CMakeLists.txt"
#endif

namespace sinterbed::granulation {

using config::messageText;

std::filesystem::path granulationDataDir() {
  if (const char* root = std::getenv("SINTERBED_DATA_DIR"); root != nullptr && *root != '\0') {
    return std::filesystem::path(root) / "granulation";
  }
  // An installed program (PREFIX/bin) finds its data in PREFIX/share/sinterbed.
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    const auto installed = self.parent_path().parent_path() / "share" / "sinterbed" / "granulation";
    if (std::filesystem::is_directory(installed / "materials", error)) return installed;
  }
  return std::filesystem::path(SINTERBED_GRANULATION_DATA_DIR);
}

std::filesystem::path materialsDir() { return granulationDataDir() / "materials"; }
std::filesystem::path blendsDir() { return granulationDataDir() / "blends"; }

std::vector<std::string> availableNames(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
    if (entry.is_regular_file() && entry.path().extension() == ".toml") {
      names.push_back(entry.path().stem().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::filesystem::path findNamedFile(const std::filesystem::path& dir, std::string_view name,
                                    std::string_view kind) {
  const std::vector<std::string> names = availableNames(dir);
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    throw InputError(fmt::format("unknown {} '{}': available: {} (in {})", kind, messageText(name),
                                 names.empty() ? std::string("none") : fmt::format("{}", fmt::join(names, ", ")),
                                 dir.string()));
  }
  return dir / (std::string(name) + ".toml");
}

}  // namespace sinterbed::granulation
