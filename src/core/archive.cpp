#include "swarmtrack/core/config/archive.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdint>

namespace swarmtrack::config {

std::string formatNumber(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  std::array<char, 64> buffer{};
  auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  (void)ec;
  return std::string(buffer.data(), end);
}

std::string joinNames(std::span<const std::string_view> names) {
  std::string out;
  for (const std::string_view name : names) out.append(out.empty() ? "" : " | ").append(name);
  return out;
}

std::string formatValue(const Vec3& value) {
  return "[" + formatNumber(value.x()) + ", " + formatNumber(value.y()) + ", " + formatNumber(value.z()) + "]";
}

namespace {

std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string scalarText(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  if (node.IsSequence()) return "<list>";
  if (node.IsMap()) return "<mapping>";
  return "<empty>";
}

std::string describe(const Check& check) {
  const bool hasMin = std::isfinite(check.min);
  const bool hasMax = std::isfinite(check.max);
  if (hasMin && hasMax) return "must be in [" + formatNumber(check.min) + ", " + formatNumber(check.max) + "]";
  if (hasMin)
    return std::string(check.minExclusive ? "must be greater than " : "must be at least ") + formatNumber(check.min);
  return "must be at most " + formatNumber(check.max);
}

bool passes(double value, const Check& check) {
  if (check.minExclusive ? !(value > check.min) : !(value >= check.min)) return false;
  return value <= check.max;
}

}  // namespace

YamlReader::YamlReader(YAML::Node node, std::string path, ReadContext& context)
    : node_(std::move(node)), path_(std::move(path)), context_(context) {
  if (!node_.IsMap() && !node_.IsNull()) {
    throw errorAtNode(node_, path_.empty() ? "<top level>" : path_, "expected a mapping of keys to values");
  }
}

std::optional<YAML::Node> YamlReader::lookup(const char* key) {
  claimed_.emplace_back(key);
  if (!node_.IsMap()) return std::nullopt;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) {
      context_.marks[join(key)] = it->second.Mark().line >= 0 ? it->second.Mark() : it->first.Mark();
      return it->second;
    }
  }
  return std::nullopt;
}

void YamlReader::finish() const {
  if (!node_.IsMap()) return;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : "<non-scalar key>";
    if (std::find(claimed_.begin(), claimed_.end(), key) != claimed_.end()) continue;
    std::string message = "unknown key '" + join(key.c_str()) + "'";
    std::string best;
    std::size_t bestDistance = 3;
    for (const auto& candidate : claimed_) {
      const std::size_t distance = editDistance(key, candidate);
      if (distance < bestDistance) {
        bestDistance = distance;
        best = candidate;
      }
    }
    if (!best.empty()) message += " (did you mean '" + best + "'?)";
    std::string known;
    for (const auto& candidate : claimed_) known += (known.empty() ? "" : ", ") + candidate;
    message += "; known keys here: " + known;
    throw ConfigError(context_.where(join(key.c_str()), it->first.Mark()) + ": " + message);
  }
}

const Source* ReadContext::sourceOf(const std::string& path) const {
  for (std::string probe = path;;) {
    auto found = sources.find(probe);
    if (found != sources.end()) return &found->second;
    if (probe.empty()) return nullptr;
    const auto cut = probe.find_last_of(".[");
    probe = cut == std::string::npos ? std::string() : probe.substr(0, cut);
  }
}

std::string ReadContext::where(const std::string& path, const YAML::Mark& mark) const {
  const Source* source = sourceOf(path);
  const std::string name = source != nullptr ? source->name : file;
  if (source != nullptr && !source->hasLines) return name;
  return mark.line >= 0 ? name + ":" + std::to_string(mark.line + 1) : name;
}

ConfigError YamlReader::errorAtNode(const YAML::Node& node, const std::string& path, const std::string& reason) const {
  return ConfigError(context_.where(path, node.Mark()) + ": " + path + " = " + scalarText(node) + ": " + reason);
}

ConfigError YamlReader::errorAt(const std::string& path, const std::string& value, const std::string& reason) const {
  // The field's own line, or else the nearest enclosing struct that was in the file.
  for (std::string probe = path;;) {
    auto found = context_.marks.find(probe);
    if (found != context_.marks.end() && found->second.line >= 0) {
      return ConfigError(context_.where(probe, found->second) + ": " + path + " = " + value + ": " + reason);
    }
    const auto cut = probe.find_last_of(".[");
    if (cut == std::string::npos) break;
    probe = probe.substr(0, cut);
  }
  return ConfigError(context_.where(path, YAML::Mark::null_mark()) + ": " + path + " = " + value + ": " + reason);
}

void YamlReader::choice(const char* key, std::string& value, std::span<const std::string_view> allowed,
                        const char* /*doc*/) {
  std::optional<YAML::Node> child = lookup(key);
  if (!child) return;
  const std::string path = join(key);
  if (!child->IsScalar()) throw errorAtNode(*child, path, "expected one of a fixed set of names");
  const std::string& text = child->Scalar();
  std::vector<std::string_view> names(allowed.begin(), allowed.end());
  if (const auto extra = context_.extraChoices.find(path); extra != context_.extraChoices.end()) {
    names.insert(names.end(), extra->second.begin(), extra->second.end());
  }
  if (std::find(names.begin(), names.end(), text) != names.end()) {
    value = text;
    return;
  }
  std::string reason = "must be one of: " + joinNames(names);
  std::string_view best;
  std::size_t bestDistance = 3;
  for (const std::string_view candidate : names) {
    const std::size_t distance = editDistance(text, candidate);
    if (distance < bestDistance) {
      bestDistance = distance;
      best = candidate;
    }
  }
  if (!best.empty()) reason += " (did you mean '" + std::string(best) + "'?)";
  throw errorAtNode(*child, path, reason);
}

