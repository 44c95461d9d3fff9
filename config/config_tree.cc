#include "quadtune/config/config_tree.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "quadtune/core/format.h"

namespace quadtune::config {
namespace {

namespace fs = std::filesystem;

Location At(const std::string& file, const YAML::Mark& mark) {
  return {file, mark.line + 1, mark.column + 1};
}

std::string Join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

// A config holds a few hundred values. YAML aliases share a node, which
// Convert copies at each use, so nested aliases could expand a small file
// without bound ("billion laughs"); this caps the values one text may give.
constexpr size_t kMaxValues = kMaxConfigValues;
// A config nests a handful of levels; an alias inside its own anchor nests
// without end. Either way the recursion below must stay off the stack's end.
constexpr int kMaxDepth = kMaxConfigNesting;

// A byte sequence that is not UTF-8 (RFC 3629: no overlong forms, no
// surrogates, nothing above U+10FFFF) would be copied into result.json and
// metrics.json, whose writer refuses it after all the work is done; so it is
// refused here, at load time. Returns the offset of the first bad byte, or
// npos.
size_t FirstInvalidUtf8(const std::string& s) {
  const auto* p = reinterpret_cast<const unsigned char*>(s.data());
  const size_t n = s.size();
  size_t i = 0;
  while (i < n) {
    const unsigned char c = p[i];
    if (c < 0x80) {
      ++i;
      continue;
    }
    size_t len = 0;
    unsigned char lo = 0x80, hi = 0xBF;
    if (c >= 0xC2 && c <= 0xDF)
      len = 2;
    else if (c >= 0xE0 && c <= 0xEF) {
      len = 3;
      if (c == 0xE0) lo = 0xA0;
      if (c == 0xED) hi = 0x9F;
    } else if (c >= 0xF0 && c <= 0xF4) {
      len = 4;
      if (c == 0xF0) lo = 0x90;
      if (c == 0xF4) hi = 0x8F;
    } else {
      return i;
    }
    if (i + len > n) return i;
    if (p[i + 1] < lo || p[i + 1] > hi) return i;
    for (size_t k = 2; k < len; ++k)
      if (p[i + k] < 0x80 || p[i + k] > 0xBF) return i;
    i += len;
  }
  return std::string::npos;
}

std::string HexByte(unsigned char c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02x", c);
  return buf;
}

// Throws for the first non-UTF-8 byte of a text, located at its line and
// column (the column counts bytes).
void RequireUtf8Text(const std::string& text, const std::string& name) {
  const size_t bad = FirstInvalidUtf8(text);
  if (bad == std::string::npos) return;
  const size_t line_start = text.rfind('\n', bad == 0 ? 0 : bad - 1);
  const size_t line =
      1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(bad), '\n');
  const size_t column =
      bad - (line_start == std::string::npos || bad == 0 ? 0 : line_start + 1) + 1;
  throw ConfigError(name + ":" + std::to_string(line) + ":" + std::to_string(column) +
                    ": config: byte " + HexByte(static_cast<unsigned char>(text[bad])) +
                    " is not UTF-8 (configs are UTF-8 text: re-save the file as UTF-8)");
}

void ReadTag(const YAML::Node& node, const std::string& path, ConfigValue* v);

// `path` is the key path of `node` ("" for the root), for messages;
// `budget` counts the values still allowed; `depth` is the nesting of `node`.
// `aliases`: the text defines anchors, so values may be shared.
ConfigValue Convert(const YAML::Node& node, const std::string& file, const std::string& path,
                    size_t* budget, bool aliases, int depth = 0) {
  ConfigValue v;
  v.location = At(file, node.Mark());
  if (depth > kMaxDepth) {
    // The first levels say where; cut before a key or index, not inside one.
    const std::string shown =
        path.size() > 60 ? path.substr(0, path.find_last_of("[.", 60)) + "..." : path;
    throw ConfigError(v.location.ToString() + ": " + shown + ": nested more than " +
                      std::to_string(kMaxDepth) + " levels deep (an alias inside its own anchor?)");
  }
  if (*budget == 0) {
    // Only a text with anchors can expand through aliases; a plain long list
    // is told so.
    throw ConfigError(
        v.location.ToString() + ": " + (path.empty() ? "config" : path) +
        (aliases
             ? ": the config expands to more than " + std::to_string(kMaxValues) +
                   " values (aliases of aliases?)"
             : ": the config holds more than " + std::to_string(kMaxValues) +
                   " values (a config holds a few hundred; is this list meant to be this long?)"));
  }
  --*budget;
  switch (node.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined: v.kind = ConfigValue::Kind::kNull; break;
    case YAML::NodeType::Scalar:
      v.kind = ConfigValue::Kind::kScalar;
      v.scalar = node.Scalar();
      // An escape ("\\ud800") can make a scalar that is not UTF-8 from text that is.
      if (FirstInvalidUtf8(v.scalar) != std::string::npos)
        throw ConfigError(
            v.location.ToString() + ": " + (path.empty() ? "config" : path) +
            ": the value is not UTF-8 text (an escape of a surrogate or a lone byte?)");
      break;
    case YAML::NodeType::Sequence:
      v.kind = ConfigValue::Kind::kSequence;
      for (const YAML::Node& item : node)
        v.sequence.push_back(Convert(item, file,
                                     path + "[" + std::to_string(v.sequence.size()) + "]", budget,
                                     aliases, depth + 1));
      break;
    case YAML::NodeType::Map:
      v.kind = ConfigValue::Kind::kMap;
      for (const auto& kv : node) {
        const Location key_loc = At(file, kv.first.Mark());
        if (!kv.first.IsScalar()) {
          const char* what = kv.first.IsSequence() ? "a list"
                             : kv.first.IsMap()    ? "a map"
                                                   : "empty";
          throw ConfigError(key_loc.ToString() + ": " + (path.empty() ? "config" : path) +
                            ": map keys must be plain names, not " + what);
        }
        const std::string key = kv.first.Scalar();
        if (FirstInvalidUtf8(key) != std::string::npos)
          throw ConfigError(key_loc.ToString() + ": " + (path.empty() ? "config" : path) +
                            ": a key is not UTF-8 text");
        if (const ConfigValue* first = v.Find(key)) {
          throw ConfigError(key_loc.ToString() + ": " + Join(path, key) +
                            ": appears twice in the same map (first at line " +
                            std::to_string(first->key_location.line) + ")");
        }
        ConfigValue child = Convert(kv.second, file, Join(path, key), budget, aliases, depth + 1);
        child.key_location = key_loc;
        if (child.kind == ConfigValue::Kind::kNull) child.location = key_loc;
        v.map.emplace_back(key, std::move(child));
      }
      break;
  }
  ReadTag(node, path, &v);
  return v;
}

std::string Quote(const ConfigValue& v) {
  switch (v.kind) {
    case ConfigValue::Kind::kScalar: return v.scalar;
    case ConfigValue::Kind::kNull: return "(empty)";
    case ConfigValue::Kind::kMap: return "(a map)";
    case ConfigValue::Kind::kSequence: return "(a list)";
  }
  return "";
}

// The text of a tag as a config writes it: "!!str" for the core schema's
// "tag:yaml.org,2002:str", a local "!mine" as it is.
std::string ShortTag(const std::string& tag) {
  const std::string core = "tag:yaml.org,2002:";
  return tag.rfind(core, 0) == 0 ? "!!" + tag.substr(core.size()) : tag;
}

// What a core tag says a value is, for messages.
const char* TagMeaning(const std::string& tag) {
  if (tag == "!!str") return "a string";
  if (tag == "!!int") return "an integer";
  if (tag == "!!float") return "a float";
  if (tag == "!!bool") return "a boolean";
  if (tag == "!!null") return "null";
  if (tag == "!!map") return "a map";
  if (tag == "!!seq") return "a list";
  return "";
}

// Sets v->tag from the node's explicit tag. Only the core schema's tags
// are read, and each must describe what it tags (`!!seq` on a list, `!!int`
// on an integer's text): the typed reads (ConfigMap::RequireTag) then
// refuse a value tagged as another type than the key reads. Any other tag
// (`!!binary`, `!!timestamp`, an application's `!mine`) would be silently
// ignored by every reader, so it is refused here, where it is written.
void ReadTag(const YAML::Node& node, const std::string& path, ConfigValue* v) {
  const std::string raw = node.Tag();
  // "?": a plain value, resolved by its key's type. "!": a quoted scalar,
  // which YAML resolves to a string as it does `!!str`: kept as "!", so that
  // a key that reads a number or a bool refuses "0.5" as it refuses
  // !!str 0.5, and says that the quotes make it a string.
  if (raw == "!" && v->kind == ConfigValue::Kind::kScalar) v->tag = "!";
  if (raw.empty() || raw == "?" || raw == "!") return;
  const std::string tag = ShortTag(raw);
  const std::string where = v->location.ToString() + ": " + (path.empty() ? "config" : path) +
                            (v->kind == ConfigValue::Kind::kScalar ? " = " + v->scalar : "");
  if (*TagMeaning(tag) == '\0')
    throw ConfigError(where + ": the YAML tag " + tag +
                      " is not read (a config value's type is its key's); of the tags only "
                      "!!str, !!int, !!float, !!bool, !!null, !!map and !!seq are honoured");
  using Kind = ConfigValue::Kind;
  bool fits = false;
  if (tag == "!!map")
    fits = v->kind == Kind::kMap;
  else if (tag == "!!seq")
    fits = v->kind == Kind::kSequence;
  else if (tag == "!!null")
    fits = v->kind == Kind::kNull ||
           (v->kind == Kind::kScalar &&
            (v->scalar.empty() || v->scalar == "null" || v->scalar == "~" || v->scalar == "Null"));
  else if (v->kind == Kind::kScalar) {
    const std::string& t = v->scalar;
    char* end = nullptr;
    if (tag == "!!str") {
      fits = true;
    } else if (tag == "!!int") {
      errno = 0;
      std::strtol(t.c_str(), &end, 10);
      fits = !t.empty() && end == t.c_str() + t.size() && errno != ERANGE;
    } else if (tag == "!!float") {
      // YAML's own infinities and NaN are floats too (a number key then
      // refuses them as not finite, as it does untagged).
      const std::string unsigned_text =
          !t.empty() && (t[0] == '-' || t[0] == '+') ? t.substr(1) : t;
      std::strtod(t.c_str(), &end);
      fits = (!t.empty() && end == t.c_str() + t.size()) || unsigned_text == ".inf" ||
             unsigned_text == ".Inf" || unsigned_text == ".INF" || t == ".nan" || t == ".NaN" ||
             t == ".NAN";
    } else {  // !!bool: the words ConfigMap::Bool reads
      fits = t == "true" || t == "false" || t == "yes" || t == "no" || t == "on" || t == "off";
    }
  }
  if (!fits)
    throw ConfigError(where + ": tagged " + tag + " (" + TagMeaning(tag) + "), but the value is " +
                      (v->kind == Kind::kMap        ? "a map"
                       : v->kind == Kind::kSequence ? "a list"
                       : v->kind == Kind::kNull     ? "empty"
                       : tag == "!!null"            ? "not null"
                                                    : std::string("not ") + TagMeaning(tag)));
  if (tag == "!!null") {
    v->kind = Kind::kNull;
    v->scalar.clear();
  }
  v->tag = tag;
}

// Sees only where each document of the stream starts, and where its first
// value starts: the parse that counts them builds no tree.
class DocumentStarts : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;  // at the document ('---' or its first token)
  std::vector<YAML::Mark> values;  // at its first value, the place a reader looks
  void OnDocumentStart(const YAML::Mark& mark) override {
    starts.push_back(mark);
    values.push_back(mark);
    first_ = true;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { Value(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { Value(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string&) override {
    Value(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    Value(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    Value(mark);
  }
  void OnMapEnd() override {}

 private:
  void Value(const YAML::Mark& mark) {
    if (first_) values.back() = mark;
    first_ = false;
  }
  bool first_ = false;
};

// A config text is one YAML document. The stream is parsed document by
// document (so a broken second one is a syntax error) and a second one is
// refused: it used to be dropped without a word. yaml-cpp's own LoadAll is
// not used: a token no rule consumes (a ',' outside a flow collection) ends
// each document where it began, so LoadAll collects empty documents until
// memory runs out. Here a document that starts where the one before it
// started is that stray token, and a syntax error at it. At most three
// documents are read, whatever the text holds.
void RequireOneDocument(const std::string& text, const std::string& name, const std::string& path) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts handler;
  while (handler.starts.size() < 3 && parser.HandleNextDocument(handler)) {
    const size_t n = handler.starts.size();
    if (n >= 2 && handler.starts[n - 1].pos == handler.starts[n - 2].pos) {
      const YAML::Mark mark = handler.starts[n - 1];
      const char c = mark.pos >= 0 && static_cast<size_t>(mark.pos) < text.size()
                         ? text[static_cast<size_t>(mark.pos)]
                         : '?';
      char shown[8];
      std::snprintf(shown, sizeof shown, c > ' ' && c < 0x7f ? "'%c'" : "0x%02x",
                    static_cast<unsigned char>(c));
      std::ostringstream os;
      os << name << ":" << mark.line + 1 << ":" << mark.column + 1
         << ": YAML syntax error: unexpected " << shown
         << " (no YAML value starts with it here; quote it if it belongs to a string)";
      throw ConfigError(os.str());
    }
  }
  if (handler.starts.size() > 1) {
    const YAML::Mark mark = handler.values[1];
    const Location at = mark.line >= 0 ? At(name, mark) : Location{name, 1, 1};
    throw ConfigError(at.ToString() + ": " + (path.empty() ? "config" : path) +
                      ": a second YAML document (after '---'); a config text holds one "
                      "document: merge the two, or put the second in a file of its own");
  }
}

ConfigValue ParseYaml(const std::string& text, const std::string& name,
                      const std::string& path = "") {
  // Every check on the raw text comes before yaml-cpp sees it: its parser
  // holds the whole tree (hundreds of bytes a value) and recurses per level.
  if (text.size() > kMaxConfigBytes) {
    throw ConfigError(name + ": config: " + std::to_string(text.size()) +
                      " bytes, more than the limit of " + std::to_string(kMaxConfigBytes) +
                      " bytes for one config text (a config is a few KB)");
  }
  RequireUtf8Text(text, name);
  try {
    size_t budget = kMaxValues;
    // An anchor is written '&name'; without one no value is shared.
    const bool aliases = text.find('&') != std::string::npos;
    RequireOneDocument(text, name, path);
    return Convert(YAML::Load(text), name, path, &budget, aliases);
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's own guard against a stack overflow says only "bad file".
    std::ostringstream os;
    os << name << ":" << e.mark.line + 1 << ":" << e.mark.column + 1 << ": "
       << (path.empty() ? "config" : path)
       << ": nested too deep for the YAML parser (lists or maps inside each other, more than "
       << kMaxDepth << " levels are refused)";
    throw ConfigError(os.str());
  } catch (const YAML::Exception& e) {
    std::ostringstream os;
    os << name << ":" << e.mark.line + 1 << ":" << e.mark.column + 1
       << ": YAML syntax error: " << e.msg;
    throw ConfigError(os.str());
  }
}

// Child keys override base keys; maps merge recursively.
void Merge(const ConfigValue& child, ConfigValue* base) {
  if (child.kind != ConfigValue::Kind::kMap || base->kind != ConfigValue::Kind::kMap) {
    const Location key_loc = base->key_location;
    *base = child;
    if (base->key_location.line == 0) base->key_location = key_loc;
    return;
  }
  for (const auto& [key, value] : child.map) {
    ConfigValue* existing = base->Find(key);
    if (existing == nullptr) {
      base->map.emplace_back(key, value);
    } else {
      Merge(value, existing);
      existing->key_location = value.key_location;
    }
  }
  base->location = child.location;
}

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

// Reads at most kMaxConfigBytes + 1 bytes of `path`, so that a device
// (/dev/zero), a FIFO or an endless stream is refused once it is too long
// instead of growing without bound. `prefix` locates messages about the file.
std::string ReadConfigBytes(const fs::path& path, const std::string& prefix) {
  const std::string shown = "'" + path.string() + "'";
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    const int err = errno;
    std::string why;
    if (err == ENOENT)
      why = "no such file";
    else if (err == ELOOP)
      why = "a symbolic link loop: the links point at each other";
    else if (err == EACCES)
      why = "permission denied";
    else if (err == ENOTDIR)
      why = "a part of the path is not a folder";
    else
      why = std::strerror(err);
    throw ConfigError(prefix + "cannot read config file " + shown + " (" + why + ")");
  }
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
    ::close(fd);
    throw ConfigError(prefix + shown + " is a folder, not a config file");
  }
  std::string text;
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      throw ConfigError(prefix + "cannot read config file " + shown +
                        " (read error: " + std::strerror(err) + ")");
    }
    if (n == 0) break;
    text.append(buffer, static_cast<size_t>(n));
    if (text.size() > kMaxConfigBytes) {
      ::close(fd);
      throw ConfigError(prefix + "config file " + shown + " is larger than the limit of " +
                        std::to_string(kMaxConfigBytes) +
                        " bytes (a config is a few KB; is it a device or a stream?)");
    }
  }
  ::close(fd);
  return text;
}

// A file name is copied into every result (result.json's "config"), whose
// writer refuses bytes that are not UTF-8: refused here, before any work.
void RequireUtf8Path(const fs::path& path, const std::string& prefix) {
  const std::string name = path.string();
  const size_t bad = FirstInvalidUtf8(name);
  if (bad == std::string::npos) return;
  std::string escaped;
  for (unsigned char c : name) {
    if (c >= 0x20 && c < 0x7f)
      escaped += static_cast<char>(c);
    else
      escaped += "\\x" + HexByte(c).substr(2);
  }
  throw ConfigError(
      prefix + "config file name '" + escaped + "': byte " +
      HexByte(static_cast<unsigned char>(name[bad])) + " at offset " + std::to_string(bad) +
      " is not UTF-8 (results record the name; rename the file or a folder above it)");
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

size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      cur[j] =
          std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

}  // namespace

std::string ClosestMatch(const std::string& text, const std::vector<std::string>& candidates) {
  std::string best;
  size_t best_distance = std::numeric_limits<size_t>::max();
  for (const std::string& c : candidates) {
    const size_t d = EditDistance(text, c);
    if (d < best_distance) best_distance = d, best = c;
  }
  return !best.empty() && best_distance <= std::max<size_t>(2, text.size() / 3) ? best : "";
}

std::string Location::ToString() const {
  std::ostringstream os;
  os << file;
  if (line > 0) os << ":" << line << ":" << column;
  return os.str();
}

const ConfigValue* ConfigValue::Find(const std::string& key) const {
  for (const auto& kv : map)
    if (kv.first == key) return &kv.second;
  return nullptr;
}
ConfigValue* ConfigValue::Find(const std::string& key) {
  for (auto& kv : map)
    if (kv.first == key) return &kv.second;
  return nullptr;
}

ConfigValue LoadConfigFile(const std::string& path) { return LoadChain(fs::path(path)); }

ConfigValue ParseConfigText(const std::string& text, const std::string& name) {
  ConfigValue root = ParseYaml(text, name);
  if (root.kind == ConfigValue::Kind::kNull) root.location = {name, 1, 1};
  RequireMapRoot(&root, name);
  return root;
}

void ApplyOverride(const std::string& assignment, ConfigValue* root) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("--set '" + assignment +
                      "': expected key.path=value (for example --set simulation.horizon=2)");
  const std::string key_path = assignment.substr(0, eq);
  if (const size_t bad = FirstInvalidUtf8(assignment); bad != std::string::npos)
    throw ConfigError("--set " + key_path.substr(0, std::min(bad, key_path.size())) + ": byte " +
                      HexByte(static_cast<unsigned char>(assignment[bad])) + " at offset " +
                      std::to_string(bad) +
                      " of the assignment is not UTF-8 (values are UTF-8 text)");
  // An empty value would parse as null, which silently restores the default.
  if (assignment.find_first_not_of(" \t", eq + 1) == std::string::npos)
    throw ConfigError("--set '" + assignment + "': empty value; give one (for example --set " +
                      key_path + "=1), or leave the --set out to keep the config's value");
  ApplyOverrideValue(key_path, ParseYaml(assignment.substr(eq + 1), "--set " + key_path, key_path),
                     root);
}

