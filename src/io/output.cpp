#include "swarmtrack/io/output.hpp"

#include "swarmtrack/core/check.hpp"
#include "swarmtrack/core/config/archive.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <utility>

namespace swarmtrack::io {

namespace {

// Everything of `content` to `fd`; false (errno set) on a short write.
bool writeAll(int fd, std::string_view content) {
  while (!content.empty()) {
    const ssize_t wrote = ::write(fd, content.data(), content.size());
    if (wrote < 0 && errno == EINTR) continue;
    if (wrote <= 0) return false;
    content.remove_prefix(static_cast<std::size_t>(wrote));
  }
  return true;
}

[[noreturn]] void failWrite(const std::filesystem::path& path, int code) {
  throw config::ConfigError("cannot write " + path.string() + ": " + std::strerror(code));
}

// Renames `temporary` over `path`; removes it and throws when that fails.
void renameOver(const std::filesystem::path& temporary, const std::filesystem::path& path) {
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    throw std::runtime_error("cannot rename " + temporary.string() + " to " + path.string());
  }
}

// Links the unnamed file `fd` in under `path`, through a temporary name and a
// rename where a file of that name exists already, and closes `fd`. 0, or
// linkat's errno.
int linkUnder(int fd, const std::filesystem::path& path) {
  std::error_code error;
  const bool exists = std::filesystem::exists(path, error);
  std::filesystem::path linked = path;
  if (exists) linked += ".tmp-" + std::to_string(::getpid());
  const std::string self = "/proc/self/fd/" + std::to_string(fd);
  const int status = ::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, linked.c_str(), AT_SYMLINK_FOLLOW);
  const int linkError = errno;
  ::close(fd);
  if (status != 0) return linkError;
  if (exists) renameOver(linked, path);
  return 0;
}

// The file is made without a name (O_TMPFILE), filled, and only then linked
// in: a writer killed at any moment leaves the file complete or absent, with
// no temporary behind. Where it exists already, a temporary name takes the
// link and a rename replaces it. False when the filesystem has no O_TMPFILE.
bool writeUnnamedThenLink(const std::filesystem::path& path, std::string_view content) {
  const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  const int fd = ::open(folder.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
  if (fd < 0) {
    if (errno == EOPNOTSUPP || errno == EISDIR || errno == EINVAL) return false;
    failWrite(path, errno);
  }
  const bool wrote = writeAll(fd, content);
  const int writeError = errno;
  if (!wrote) {
    ::close(fd);
    failWrite(path, writeError);
  }
  const int linkError = linkUnder(fd, path);
  if (linkError == ENOENT) return false;  // no /proc: the named temporary below
  if (linkError != 0) failWrite(path, linkError);
  return true;
}

// The same through a named temporary and rename (a temporary can be left
// behind by a kill between its creation and the rename; never a partial file
// under the real name).
void writeNamedThenRename(const std::filesystem::path& path, std::string_view content) {
  std::filesystem::path temporary = path;
  temporary += ".tmp-" + std::to_string(::getpid());
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) failWrite(temporary, errno);
  const bool wrote = writeAll(fd, content);
  const int writeError = errno;
  const bool closed = ::close(fd) == 0;
  std::error_code error;
  if (!wrote || !closed) {
    std::filesystem::remove(temporary, error);
    failWrite(path, wrote ? errno : writeError);
  }
  renameOver(temporary, path);
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& path, std::string_view content) {
  std::error_code error;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), error);
  // Where the outputs go is the user's choice (--out), so a path that cannot be
  // a directory or file there is bad input; so is a full disk there.
  if (error) {
    throw config::ConfigError("cannot create directory " + path.parent_path().string() + ": " + error.message());
  }
  if (!writeUnnamedThenLink(path, content)) writeNamedThenRename(path, content);
}

namespace {
void checkFinite(const nlohmann::json& value, const std::string& where) {
  SWARMTRACK_CHECK(!value.is_number_float() || std::isfinite(value.get<double>()),
                   "non-finite number in output at " + where);
  if (value.is_object()) {
    for (auto it = value.begin(); it != value.end(); ++it) checkFinite(it.value(), where + "/" + it.key());
  } else if (value.is_array()) {
    for (std::size_t i = 0; i < value.size(); ++i) checkFinite(value[i], where + "/" + std::to_string(i));
  }
}
}  // namespace

std::string toJsonText(const nlohmann::json& value) {
  checkFinite(value, "");
  return value.dump(2) + "\n";
}

void writeJson(const std::filesystem::path& path, const nlohmann::json& value) {
  writeFileAtomically(path, toJsonText(value));
}

StreamedFile::StreamedFile(std::filesystem::path path) : path_(std::move(path)) {}

StreamedFile::~StreamedFile() {
  if (fd_ >= 0) ::close(fd_);
  std::error_code error;
  if (!temporary_.empty()) std::filesystem::remove(temporary_, error);
}

void StreamedFile::open() {
  std::error_code error;
  if (path_.has_parent_path()) std::filesystem::create_directories(path_.parent_path(), error);
  if (error) {
    throw config::ConfigError("cannot create directory " + path_.parent_path().string() + ": " + error.message());
  }
  const std::filesystem::path folder = path_.has_parent_path() ? path_.parent_path() : std::filesystem::path(".");
  // The unnamed file is linked in through /proc/self/fd: without /proc, the named temporary.
  if (std::filesystem::exists("/proc/self/fd", error)) {
    fd_ = ::open(folder.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
    if (fd_ >= 0) return;
    if (errno != EOPNOTSUPP && errno != EISDIR && errno != EINVAL) failWrite(path_, errno);
  }
  temporary_ = path_;
  temporary_ += ".tmp-" + std::to_string(::getpid());
  fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) {
    const int code = errno;
    temporary_.clear();
    failWrite(path_, code);
  }
}

void StreamedFile::flush() {
  if (fd_ < 0) open();
  if (!writeAll(fd_, buffer_)) failWrite(path_, errno);
  buffer_.clear();
}

void StreamedFile::append(std::string_view text) {
  buffer_ += text;
  if (buffer_.size() >= 65536) flush();
}

void StreamedFile::publish() {
  flush();
  if (!temporary_.empty()) {  // the named temporary: close, then rename over the name
    const int code = ::close(fd_) == 0 ? 0 : errno;
    fd_ = -1;
    if (code != 0) failWrite(path_, code);
    renameOver(temporary_, path_);
    temporary_.clear();
    return;
  }
  // The unnamed file: linked in under the name.
  const int linkError = linkUnder(std::exchange(fd_, -1), path_);
  if (linkError != 0) failWrite(path_, linkError);
}

std::string formatCell(double value) { return config::formatNumber(value); }

CsvTable::CsvTable(std::vector<std::string> header) : columns_(header.size()) { rowText(header); }

CsvTable& CsvTable::row(const std::vector<double>& values) {
  std::vector<std::string> cells;
  cells.reserve(values.size());
  for (double v : values) {
    SWARMTRACK_CHECK(std::isfinite(v), "non-finite number in CSV row");
    cells.push_back(formatCell(v));
  }
  return rowText(cells);
}

CsvTable& CsvTable::rowText(const std::vector<std::string>& cells) {
  SWARMTRACK_CHECK(cells.size() == columns_, "CSV row has the wrong number of cells");
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i > 0) text_ += ',';
    text_ += cells[i];
  }
  text_ += '\n';
  return *this;
}

void CsvTable::write(const std::filesystem::path& path) const { writeFileAtomically(path, text_); }

}  // namespace swarmtrack::io