void YamlReader::read(const YAML::Node& node, const std::string& path, double& value, Check check) {
  if (!node.IsScalar()) throw errorAtNode(node, path, "expected a number");
  double parsed = 0.0;
  const std::string& text = node.Scalar();
  const bool isInfinity = text == "inf" || text == ".inf" || text == "+inf" || text == "-inf" || text == "-.inf";
  if (isInfinity) {
    parsed = text[0] == '-' ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  } else if (text == "nan" || text == ".nan" || text == "NaN" || text == ".NaN") {
    throw errorAtNode(node, path, "must be a finite number, not NaN");
  } else {
    const char* begin = text.data();
    const char* end = text.data() + text.size();
    if (begin != end && *begin == '+') ++begin;
    auto [last, ec] = std::from_chars(begin, end, parsed);
    if (ec != std::errc() || last != end) throw errorAtNode(node, path, "expected a number");
  }
  if (std::isnan(parsed)) throw errorAtNode(node, path, "must be a finite number, not NaN");
  if (std::isinf(parsed) && !check.allowInfinite) throw errorAtNode(node, path, "must be finite");
  if (!passes(parsed, check)) throw errorAtNode(node, path, describe(check));
  value = parsed;
}

void YamlReader::read(const YAML::Node& node, const std::string& path, int& value, Check check) {
  if (!node.IsScalar()) throw errorAtNode(node, path, "expected an integer");
  const std::string& text = node.Scalar();
  long long parsed = 0;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (begin != end && *begin == '+') ++begin;
  auto [last, ec] = std::from_chars(begin, end, parsed);
  if (ec != std::errc() || last != end) throw errorAtNode(node, path, "expected an integer");
  if (parsed < std::numeric_limits<int>::min() || parsed > std::numeric_limits<int>::max()) {
    throw errorAtNode(node, path, "integer out of range");
  }
  if (!passes(static_cast<double>(parsed), check)) throw errorAtNode(node, path, describe(check));
  value = static_cast<int>(parsed);
}

void YamlReader::read(const YAML::Node& node, const std::string& path, std::uint64_t& value, Check /*check*/) {
  if (!node.IsScalar()) throw errorAtNode(node, path, "expected a non-negative integer");
  const std::string& text = node.Scalar();
  std::uint64_t parsed = 0;
  auto [last, ec] = std::from_chars(text.data(), text.data() + text.size(), parsed);
  if (ec == std::errc::result_out_of_range) {
    throw errorAtNode(node, path, "integer out of range (at most 18446744073709551615)");
  }
  if (ec != std::errc() || last != text.data() + text.size()) {
    throw errorAtNode(node, path, "expected a non-negative integer");
  }
  value = parsed;
}

void YamlReader::read(const YAML::Node& node, const std::string& path, bool& value, Check /*check*/) {
  if (!node.IsScalar()) throw errorAtNode(node, path, "expected true or false");
  const std::string& text = node.Scalar();
  if (text == "true" || text == "True" || text == "yes" || text == "on") {
    value = true;
  } else if (text == "false" || text == "False" || text == "no" || text == "off") {
    value = false;
  } else {
    throw errorAtNode(node, path, "expected true or false");
  }
}

void YamlReader::read(const YAML::Node& node, const std::string& path, std::string& value, Check /*check*/) {
  if (!node.IsScalar()) throw errorAtNode(node, path, "expected a string");
  value = node.Scalar();
}

void YamlReader::read(const YAML::Node& node, const std::string& path, Vec3& value, Check check) {
  if (!node.IsSequence() || node.size() != 3)
    throw errorAtNode(node, path, "expected a list of three numbers [x, y, z]");
  for (int axis = 0; axis < 3; ++axis) {
    read(node[static_cast<std::size_t>(axis)], path + "[" + std::to_string(axis) + "]", value[axis], check);
  }
}

void YamlWriter::choice(const char* key, const std::string& value, std::span<const std::string_view> allowed,
                        const char* doc) {
  out_ << YAML::Key << key << YAML::Value << value;
  out_ << YAML::Comment(std::string(doc) + " (" + joinNames(allowed) + ")");
}

void YamlWriter::write(double value) { out_ << formatNumber(value); }
void YamlWriter::write(int value) { out_ << value; }
void YamlWriter::write(std::uint64_t value) { out_ << value; }
void YamlWriter::write(bool value) { out_ << (value ? "true" : "false"); }
void YamlWriter::write(const std::string& value) { out_ << value; }
void YamlWriter::write(const Vec3& value) {
  out_ << YAML::Flow << YAML::BeginSeq << formatNumber(value.x()) << formatNumber(value.y()) << formatNumber(value.z())
       << YAML::EndSeq;
}

}  // namespace swarmtrack::config