void ApplyOverrideValue(const std::string& key_path, ConfigValue value, ConfigValue* root,
                        const std::string& source) {
  const std::string where = source.empty() ? "--set " + key_path : source;
  const Location loc{where, 0, 0};
  value.location = loc;
  value.key_location = loc;
  ConfigValue* node = root;
  std::stringstream parts(key_path);
  std::string part;
  std::vector<std::string> keys;
  while (std::getline(parts, part, '.')) {
    if (part.empty()) throw ConfigError(where + ": empty key in '" + key_path + "'");
    keys.push_back(part);
  }
  if (keys.empty()) throw ConfigError(where + ": empty key path");
  for (size_t i = 0; i < keys.size(); ++i) {
    if (node->kind == ConfigValue::Kind::kNull) node->kind = ConfigValue::Kind::kMap;
    if (node->kind != ConfigValue::Kind::kMap)
      throw ConfigError(where + ": '" + keys[i - 1] + "' is not a map");
    ConfigValue* child = node->Find(keys[i]);
    if (child == nullptr) {
      node->map.emplace_back(keys[i], ConfigValue{});
      child = &node->map.back().second;
      child->location = loc;
      child->key_location = loc;
    }
    node = child;
  }
  Merge(value, node);
  node->location = loc;
  node->key_location = loc;
}

