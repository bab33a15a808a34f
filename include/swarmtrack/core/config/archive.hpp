#pragma once
// One description of each config struct serves reading, writing and listing.
//
// A config struct is a plain struct with defaults as member initialisers and
//   template <class Archive> void visit(Archive& a) {
//     a.field("uavs", uavs, "number of UAVs N", config::atLeast(2));
//     a.choice("fading", fading, kFadingNames, "small-scale fading");
//   }
// A choice is an enum with a table of names (`Named<E>`), or a variant name
// checked against its family's registry (`choice(key, text, names, doc)`):
// strings are compared here, while reading, and nowhere else.
// and optionally `void validate(const config::Scope& scope) const` for checks
// that involve several fields (scope.fail("targets", M, "must not exceed N")).
// YamlReader fills a struct from YAML, rejecting unknown keys, wrong types and
// invalid values with the file, line, field path and value; YamlWriter prints
// the fully resolved struct, which reads back to an equal struct.

#include "swarmtrack/core/check.hpp"
#include "swarmtrack/core/types.hpp"

#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace swarmtrack::config {

/// Bad input: a config value, a command-line flag or an output path the user
/// chose. `what()` is the full message for the user, for a config value
/// "FILE:LINE: field.path = value: reason", for a flag "--flag = value: reason".
/// The CLI exits with code 2.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Thrown by validate(); the reader adds file and line.
struct FieldError {
  std::string path;
  std::string value;
  std::string reason;
};

/// Bounds on a numeric field. NaN is always rejected for doubles.
struct Check {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool minExclusive = false;
  bool allowInfinite = false;
};
inline Check atLeast(double v) { return Check{.min = v}; }
inline Check greaterThan(double v) { return Check{.min = v, .minExclusive = true}; }
inline Check between(double lo, double hi) { return Check{.min = lo, .max = hi}; }
inline Check nonNegative() { return atLeast(0.0); }
inline Check positive() { return greaterThan(0.0); }

/// One name of an enum choice: the text the YAML uses and the value it means.
template <class E>
struct Named {
  const char* name;
  E value;
};

/// The YAML name of `value` in `names` (every enum value has one).
template <class E, std::size_t K>
constexpr const char* nameOf(E value, const std::array<Named<E>, K>& names) {
  for (const auto& entry : names) {
    if (entry.value == value) return entry.name;
  }
  return "?";
}

/// The value named `name` in `names`, for a name a reader (YAML or CLI) has
/// already checked against the same table; an unknown one is a bug.
template <class E, std::size_t K>
E valueOf(std::string_view name, const std::array<Named<E>, K>& names) {
  for (const auto& entry : names) {
    if (name == entry.name) return entry.value;
  }
  SWARMTRACK_CHECK(false, "'" + std::string(name) + "' is not one of the names");
}

/// "a | b | c" for a reason text.
std::string joinNames(std::span<const std::string_view> names);

/// Formats a number the shortest way that reads back exactly.
std::string formatNumber(double value);
std::string formatValue(const Vec3& value);

/// Where a struct sits in the file; passed to validate().
class Scope {
 public:
  explicit Scope(std::string prefix) : prefix_(std::move(prefix)) {}
  [[noreturn]] void fail(std::string_view field, const std::string& value, std::string_view reason) const {
    throw FieldError{join(field), value, std::string(reason)};
  }
  [[noreturn]] void fail(std::string_view field, double value, std::string_view reason) const {
    fail(field, formatNumber(value), reason);
  }
  [[nodiscard]] std::string join(std::string_view field) const {
    return prefix_.empty() ? std::string(field) : prefix_ + "." + std::string(field);
  }

 private:
  std::string prefix_;
};

template <class T, class Archive>
concept Visitable = requires(T& t, Archive& a) {
  t.visit(a);
};

template <class T>
concept Validatable = requires(const T& t, const Scope& s) {
  t.validate(s);
};

template <class T>
struct IsVector : std::false_type {};
template <class T>
struct IsVector<std::vector<T>> : std::true_type {};
template <class T>
struct IsOptional : std::false_type {};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {};

/// Where a part of a document came from: a file, whose lines are cited, or a
/// command-line flag, cited as the user wrote it.
struct Source {
  std::string name;
  bool hasLines = true;
};

