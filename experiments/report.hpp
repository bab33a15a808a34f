#pragma once
// What the drivers' Markdown reports are made of: judged checks, tables,
// verdict lines and number formats, so that every report reads the same.

#include "swarmtrack/core/statistics.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace swarmtrack::experiments {

/// One judged statement: what is claimed, the verdict, the numbers behind it.
struct Check {
  std::string name;      ///< the statement, usually the paper's
  std::string verdict;   ///< reproduced / differs, holds / partly / does not hold / not testable here, ...
  std::string evidence;  ///< the measured numbers behind the verdict, as a sentence
};
using Checks = std::vector<Check>;

/// Fixed-point: formatNumber(2.345, 2) = "2.35".
std::string formatNumber(double value, int precision);
/// "mean [low, high]" in fixed point.
std::string formatInterval(const MeanInterval& interval, int precision);
/// `digits` significant digits (std::setprecision, general format): 0.000123, 1.23e+03.
std::string formatSignificant(double value, int digits = 3);

namespace report {

/// A Markdown table: header, separator, one line per row.
class Table {
 public:
  explicit Table(std::vector<std::string> header);
  /// Throws InternalError when the row has not one cell per column.
  Table& row(const std::vector<std::string>& cells);
  [[nodiscard]] const std::string& text() const { return text_; }

 private:
  std::size_t columns_;
  std::string text_;
};

/// "**Verdict:** <verdict><separator><evidence>\n", a target's verdict against the paper.
std::string verdictLine(const Check& check, std::string_view separator);

/// A Markdown image link: ![alt](file).
std::string image(std::string_view alt, std::string_view file);

inline const char* yesNo(bool value) { return value ? "yes" : "no"; }

/// A generated section that another command writes into a report: `block`
/// between the lines "<!-- NAME:begin -->" and "<!-- NAME:end -->". Replaces
/// the marked section of `text` when it has one, else inserts it before the
/// first line that starts with `before` (or at the end when none does).
std::string replaceMarkedSection(const std::string& text, std::string_view name, const std::string& block,
                                 std::string_view before);
/// The marked section NAME of `text` without its markers ("" when there is none).
std::string markedSection(const std::string& text, std::string_view name);

}  // namespace report

}  // namespace swarmtrack::experiments