std::string RenderFlow(const ConfigValue& v) {
  switch (v.kind) {
    case ConfigValue::Kind::kNull: return "null";
    case ConfigValue::Kind::kScalar: return v.scalar;
    case ConfigValue::Kind::kSequence: {
      std::string s = "[";
      for (size_t i = 0; i < v.sequence.size(); ++i)
        s += (i ? ", " : "") + RenderFlow(v.sequence[i]);
      return s + "]";
    }
    case ConfigValue::Kind::kMap: {
      std::string s = "{";
      for (size_t i = 0; i < v.map.size(); ++i)
        s += (i ? ", " : "") + v.map[i].first + ": " + RenderFlow(v.map[i].second);
      return s + "}";
    }
  }
  return "";
}

bool Range::Contains(double v) const {
  if (std::isnan(v)) return false;
  const bool lo = min_inclusive ? v >= min : v > min;
  const bool hi = max_inclusive ? v <= max : v < max;
  return lo && hi;
}

std::string Range::Describe() const {
  std::ostringstream os;
  const bool has_min = std::isfinite(min), has_max = std::isfinite(max);
  if (has_min && has_max) {
    os << "must be in " << (min_inclusive ? "[" : "(") << min << ", " << max
       << (max_inclusive ? "]" : ")");
  } else if (has_min) {
    os << "must be " << (min_inclusive ? ">= " : "> ") << min;
  } else if (has_max) {
    os << "must be " << (max_inclusive ? "<= " : "< ") << max;
  } else {
    os << "must be a finite number";
  }
  return os.str();
}

