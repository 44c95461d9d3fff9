// YAML text to ConfigValue: yaml-cpp's tree converted into plain values that
// remember where they were written, with the core tags honoured (or refused),
// anchors and aliases bounded, and one document per text.
#include "quadtune/config/internal/config_yaml.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "quadtune/config/internal/config_bytes.h"

namespace quadtune::config {

using detail::FirstInvalidUtf8;
using detail::RequireUtf8Text;
using detail::TagMeaning;

namespace {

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

// The text of a tag as a config writes it: "!!str" for the core schema's
// "tag:yaml.org,2002:str", a local "!mine" as it is.
std::string ShortTag(const std::string& tag) {
  const std::string core = "tag:yaml.org,2002:";
  return tag.rfind(core, 0) == 0 ? "!!" + tag.substr(core.size()) : tag;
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

}  // namespace

namespace detail {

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

ConfigValue ParseYaml(const std::string& text, const std::string& name, const std::string& path) {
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

}  // namespace detail
}  // namespace quadtune::config
