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

}  // namespace report

}  // namespace swarmtrack::experiments