struct ResolvedTree::Node {
  YAML::Node yaml;
};

ResolvedTree::ResolvedTree()
    : node_(std::make_shared<Node>(Node{YAML::Node(YAML::NodeType::Map)})) {}

ResolvedTree::ResolvedTree(std::shared_ptr<Node> node) : node_(std::move(node)) {}

ConfigMap::ConfigMap(const ConfigValue* value, std::string path, ResolvedTree resolved,
                     Location parent)
    : value_(value),
      path_(std::move(path)),
      resolved_(std::move(resolved)),
      parent_location_(std::move(parent)) {
  if (value_ != nullptr && value_->kind == ConfigValue::Kind::kNull) value_ = nullptr;
  if (value_ != nullptr && value_->kind != ConfigValue::Kind::kMap) {
    throw ConfigError(value_->location.ToString() + ": " + (path_.empty() ? "config" : path_) +
                      " = " + Quote(*value_) + ": must be a map of keys");
  }
}

const Location& ConfigMap::location() const {
  return value_ != nullptr ? value_->location : parent_location_;
}

std::string ConfigMap::KeyPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

std::vector<std::string> ConfigMap::Keys() const {
  std::vector<std::string> keys;
  if (value_ != nullptr)
    for (const auto& kv : value_->map) keys.push_back(kv.first);
  return keys;
}

