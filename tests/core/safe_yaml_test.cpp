// The screen over yaml-cpp (safe_yaml.hpp): each cap at its edge, duplicate
// keys, encodings. The CLI-level cases are in tests/bad_inputs/.
#include "swarmtrack/core/config/safe_yaml.hpp"

#include "swarmtrack/core/config/archive.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace swarmtrack::config;

namespace {

std::string errorOf(const std::string& text, const YamlLimits& limits = {}, bool citeLines = true) {
  try {
    (void)parseYaml(text, "t.yaml", citeLines, limits);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string nested(int depth) { return std::string(static_cast<std::size_t>(depth), '[') + std::string(depth, ']'); }

}  // namespace

TEST(SafeYaml, DepthCapIsExact) {
  const YamlLimits limits{.maxDepth = 5};
  EXPECT_EQ(errorOf(nested(5), limits), "");
  EXPECT_NE(errorOf(nested(6), limits).find("t.yaml:1: nested more than 5"), std::string::npos);
}

TEST(SafeYaml, AliasesCountWithWhatTheyStandFor) {
  // The root mapping 1, keys a and b 2, a's list and its two items 3, b's
  // list 1 and two aliases of a's list, 3 nodes each: 13.
  const std::string text = "a: &a [x, y]\nb: [*a, *a]\n";
  EXPECT_EQ(errorOf(text, YamlLimits{.maxNodes = 13}), "");
  EXPECT_NE(errorOf(text, YamlLimits{.maxNodes = 12}).find("aliases expanded"), std::string::npos);
}

TEST(SafeYaml, SizeCapIsExact) {
  const std::string text = "a: " + std::string(10, 'x');  // 13 bytes
  EXPECT_EQ(errorOf(text, YamlLimits{.maxBytes = 13}), "");
  EXPECT_NE(errorOf(text, YamlLimits{.maxBytes = 12}).find("larger than 12 bytes"), std::string::npos);
}

TEST(SafeYaml, DuplicateKeysAreRefusedWithBothLines) {
  EXPECT_EQ(errorOf("a: 1\nb:\n  c: 1\n  c: 2\n"),
            "t.yaml:4: duplicate key 'c' (first given at line 3 in the same mapping)");
  // The same key in two different mappings is fine; so is a repeated value.
  EXPECT_EQ(errorOf("a: {c: 1}\nb: {c: 1}\nd: [c, c]\n"), "");
  EXPECT_NE(errorOf("{a: 1, a: 2}", {}, false).find("t.yaml: duplicate key 'a' (first given earlier"),
            std::string::npos);
}

TEST(SafeYaml, BomAndCrlfReadLikePlainText) {
  const YAML::Node plain = parseYaml("a: 1\nb: [2, 3]\n", "p");
  const YAML::Node marked = parseYaml(
      "\xEF\xBB\xBF"
      "a: 1\r\nb: [2, 3]\r\n",
      "m");
  EXPECT_EQ(marked["a"].as<int>(), plain["a"].as<int>());
  EXPECT_EQ(marked["b"][1].as<int>(), 3);
  EXPECT_EQ(marked.size(), 2U);
}

TEST(SafeYaml, OnlyUtf8Text) {
  EXPECT_EQ(errorOf("a: caf\xC3\xA9\n"), "");
  EXPECT_EQ(errorOf("a: \xF0\x9F\x9A\x81\n"), "");  // a 4-byte sequence
  EXPECT_NE(errorOf("a: 1\nb: caf\xE9\n").find("t.yaml:2: not valid UTF-8 (byte 0xE9)"), std::string::npos);
  EXPECT_NE(errorOf("a: \xED\xA0\x80\n").find("not valid UTF-8"), std::string::npos);      // a surrogate
  EXPECT_NE(errorOf("a: \xF4\x90\x80\x80\n").find("not valid UTF-8"), std::string::npos);  // above U+10FFFF
  EXPECT_NE(errorOf(std::string("a: 1\0", 5)).find("control character 0x00"), std::string::npos);
}

TEST(SafeYaml, OneDocumentOnly) {
  EXPECT_NE(errorOf("a: 1\n---\nb: 2\n").find("more than one YAML document"), std::string::npos);
  EXPECT_TRUE(parseYaml("", "e").IsNull());
}

TEST(SafeYaml, SafeFileNames) {
  for (const char* name : {"paper", "large-1e4", "a.b_c", "X"}) EXPECT_TRUE(isSafeFileName(name)) << name;
  for (const char* name : {"", ".", "..", ".hidden", "a/b", "../x", "a b", "a\\b", "caf\xC3\xA9", "a:b"}) {
    EXPECT_FALSE(isSafeFileName(name)) << name;
  }
  EXPECT_TRUE(isSafeFileName(std::string(100, 'a')));
  EXPECT_FALSE(isSafeFileName(std::string(101, 'a')));
}
