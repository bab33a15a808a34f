// Screening of config texts before yaml-cpp: size, UTF-8, depth, alias
// expansion, duplicate keys, one document (safe_yaml.hpp).
#include "swarmtrack/core/config/safe_yaml.hpp"

#include "swarmtrack/core/config/archive.hpp"

#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>
#include <vector>

namespace swarmtrack::config {

namespace {

struct Location {
  std::string name;
  bool citeLines;
  [[nodiscard]] std::string at(int line) const {
    return citeLines && line >= 0 ? name + ":" + std::to_string(line + 1) : name;
  }
};

// Bytes in a UTF-8 sequence starting with `lead`, 0 for an invalid lead byte.
int sequenceLength(unsigned char lead) {
  if (lead < 0x80) return 1;
  if (lead >= 0xC2 && lead <= 0xDF) return 2;
  if (lead >= 0xE0 && lead <= 0xEF) return 3;
  if (lead >= 0xF0 && lead <= 0xF4) return 4;
  return 0;
}

// Whether the sequence at `p` (length `n` from its lead byte) is well formed:
// continuation bytes, no overlong form, no surrogate, nothing above U+10FFFF.
bool wellFormed(const unsigned char* p, int n) {
  for (int i = 1; i < n; ++i) {
    if ((p[i] & 0xC0) != 0x80) return false;
  }
  if (n == 3 && p[0] == 0xE0 && p[1] < 0xA0) return false;
  if (n == 3 && p[0] == 0xED && p[1] > 0x9F) return false;
  if (n == 4 && p[0] == 0xF0 && p[1] < 0x90) return false;
  if (n == 4 && p[0] == 0xF4 && p[1] > 0x8F) return false;
  return true;
}

std::string hexByte(unsigned char byte) {
  char text[8];
  std::snprintf(text, sizeof text, "0x%02X", static_cast<unsigned>(byte));
  return text;
}

// UTF-8 and no control character but tab, LF and CR (YAML's printable set).
void checkText(std::string_view text, const Location& where) {
  const auto* bytes = reinterpret_cast<const unsigned char*>(text.data());
  int line = 0;
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char lead = bytes[i];
    const int n = sequenceLength(lead);
    if (n == 0 || i + static_cast<std::size_t>(n) > text.size() || !wellFormed(bytes + i, n)) {
      throw ConfigError(where.at(line) + ": not valid UTF-8 (byte " + hexByte(lead) +
                        "); a config file must be UTF-8 text");
    }
    if (n == 1 && ((lead < 0x20 && lead != '\t' && lead != '\n' && lead != '\r') || lead == 0x7F)) {
      throw ConfigError(where.at(line) + ": control character " + hexByte(lead) + " in the text");
    }
    if (lead == '\n') ++line;
    i += static_cast<std::size_t>(n);
  }
}

// Events of one document, checked as they come: the parser is stopped at the
// first node too deep, the first key given twice, or when the nodes (aliases
// counted with everything they stand for) exceed the cap.
class Screen : public YAML::EventHandler {
 public:
  Screen(const Location& where, const YamlLimits& limits) : where_(where), limits_(limits) {}

