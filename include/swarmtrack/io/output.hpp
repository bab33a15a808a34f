#pragma once
// Writing results: atomically (temporary file, then rename), so a reader never
// sees a partial file and a failed run leaves nothing behind.

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace swarmtrack::io {

/// Writes `content` to `path` as an unnamed file (O_TMPFILE) linked in when
/// complete, or, where the filesystem has none, via `path.tmp-<pid>` and
/// rename. Creates parent directories. A write that fails (a full disk)
/// throws config::ConfigError naming the path and leaves no file.
void writeFileAtomically(const std::filesystem::path& path, std::string_view content);

/// JSON text with 2-space indent and a final newline. Non-finite numbers are
/// rejected (InternalError naming the key), so outputs never hold NaN.
std::string toJsonText(const nlohmann::json& value);

void writeJson(const std::filesystem::path& path, const nlohmann::json& value);

/// A CSV table built in memory and written atomically.
class CsvTable {
 public:
  explicit CsvTable(std::vector<std::string> header);
  CsvTable& row(const std::vector<double>& values);
  /// A row of preformatted cells.
  CsvTable& rowText(const std::vector<std::string>& cells);
  [[nodiscard]] std::string text() const { return text_; }
  void write(const std::filesystem::path& path) const;

 private:
  std::size_t columns_;
  std::string text_;
};

/// Shortest round-trip decimal form of a number (same as the config dump).
std::string formatCell(double value);

}  // namespace swarmtrack::io