/// Shared state of one read: the file name, where each field was and, for a
/// document layered from several files and flags, which part came from where
/// (by field path; the longest enclosing path that has an entry decides, and
/// `file` is the source of everything else).
/// Names a registry choice accepts beyond its registry's, by field path
/// (`power.policy`): the variants a caller added for its own runs (the Python
/// module's registered ones; the library keeps no global list).
using ExtraChoices = std::map<std::string, std::vector<std::string>, std::less<>>;

struct ReadContext {
  std::string file;
  std::map<std::string, YAML::Mark> marks;
  std::map<std::string, Source> sources;
  ExtraChoices extraChoices;

  /// "FILE:LINE", "FILE" or the flag, for the field at `path` found at `mark`.
  [[nodiscard]] std::string where(const std::string& path, const YAML::Mark& mark) const;
  [[nodiscard]] const Source* sourceOf(const std::string& path) const;
};

class YamlReader {
 public:
  YamlReader(YAML::Node node, std::string path, ReadContext& context);

  template <class T>
  void field(const char* key, T& value, const char* /*doc*/, Check check = {}) {
    std::optional<YAML::Node> child = lookup(key);
    if (!child) return;
    read(*child, join(key), value, check);
  }

  /// A name from a registry (a variant family): kept as text, checked here.
  void choice(const char* key, std::string& value, std::span<const std::string_view> allowed, const char* doc);

  /// An enum choice: the name is read into its value.
  template <class E, std::size_t K>
  void choice(const char* key, E& value, const std::array<Named<E>, K>& names, const char* doc) {
    std::array<std::string_view, K> allowed{};
    for (std::size_t k = 0; k < K; ++k) allowed[k] = names[k].name;
    std::string text;
    choice(key, text, allowed, doc);
    for (const auto& entry : names) {
      if (!text.empty() && text == entry.name) value = entry.value;
    }
  }

  /// Rejects keys no field claimed. Called after visit().
  void finish() const;

  /// Reads a whole struct from `node`: visit, unknown keys, validate.
  template <class T>
  static void readStruct(YAML::Node node, const std::string& path, ReadContext& context, T& value) {
    YamlReader reader(node, path, context);
    value.visit(reader);
    reader.finish();
    if constexpr (Validatable<T>) {
      try {
        value.validate(Scope(path));
      } catch (const FieldError& error) {
        throw reader.errorAt(error.path, error.value, error.reason);
      }
    }
  }

  [[nodiscard]] ConfigError errorAt(const std::string& path, const std::string& value, const std::string& reason) const;

 private:
  /// The value under `key`, or nothing when the key is absent (default kept).
  std::optional<YAML::Node> lookup(const char* key);
  [[nodiscard]] std::string join(const char* key) const { return path_.empty() ? key : path_ + "." + key; }
  [[nodiscard]] ConfigError errorAtNode(const YAML::Node& node, const std::string& path,
                                        const std::string& reason) const;

  void read(const YAML::Node& node, const std::string& path, double& value, Check check);
  void read(const YAML::Node& node, const std::string& path, int& value, Check check);
  void read(const YAML::Node& node, const std::string& path, bool& value, Check check);
  void read(const YAML::Node& node, const std::string& path, std::string& value, Check check);
  void read(const YAML::Node& node, const std::string& path, Vec3& value, Check check);
  void read(const YAML::Node& node, const std::string& path, std::uint64_t& value, Check check);

  template <class T>
  void read(const YAML::Node& node, const std::string& path, std::optional<T>& value, Check check) {
    if (node.IsScalar() && node.Scalar() == "none") {
      value.reset();
      return;
    }
    T inner{};
    read(node, path, inner, check);
    value = inner;
  }

  template <class T>
  void read(const YAML::Node& node, const std::string& path, std::vector<T>& value, Check check) {
    if (!node.IsSequence()) throw errorAtNode(node, path, "expected a list");
    value.clear();
    for (std::size_t i = 0; i < node.size(); ++i) {
      T element{};
      read(node[i], path + "[" + std::to_string(i) + "]", element, check);
      value.push_back(std::move(element));
    }
  }

  template <class T>
  requires Visitable<T, YamlReader>
  void read(const YAML::Node& node, const std::string& path, T& value, Check /*check*/) {
    context_.marks[path] = node.Mark();
    readStruct(node, path, context_, value);
  }

  YAML::Node node_;
  std::string path_;
  ReadContext& context_;
  std::vector<std::string> claimed_;
};