  void OnDocumentStart(const YAML::Mark& /*mark*/) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { leaf(mark, anchor, 1, nullptr); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const auto found = sizes_.find(anchor);
    leaf(mark, 0, found == sizes_.end() ? 1 : found->second, nullptr);
  }
  void OnScalar(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t anchor,
                const std::string& value) override {
    leaf(mark, anchor, 1, &value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value /*style*/) override {
    open(mark, anchor, false);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value /*style*/) override {
    open(mark, anchor, true);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Level {
    bool isMap = false;
    YAML::anchor_t anchor = 0;
    std::size_t nodes = 1;
    bool expectKey = true;
    std::map<std::string, int> keys;  // key -> line it was first given on
  };

  // A node takes its place in the enclosing collection: as a mapping's key it
  // must be new there.
  void place(const YAML::Mark& mark, const std::string* scalar) {
    if (stack_.empty() || !stack_.back().isMap) return;
    Level& level = stack_.back();
    if (level.expectKey && scalar != nullptr) {
      const auto [it, inserted] = level.keys.emplace(*scalar, mark.line);
      if (!inserted) {
        throw ConfigError(where_.at(mark.line) + ": duplicate key '" + *scalar + "' (first given " +
                          (where_.citeLines ? "at line " + std::to_string(it->second + 1) : "earlier") +
                          " in the same mapping)");
      }
    }
    level.expectKey = !level.expectKey;
  }

  void count(const YAML::Mark& mark, std::size_t nodes) {
    expanded_ = expanded_ > limits_.maxNodes ? expanded_ : expanded_ + std::min(nodes, limits_.maxNodes + 1);
    if (expanded_ > limits_.maxNodes) {
      throw ConfigError(where_.at(mark.line) + ": more than " + std::to_string(limits_.maxNodes) +
                        " YAML nodes with aliases expanded (an alias bomb?)");
    }
  }

  void leaf(const YAML::Mark& mark, YAML::anchor_t anchor, std::size_t nodes, const std::string* scalar) {
    place(mark, scalar);
    count(mark, nodes);
    if (anchor != 0) sizes_[anchor] = nodes;
    if (!stack_.empty()) stack_.back().nodes = std::min(stack_.back().nodes + nodes, limits_.maxNodes + 1);
  }

  void open(const YAML::Mark& mark, YAML::anchor_t anchor, bool isMap) {
    place(mark, nullptr);
    count(mark, 1);
    if (static_cast<int>(stack_.size()) >= limits_.maxDepth) {
      throw ConfigError(where_.at(mark.line) + ": nested more than " + std::to_string(limits_.maxDepth) +
                        " mappings or lists deep");
    }
    Level level;
    level.isMap = isMap;
    level.anchor = anchor;
    stack_.push_back(std::move(level));
  }

  void close() {
    const Level done = std::move(stack_.back());
    stack_.pop_back();
    if (done.anchor != 0) sizes_[done.anchor] = done.nodes;
    if (!stack_.empty()) stack_.back().nodes = std::min(stack_.back().nodes + done.nodes, limits_.maxNodes + 1);
  }

  const Location& where_;
  const YamlLimits& limits_;
  std::vector<Level> stack_;
  std::map<YAML::anchor_t, std::size_t> sizes_;
  std::size_t expanded_ = 0;
};

std::string_view withoutBom(std::string_view text) { return text.starts_with("\xEF\xBB\xBF") ? text.substr(3) : text; }

// Runs the screen over every document: at most one may be there.
void screen(const std::string& text, const Location& where, const YamlLimits& limits) {
  std::istringstream stream(text);
  YAML::Parser parser(stream);
  Screen events(where, limits);
  if (!parser.HandleNextDocument(events)) return;
  Screen rest(where, limits);
  if (parser.HandleNextDocument(rest)) {
    throw ConfigError(where.name + ": more than one YAML document ('---'); a config is one document");
  }
}

}  // namespace

std::string readConfigFile(const std::string& file, const YamlLimits& limits) {
  std::error_code error;
  const auto status = std::filesystem::status(file, error);
  if (status.type() == std::filesystem::file_type::not_found) {
    throw ConfigError(file + ": cannot open file: no such file");
  }
  if (status.type() == std::filesystem::file_type::directory) {
    throw ConfigError(file + ": is a directory, not a scenario file");
  }
  if (!error && status.type() != std::filesystem::file_type::regular) {
    throw ConfigError(file + ": not a regular file (a scenario is a YAML file)");
  }
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> stream(std::fopen(file.c_str(), "rb"), &std::fclose);
  if (!stream) throw ConfigError(file + ": cannot open file: " + std::strerror(errno));
  std::string text;  // read in pieces: the cap, not the file's claimed size, bounds the memory
  std::array<char, 65536> piece{};
  for (std::size_t got = 0; (got = std::fread(piece.data(), 1, piece.size(), stream.get())) > 0;) {
    text.append(piece.data(), got);
    if (text.size() > limits.maxBytes) {
      throw ConfigError(file + ": file larger than " + std::to_string(limits.maxBytes) +
                        " bytes (the cap of a config)");
    }
  }
  if (std::ferror(stream.get()) != 0) throw ConfigError(file + ": cannot read file: " + std::strerror(errno));
  return text;
}

YAML::Node parseYaml(std::string_view raw, const std::string& name, bool citeLines, const YamlLimits& limits) {
  const Location where{name, citeLines};
  if (raw.size() > limits.maxBytes) {
    throw ConfigError(name + ": text larger than " + std::to_string(limits.maxBytes) + " bytes (the cap of a config)");
  }
  checkText(raw, where);
  const std::string text(withoutBom(raw));
  try {
    screen(text, where, limits);
    return YAML::Load(text);
  } catch (const YAML::ParserException& error) {
    throw ConfigError(where.at(error.mark.line) + ": YAML syntax error: " + error.msg);
  } catch (const YAML::Exception& error) {
    throw ConfigError(where.at(error.mark.line) + ": YAML error: " + error.msg);
  }
}

bool isSafeFileName(std::string_view name) {
  return !name.empty() && name.size() <= 100 && name.front() != '.' &&
         std::all_of(name.begin(), name.end(), [](char c) {
           return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '.' || c == '_' || c == '-';
         });
}

}  // namespace swarmtrack::config
