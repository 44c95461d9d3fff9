// A config file and the chain of bases its `extends:` names, read and merged
// into one tree; and a config text given directly (ParseConfigText).
#include <algorithm>
#include <filesystem>
#include <optional>
#include <vector>

#include "quadtune/config/config_tree.h"
#include "quadtune/config/internal/config_bytes.h"
#include "quadtune/config/internal/config_value.h"
#include "quadtune/config/internal/config_yaml.h"

namespace quadtune::config {

using detail::Merge;
using detail::ParseYaml;
using detail::Quote;
using detail::ReadConfigBytes;
using detail::RequireUtf8Path;

namespace {

namespace fs = std::filesystem;

// A config's root must be a map; an empty file is an empty map.
void RequireMapRoot(ConfigValue* root, const std::string& file) {
  if (root->kind == ConfigValue::Kind::kNull) {
    root->kind = ConfigValue::Kind::kMap;
    root->location = {file, 1, 1};
  }
  if (root->kind != ConfigValue::Kind::kMap)
    throw ConfigError(root->location.ToString() + ": config = " + Quote(*root) +
                      ": must be a map of sections");
}

// Reads `path` and the chain of files its `extends:` names, base last, as a
// loop (no recursion: a chain of thousands of files once overflowed the
// stack), then merges them from the base up.
ConfigValue LoadChain(const fs::path& top) {
  std::vector<ConfigValue> files;  // files[0] is `top`, files.back() the last base
  std::vector<fs::path> chain;     // canonical paths read so far, for cycles
  fs::path path = top;
  std::optional<ConfigValue> extends;  // the value that named `path` (none for the top file)
  for (;;) {
    // Messages about the file itself are located where it was named.
    const std::string prefix =
        !extends ? std::string()
                 : extends->location.ToString() + ": extends = " + extends->scalar + ": ";
    RequireUtf8Path(path, prefix);
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(path, ec);
    if (!ec && std::find(chain.begin(), chain.end(), canonical) != chain.end()) {
      std::string cycle;
      for (const fs::path& p : chain) cycle += p.filename().string() + " -> ";
      throw ConfigError(extends->location.ToString() + ": extends: cyclic chain " + cycle +
                        path.filename().string());
    }
    if (extends && files.size() > static_cast<size_t>(kMaxExtendsDepth)) {
      throw ConfigError(prefix + "the extends: chain is longer than " +
                        std::to_string(kMaxExtendsDepth) + " files (" + top.filename().string() +
                        " and its bases)");
    }
    ConfigValue root = ParseYaml(ReadConfigBytes(path, prefix), path.string());
    RequireMapRoot(&root, path.string());
    chain.push_back(canonical);
    ConfigValue* base_name = root.Find("extends");
    if (base_name == nullptr) {
      files.push_back(std::move(root));
      break;
    }
    if (base_name->kind != ConfigValue::Kind::kScalar || base_name->scalar.empty())
      throw ConfigError(base_name->location.ToString() + ": extends = " + Quote(*base_name) +
                        ": must be a file name");
    extends = *base_name;
    const fs::path next = path.parent_path() / base_name->scalar;
    root.map.erase(std::remove_if(root.map.begin(), root.map.end(),
                                  [](const auto& kv) { return kv.first == "extends"; }),
                   root.map.end());
    files.push_back(std::move(root));
    path = next;
  }
  ConfigValue merged = std::move(files.back());
  for (size_t i = files.size() - 1; i-- > 0;) Merge(files[i], &merged);
  return merged;
}

}  // namespace

ConfigValue LoadConfigFile(const std::string& path) { return LoadChain(fs::path(path)); }

ConfigValue ParseConfigText(const std::string& text, const std::string& name) {
  ConfigValue root = ParseYaml(text, name);
  if (root.kind == ConfigValue::Kind::kNull) root.location = {name, 1, 1};
  RequireMapRoot(&root, name);
  return root;
}

}  // namespace quadtune::config