bool ConfigMap::IsMap(const std::string& key) const {
  return Has(key) && value_->Find(key)->kind == ConfigValue::Kind::kMap;
}

bool ConfigMap::Has(const std::string& key) const {
  return value_ != nullptr && value_->Find(key) != nullptr &&
         value_->Find(key)->kind != ConfigValue::Kind::kNull;
}

void ConfigMap::Fail(const std::string& key, const std::string& rule) const {
  const ConfigValue* v = value_ != nullptr ? value_->Find(key) : nullptr;
  if (v != nullptr) {
    throw ConfigError(v->location.ToString() + ": " + KeyPath(key) + " = " + Quote(*v) + ": " +
                      rule);
  }
  throw ConfigError(location().ToString() + ": " + KeyPath(key) + ": " + rule);
}

const ConfigValue* ConfigMap::Scalar(const std::string& key, const char* expected) {
  read_.insert(key);
  if (!Has(key)) return nullptr;
  const ConfigValue* v = value_->Find(key);
  if (v->kind != ConfigValue::Kind::kScalar) Fail(key, std::string("must be ") + expected);
  return v;
}

double ConfigMap::ParseNumber(const ConfigValue& v, const std::string& key_path) const {
  RequireTag(v, key_path, {"!!float", "!!int"}, "a number");
  const std::string& s = v.scalar;
  errno = 0;
  char* end = nullptr;
  const double d = std::strtod(s.c_str(), &end);
  const std::string where = v.location.ToString() + ": " + key_path + " = " + s + ": ";
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(d))
    throw ConfigError(where + "must be a finite number");
  // The rule: a number is any finite double, subnormals (down to 4.9e-324)
  // included; each key's range then does its own job. strtod reports
  // ERANGE for a subnormal result too, which once refused 5e-324 as "not
  // finite"; only a text too small for any double, which would read as 0,
  // is refused for it (an overflow gave inf, refused above).
  if (errno == ERANGE && d == 0.0)
    throw ConfigError(where +
                      "is nonzero but below the smallest double (4.9e-324), so it would read as "
                      "0; write 0, or a number of magnitude >= 4.9e-324");
  return d;
}

