#pragma once
// Writing results: atomically (temporary file, then rename), so a reader never
// sees a partial file and a failed run leaves nothing behind.

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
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
  /// The text so far, handed over (the table is then empty; a streamed file appends it).
  [[nodiscard]] std::string take() { return std::exchange(text_, std::string()); }
  void write(const std::filesystem::path& path) const;

 private:
  std::size_t columns_;
  std::string text_;
};

/// A file written piece by piece as a run goes and published atomically: an
/// unnamed file (O_TMPFILE) in the destination's folder, or `path.tmp-<pid>`
/// where the filesystem has none, linked in by publish(). Nothing is made
/// before the first append (then the folder is created). Destroyed
/// unpublished, it leaves no file (the named temporary is removed). Appends
/// are buffered (64 kB); a write that fails (a full disk) throws
/// config::ConfigError naming the path, as writeFileAtomically does.
class StreamedFile {
 public:
  explicit StreamedFile(std::filesystem::path path);
  ~StreamedFile();
  StreamedFile(const StreamedFile&) = delete;
  StreamedFile& operator=(const StreamedFile&) = delete;
  void append(std::string_view text);
  /// Flushes and links the file in under its name (an empty file if nothing was appended).
  void publish();
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  void open();
  void flush();
  std::filesystem::path path_;
  std::filesystem::path temporary_;  ///< the named temporary (empty: unnamed, or not open)
  int fd_ = -1;
  std::string buffer_;
};

/// Shortest round-trip decimal form of a number (same as the config dump).
std::string formatCell(double value);

}  // namespace swarmtrack::io
