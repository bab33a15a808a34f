#include "swarmtrack/io/output.hpp"

#include "swarmtrack/core/check.hpp"
#include "swarmtrack/core/config/archive.hpp"

#include <unistd.h>

#include <cmath>
#include <fstream>
#include <stdexcept>

namespace swarmtrack::io {

void writeFileAtomically(const std::filesystem::path& path, std::string_view content) {
  std::error_code error;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), error);
  // Where the outputs go is the user's choice (--out), so a path that cannot be
  // a directory or file there is bad input.
  if (error) {
    throw config::ConfigError("cannot create directory " + path.parent_path().string() + ": " + error.message());
  }
  std::filesystem::path temporary = path;
  temporary += ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw config::ConfigError("cannot write " + temporary.string());
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      std::filesystem::remove(temporary, error);
      throw std::runtime_error("error while writing " + temporary.string());
    }
  }
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    throw std::runtime_error("cannot rename " + temporary.string() + " to " + path.string());
  }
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
