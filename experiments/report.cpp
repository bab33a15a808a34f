#include "report.hpp"

#include "swarmtrack/core/check.hpp"

#include <iomanip>
#include <sstream>

namespace swarmtrack::experiments {

std::string formatNumber(double value, int precision) {
  std::ostringstream text;
  text.setf(std::ios::fixed);
  text.precision(precision);
  text << value;
  return text.str();
}

std::string formatInterval(const MeanInterval& interval, int precision) {
  return formatNumber(interval.mean, precision) + " [" + formatNumber(interval.low, precision) + ", " +
         formatNumber(interval.high, precision) + "]";
}

std::string formatSignificant(double value, int digits) {
  std::ostringstream text;
  text << std::setprecision(digits) << value;
  return text.str();
}

namespace report {

namespace {

std::string line(const std::vector<std::string>& cells) {
  std::string text = "|";
  for (const auto& cell : cells) text += " " + cell + " |";
  return text + "\n";
}

}  // namespace

Table::Table(std::vector<std::string> header) : columns_(header.size()) {
  text_ = line(header) + "|";
  for (std::size_t k = 0; k < columns_; ++k) text_ += "---|";
  text_ += "\n";
}

Table& Table::row(const std::vector<std::string>& cells) {
  SWARMTRACK_CHECK(cells.size() == columns_, "a table row of " + std::to_string(cells.size()) + " cells, " +
                                                 std::to_string(columns_) + " columns");
  text_ += line(cells);
  return *this;
}

std::string verdictLine(const Check& check, std::string_view separator) {
  return "**Verdict:** " + check.verdict + std::string(separator) + check.evidence + "\n";
}

std::string image(std::string_view alt, std::string_view file) {
  return "![" + std::string(alt) + "](" + std::string(file) + ")";
}

namespace {

std::string beginMarker(std::string_view name) { return "<!-- " + std::string(name) + ":begin -->\n"; }
std::string endMarker(std::string_view name) { return "<!-- " + std::string(name) + ":end -->\n"; }

}  // namespace

std::string replaceMarkedSection(const std::string& text, std::string_view name, const std::string& block,
                                 std::string_view before) {
  std::string body = block;
  if (!body.empty() && body.back() != '\n') body += '\n';
  const std::string marked = beginMarker(name) + body + endMarker(name);
  const std::size_t begin = text.find(beginMarker(name));
  const std::size_t end = begin == std::string::npos ? std::string::npos : text.find(endMarker(name), begin);
  if (end != std::string::npos) {
    return text.substr(0, begin) + marked + text.substr(end + endMarker(name).size());
  }
  std::size_t at = text.rfind(std::string(before), 0) == 0 ? 0 : text.find("\n" + std::string(before));
  if (before.empty() || at == std::string::npos) {
    return text + (text.empty() || text.back() == '\n' ? "" : "\n") + marked;
  }
  if (at > 0) ++at;  // after the newline
  return text.substr(0, at) + marked + "\n" + text.substr(at);
}

std::string markedSection(const std::string& text, std::string_view name) {
  const std::size_t begin = text.find(beginMarker(name));
  if (begin == std::string::npos) return "";
  const std::size_t from = begin + beginMarker(name).size();
  const std::size_t end = text.find(endMarker(name), from);
  return end == std::string::npos ? "" : text.substr(from, end - from);
}

}  // namespace report

}  // namespace swarmtrack::experiments