void ConfigMap::RequireTag(const ConfigValue& v, const std::string& key_path,
                           std::initializer_list<const char*> tags, const char* expected) const {
  if (v.tag.empty()) return;
  const bool quoted = v.tag == "!";
  for (const char* t : tags)
    if (v.tag == t || (quoted && std::string(t) == "!!str")) return;
  if (quoted)
    throw ConfigError(v.location.ToString() + ": " + key_path + " = " + Quote(v) +
                      ": quoted, so a string, not " + expected + " (write it without the quotes)");
  throw ConfigError(v.location.ToString() + ": " + key_path + " = " + Quote(v) + ": tagged " +
                    v.tag + ": " + TagMeaning(v.tag) + ", not " + expected);
}

void ConfigMap::RefuseTag(const ConfigValue& v, const std::string& key_path) const {
  // Quotes are no tag: the value is its text either way.
  if (v.tag.empty() || v.tag == "!") return;
  throw ConfigError(v.location.ToString() + ": " + key_path + " = " + Quote(v) + ": tagged " +
                    v.tag +
                    ", but this value is passed on as its text, which is typed where it "
                    "is used: a tag would be lost on the way; remove it");
}

double ConfigMap::Number(const std::string& key, double default_value, const Range& range) {
  const ConfigValue* v = Scalar(key, "a number");
  const double d = v != nullptr ? ParseNumber(*v, KeyPath(key)) : default_value;
  if (v != nullptr && !range.Contains(d)) Fail(key, range.Describe());
  resolved_.node_->yaml[key] = FormatDouble(d);
  return d;
}