class YamlWriter {
 public:
  explicit YamlWriter(YAML::Emitter& out) : out_(out) {}

  template <class T>
  void field(const char* key, const T& value, const char* doc, Check /*check*/ = {}) {
    out_ << YAML::Key << key << YAML::Value;
    write(value);
    if (doc != nullptr && *doc != '\0' && !isBlock<T>()) out_ << YAML::Comment(doc);
  }
  void choice(const char* key, const std::string& value, std::span<const std::string_view> allowed, const char* doc);

  template <class E, std::size_t K>
  void choice(const char* key, const E& value, const std::array<Named<E>, K>& names, const char* doc) {
    std::array<std::string_view, K> allowed{};
    for (std::size_t k = 0; k < K; ++k) allowed[k] = names[k].name;
    choice(key, std::string(nameOf(value, names)), allowed, doc);
  }

  template <class T>
  static void writeStruct(YAML::Emitter& out, const T& value) {
    YamlWriter writer(out);
    out << YAML::BeginMap;
    // visit() is non-const so that one description serves reading too.
    const_cast<T&>(value).visit(writer);
    out << YAML::EndMap;
  }

 private:
  template <class T>
  static constexpr bool isBlock() {
    if constexpr (IsVector<T>::value) {
      return Visitable<typename T::value_type, YamlWriter>;
    } else {
      return Visitable<T, YamlWriter>;
    }
  }
  void write(double value);
  void write(int value);
  void write(std::uint64_t value);
  void write(bool value);
  void write(const std::string& value);
  void write(const Vec3& value);
  template <class T>
  void write(const std::optional<T>& value) {
    if (value) {
      write(*value);
    } else {
      out_ << "none";
    }
  }
  template <class T>
  void write(const std::vector<T>& value) {
    if constexpr (Visitable<T, YamlWriter>) {
      out_ << YAML::BeginSeq;
    } else {
      out_ << YAML::Flow << YAML::BeginSeq;
    }
    for (const auto& element : value) write(element);
    out_ << YAML::EndSeq;
  }
  template <class T>
  requires Visitable<T, YamlWriter>
  void write(const T& value) { writeStruct(out_, value); }

  YAML::Emitter& out_;
};

/// One override of a document: `key` a dotted field path (`world.uavs`),
/// `value` YAML text (`20`, `[0, 0, 40]`, `{kind: uniform}`), `flag` how the
/// user wrote it (`--set world.uavs=20`), cited in errors instead of a line.
struct Override {
  std::string key;
  std::string value;
  std::string flag;
};

/// "key=value" given with `flag` (e.g. "--set"); ConfigError naming the flag
/// when there is no '=' or the key is not a dotted path of names.
Override parseOverride(const std::string& text, const std::string& flag);

/// The document of `file` layered: the files its `base:` chain names (each
/// relative to the folder of the file that names it) under it, `overrides`
/// over it in order. A mapping merges key by key; any other value replaces.
/// `context` learns which part came from where. Throws ConfigError (a file
/// that cannot be read, a syntax error, a cycle of bases, a bad override).
YAML::Node layeredDocument(const std::string& file, const std::vector<Override>& overrides, ReadContext& context);

/// Reads a config struct from a YAML file (with its bases) and overrides.
/// Throws ConfigError.
template <class T>
T loadFile(const std::string& file, const std::vector<Override>& overrides = {}, const ExtraChoices& extra = {}) {
  ReadContext context{file, {}, {}, extra};
  YAML::Node root = layeredDocument(file, overrides, context);
  T value{};
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  YamlReader::readStruct(root, "", context, value);
  return value;
}

/// Reads a config struct from YAML text (`name` stands in for the file name).
template <class T>
T loadString(const std::string& text, const std::string& name = "<string>", const ExtraChoices& extra = {}) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& error) {
    throw ConfigError(name + ":" + std::to_string(error.mark.line + 1) + ": YAML syntax error: " + error.msg);
  }
  ReadContext context{name, {}, {}, extra};
  T value{};
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  YamlReader::readStruct(root, "", context, value);
  return value;
}

/// The fully resolved config as YAML text.
template <class T>
std::string toYaml(const T& value) {
  YAML::Emitter out;
  out.SetIndent(2);
  YamlWriter::writeStruct(out, value);
  return std::string(out.c_str()) + "\n";
}

}  // namespace swarmtrack::config
