// A config document from layers: `base:` files under a file, overrides over it.
#include "swarmtrack/core/config/archive.hpp"
#include "swarmtrack/core/config/safe_yaml.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace swarmtrack::config {

namespace {

constexpr const char* kBaseKey = "base";

std::string joinPath(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

// Drops the sources recorded at or under `path`: a layer replaced that part.
void forget(std::map<std::string, Source>& sources, const std::string& path) {
  for (auto it = sources.lower_bound(path); it != sources.end() && it->first.starts_with(path);) {
    const bool under = it->first.size() == path.size() || path.empty() || it->first[path.size()] == '.' ||
                       it->first[path.size()] == '[';
    it = under ? sources.erase(it) : std::next(it);
  }
}

std::optional<YAML::Node> child(const YAML::Node& map, const std::string& key) {
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) return it->second;
  }
  return std::nullopt;
}

// `overlay` over `base` at `path`: mappings merge key by key, anything else
// replaces. The merged nodes are the layers' own, so their lines are kept;
// `sources` learns which layer each part is from.
YAML::Node overlayNode(const YAML::Node& base, const YAML::Node& overlay, const std::string& path, const Source& source,
                       ReadContext& context) {
  auto& sources = context.sources;
  if (!base.IsMap() || !overlay.IsMap()) {
    forget(sources, path);
    sources[path] = source;
    return overlay;
  }
  YAML::Node merged(YAML::NodeType::Map);
  for (auto it = base.begin(); it != base.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (child(overlay, key)) continue;
    const std::string keyPath = joinPath(path, key);
    if (sources.find(keyPath) == sources.end()) sources[keyPath] = *context.sourceOf(keyPath);
    merged.force_insert(it->first, it->second);
  }
  for (auto it = overlay.begin(); it != overlay.end(); ++it) {
    const std::string key = it->first.Scalar();
    const std::optional<YAML::Node> under = child(base, key);
    const std::string keyPath = joinPath(path, key);
    merged.force_insert(it->first, under ? overlayNode(*under, it->second, keyPath, source, context) : it->second);
    if (!under) {
      forget(sources, keyPath);
      sources[keyPath] = source;
    }
  }
  sources[path] = source;
  return merged;
}

// The file's one document, screened (safe_yaml.hpp). A file with no settings
// at all is refused: `{}` asks for every default.
YAML::Node loadDocument(const std::string& file) {
  const YAML::Node root = parseYaml(readConfigFile(file), file);
  if (!root.IsDefined() || root.IsNull()) {
    throw ConfigError(file +
                      ": the file holds no settings (empty, or only whitespace and comments); write {} "
                      "for every default");
  }
  return root;
}

std::string chainText(const std::vector<std::filesystem::path>& chain, const std::filesystem::path& last) {
  std::string text;
  for (const auto& file : chain) text += file.string() + " -> ";
  return text + last.string();
}

// The file `base` (a node of `file`) names: relative to the folder of `file`,
// existing, and not one of the files that led here.
std::filesystem::path baseFile(const std::string& file, const YAML::Node& base,
                               const std::vector<std::filesystem::path>& chain) {
  const std::string where = file + ":" + std::to_string(base.Mark().line + 1) + ": base = ";
  if (!base.IsScalar() || base.Scalar().empty()) throw ConfigError(where + "<not a name>: expected a file name");
  const std::filesystem::path target = std::filesystem::path(file).parent_path() / base.Scalar();
  if (!std::filesystem::is_regular_file(target)) {
    throw ConfigError(where + base.Scalar() + ": cannot open " + target.string());
  }
  const auto canonical = std::filesystem::weakly_canonical(target);
  if (std::find(chain.begin(), chain.end(), canonical) != chain.end()) {
    throw ConfigError(where + base.Scalar() + ": the bases form a cycle: " + chainText(chain, canonical));
  }
  return target;
}

// The document of `file` with its bases under it. `chain`: the files that
// named this one, outermost first.
YAML::Node resolveFile(const std::string& file, std::vector<std::filesystem::path>& chain, ReadContext& context) {
  const YAML::Node raw = loadDocument(file);
  const std::optional<YAML::Node> base = raw.IsMap() ? child(raw, kBaseKey) : std::nullopt;
  if (!base) {
    context.sources[""] = Source{file, true};
    return raw;
  }
  chain.push_back(std::filesystem::weakly_canonical(file));
  const YAML::Node under = resolveFile(baseFile(file, *base, chain).string(), chain, context);
  chain.pop_back();
  YAML::Node own(YAML::NodeType::Map);
  for (auto it = raw.begin(); it != raw.end(); ++it) {
    if (!(it->first.IsScalar() && it->first.Scalar() == kBaseKey)) own.force_insert(it->first, it->second);
  }
  return overlayNode(under, own, "", Source{file, true}, context);
}

bool isName(std::string_view part) {
  return !part.empty() && std::all_of(part.begin(), part.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
  });
}

// The override as a document of its own: {world: {uavs: 20}}.
YAML::Node overrideDocument(const Override& change) {
  YAML::Node node = parseYaml(change.value, change.flag + ": " + change.key + " = " + change.value, false);
  std::string rest = change.key;
  for (auto dot = rest.rfind('.');; dot = rest.rfind('.')) {
    YAML::Node parent(YAML::NodeType::Map);
    parent[dot == std::string::npos ? rest : rest.substr(dot + 1)] = node;
    node = parent;
    if (dot == std::string::npos) return node;
    rest.resize(dot);
  }
}

}  // namespace

Override parseOverride(const std::string& text, const std::string& flag) {
  const auto equals = text.find('=');
  const std::string written = flag + " " + text;
  if (equals == std::string::npos) throw ConfigError(written + ": expected key=value (e.g. world.uavs=20)");
  Override change{text.substr(0, equals), text.substr(equals + 1), written};
  std::string_view key = change.key;
  for (auto dot = key.find('.');; dot = key.find('.')) {
    if (!isName(key.substr(0, dot))) {
      throw ConfigError(written + ": '" + change.key + "' is not a dotted field path (e.g. world.uavs=20)");
    }
    if (dot == std::string_view::npos) break;
    key.remove_prefix(dot + 1);
  }
  if (change.key == kBaseKey) throw ConfigError(written + ": base = " + change.value + ": only a file names its base");
  return change;
}

YAML::Node layeredDocument(const std::string& file, const std::vector<Override>& overrides, ReadContext& context) {
  std::vector<std::filesystem::path> chain;
  YAML::Node document = resolveFile(file, chain, context);
  for (const Override& change : overrides) {
    document = overlayNode(document, overrideDocument(change), "", Source{change.flag, false}, context);
  }
  return document;
}

}  // namespace swarmtrack::config