double ConfigMap::RequiredNumber(const std::string& key, const Range& range) {
  if (!Has(key)) Fail(key, "is required");
  return Number(key, 0.0, range);
}

long ConfigMap::Integer(const std::string& key, long default_value, long min, long max) {
  const ConfigValue* v = Scalar(key, "an integer");
  long n = default_value;
  if (v != nullptr) {
    RequireTag(*v, KeyPath(key), {"!!int"}, "an integer");
    errno = 0;
    char* end = nullptr;
    n = std::strtol(v->scalar.c_str(), &end, 10);
    if (v->scalar.empty() || end != v->scalar.c_str() + v->scalar.size() || errno == ERANGE)
      Fail(key, "must be an integer");
    if (n < min || n > max) {
      // A bound at the limit of the type (long or int) is no rule of the
      // config's, so a value below `min` is told only that.
      const bool open_above = max == std::numeric_limits<long>::max() ||
                              (max == std::numeric_limits<int>::max() && n < min);
      Fail(key, open_above
                    ? "must be >= " + std::to_string(min)
                    : "must be in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
    }
  }
  resolved_.node_->yaml[key] = n;
  return n;
}

bool ConfigMap::Bool(const std::string& key, bool default_value) {
  const ConfigValue* v = Scalar(key, "true or false");
  bool b = default_value;
  if (v != nullptr) {
    RequireTag(*v, KeyPath(key), {"!!bool"}, "true or false");
    const std::string& s = v->scalar;
    if (s == "true" || s == "yes" || s == "on")
      b = true;
    else if (s == "false" || s == "no" || s == "off")
      b = false;
    else
      Fail(key, "must be true or false");
  }
  resolved_.node_->yaml[key] = b;
  return b;
}

std::string ConfigMap::String(const std::string& key, const std::string& default_value) {
  const ConfigValue* v = Scalar(key, "a string");
  if (v != nullptr) RequireTag(*v, KeyPath(key), {"!!str"}, "a string");
  const std::string s = v != nullptr ? v->scalar : default_value;
  resolved_.node_->yaml[key] = s;
  return s;
}

std::string ConfigMap::Choice(const std::string& key, const std::string& default_value,
                              const std::vector<std::string>& choices) {
  const std::string s = String(key, default_value);
  if (std::find(choices.begin(), choices.end(), s) == choices.end()) {
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
    std::string rule = "must be one of: " + list;
    const std::string best = ClosestMatch(s, choices);
    if (!best.empty()) rule += " (did you mean '" + best + "'?)";
    Fail(key, rule);
  }
  return s;
}

std::vector<double> ConfigMap::Numbers(const std::string& key,
                                       const std::vector<double>& default_value, size_t length,
                                       const Range& range) {
  read_.insert(key);
  std::vector<double> out = default_value;
  if (Has(key)) {
    const ConfigValue* v = value_->Find(key);
    if (v->kind != ConfigValue::Kind::kSequence)
      Fail(key, length ? "must be a list of " + std::to_string(length) + " numbers"
                       : "must be a list of numbers");
    RequireTag(*v, KeyPath(key), {"!!seq"}, "a list of numbers");
    // An empty list stands for "not given" where the default is empty (an
    // optional list), so that a resolved config reads back.
    const bool optional_empty = v->sequence.empty() && default_value.empty();
    if (length != 0 && v->sequence.size() != length && !optional_empty)
      Fail(key, "must be a list of " + std::to_string(length) + " numbers (got " +
                    std::to_string(v->sequence.size()) + ")");
    out.clear();
    for (size_t i = 0; i < v->sequence.size(); ++i) {
      const ConfigValue& item = v->sequence[i];
      const std::string item_path = KeyPath(key) + "[" + std::to_string(i) + "]";
      if (item.kind != ConfigValue::Kind::kScalar)
        throw ConfigError(item.location.ToString() + ": " + item_path + ": must be a number");
      const double d = ParseNumber(item, item_path);
      if (!range.Contains(d))
        throw ConfigError(item.location.ToString() + ": " + item_path + " = " + item.scalar + ": " +
                          range.Describe());
      out.push_back(d);
    }
  }
  YAML::Node seq(YAML::NodeType::Sequence);
  seq.SetStyle(YAML::EmitterStyle::Flow);
  for (double d : out) seq.push_back(FormatDouble(d));
  resolved_.node_->yaml[key] = seq;
  return out;
}

std::vector<double> ConfigMap::NumberOrNumbers(const std::string& key,
                                               const std::vector<double>& default_value,
                                               size_t length, const Range& range) {
  if (Has(key) && value_->Find(key)->kind == ConfigValue::Kind::kScalar) {
    const double d = Number(key, 0.0, range);
    std::vector<double> out(length, d);
    YAML::Node seq(YAML::NodeType::Sequence);
    seq.SetStyle(YAML::EmitterStyle::Flow);
    for (double x : out) seq.push_back(FormatDouble(x));
    resolved_.node_->yaml[key] = seq;
    return out;
  }
  return Numbers(key, default_value, length, range);
}

ConfigMap ConfigMap::Map(const std::string& key) {
  read_.insert(key);
  const ConfigValue* v = value_ != nullptr ? value_->Find(key) : nullptr;
  if (v != nullptr) RequireTag(*v, KeyPath(key), {"!!map"}, "a map");
  const Location loc = v != nullptr ? v->location : location();
  YAML::Node child = resolved_.node_->yaml[key];
  if (!child.IsMap()) child = YAML::Node(YAML::NodeType::Map);
  resolved_.node_->yaml[key] = child;
  return ConfigMap(v, KeyPath(key),
                   ResolvedTree(std::make_shared<ResolvedTree::Node>(ResolvedTree::Node{child})),
                   loc);
}

std::vector<ConfigMap> ConfigMap::MapList(const std::string& key) {
  read_.insert(key);
  std::vector<ConfigMap> out;
  YAML::Node seq(YAML::NodeType::Sequence);
  resolved_.node_->yaml[key] = seq;
  if (!Has(key)) return out;
  const ConfigValue* v = value_->Find(key);
  if (v->kind != ConfigValue::Kind::kSequence) Fail(key, "must be a list of maps");
  RequireTag(*v, KeyPath(key), {"!!seq"}, "a list of maps");
  for (size_t i = 0; i < v->sequence.size(); ++i) {
    RequireTag(v->sequence[i], KeyPath(key) + "[" + std::to_string(i) + "]", {"!!map"}, "a map");
    YAML::Node item(YAML::NodeType::Map);
    seq.push_back(item);
    out.emplace_back(&v->sequence[i], KeyPath(key) + "[" + std::to_string(i) + "]",
                     ResolvedTree(std::make_shared<ResolvedTree::Node>(ResolvedTree::Node{seq[i]})),
                     v->location);
  }
  return out;
}

void ConfigMap::Ignore(const std::string& key) { read_.insert(key); }

void ConfigMap::Drop(const std::string& key) {
  read_.insert(key);
  resolved_.node_->yaml.remove(key);
}

const ConfigValue* ConfigMap::Raw(const std::string& key) {
  read_.insert(key);
  return value_ != nullptr ? value_->Find(key) : nullptr;
}

void ConfigMap::Finish() const {
  if (value_ == nullptr) return;
  for (const auto& [key, v] : value_->map) {
    if (read_.count(key)) continue;
    const std::string best =
        ClosestMatch(key, std::vector<std::string>(read_.begin(), read_.end()));
    std::string message = v.key_location.ToString() + ": unknown key '" + KeyPath(key) + "'";
    if (!best.empty()) message += " (did you mean '" + best + "'?)";
    std::string known_list;
    for (const std::string& k : read_) known_list += (known_list.empty() ? "" : ", ") + k;
    if (!known_list.empty()) message += "; known keys here: " + known_list;
    throw ConfigError(message);
  }
}

std::string EmitYaml(const ResolvedTree& tree) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << tree.node_->yaml;
  return std::string(out.c_str()) + "\n";
}

}  // namespace quadtune::config
