#pragma once
// Our layer over yaml-cpp: every config text (a file, a `--set` value, a
// string) is screened before yaml-cpp builds its nodes. Caps on the size, the
// nesting depth and the number of nodes after alias expansion keep a hostile
// file from exhausting memory or the stack; the text must be UTF-8 (a BOM is
// dropped, CRLF line ends read like LF); a key given twice in one mapping is
// refused with both lines. docs/reliability.md lists the guarantees and tests.

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>
#include <string_view>

namespace swarmtrack::config {

/// The caps of one text. A scenario file is a few kB; these are far above.
struct YamlLimits {
  std::size_t maxBytes = std::size_t{1} << 20;  ///< 1 MiB of text
  int maxDepth = 64;                            ///< nested mappings and lists
  std::size_t maxNodes = 100000;                ///< nodes, with every alias expanded
};

/// The bytes of a config file: it must exist, be a regular file (not a
/// folder, a pipe or a device), be readable and hold at most
/// `limits.maxBytes`. ConfigError "FILE: reason" otherwise.
std::string readConfigFile(const std::string& file, const YamlLimits& limits = {});

/// The first (and only) YAML document of `text`, screened as above.
/// `name` starts every message; with `citeLines` "NAME:LINE: reason",
/// without (a command-line value) "NAME: reason". An empty text (or only
/// whitespace and comments) gives a null node. Throws ConfigError.
YAML::Node parseYaml(std::string_view text, const std::string& name, bool citeLines = true,
                     const YamlLimits& limits = {});

/// A name that may become a folder or file name: 1 to 100 bytes of letters,
/// digits, '.', '_' or '-', not starting with '.' (so never "." or "..", never
/// hidden, never a path).
bool isSafeFileName(std::string_view name);

}  // namespace swarmtrack::config
