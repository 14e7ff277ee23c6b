#include "support/yaml_document.h"
#include "support/yaml_tree.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <utility>

namespace rollsim::support {

using namespace yaml_tree;  // the reader's own path and message helpers (support/yaml_tree.h)

namespace {

// A value in the tree with the key path that leads to it and the place errors about it point at.
struct Value {
  YAML::Node node;
  std::string path;
  YAML::Mark mark;
};

std::string format_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

// Whether key path `path` is `prefix` or lies inside it ("walls[1].radius" in "walls", not in "wall").
bool within(std::string_view path, std::string_view prefix) {
  return path.substr(0, prefix.size()) == prefix &&
         (path.size() == prefix.size() || path[prefix.size()] == '.' || path[prefix.size()] == '[');
}

// The override (if any) that set this path or a map or list above it.
const std::string* override_of(const DocumentState& doc, std::string_view path) {
  for (auto it = doc.overrides.rbegin(); it != doc.overrides.rend(); ++it)
    if (within(path, it->first)) return &it->second;
  return nullptr;
}

// The text of a YAML file the scene reads; `fail` (which throws, in the caller's words) if it cannot be read.
template <class Fail>
std::string read_text(const std::filesystem::path& file, const Fail& fail) {
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Parses YAML text; a syntax error is a SceneError at its line in `source_name`.
YAML::Node parse_yaml(const std::string& text, const std::string& source_name) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(source_name, e.mark.line + 1, e.mark.column + 1, "", "YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(source_name, 0, 0, "", std::string("cannot parse as YAML: ") + e.what());
  }
}

// The file a key path's value was read from: the materials file for the keys it gave, else the scene.
const std::string& file_of(const DocumentState& doc, std::string_view path) {
  for (const auto& [key, file] : doc.included)
    if (within(path, key)) return file;
  return doc.source_name;
}

[[noreturn]] void fail_at(const DocumentState& doc, const YAML::Mark& mark, const std::string& path, std::string reason) {
  if (const std::string* assignment = override_of(doc, path))
    reason += " (set by " + doc.override_origin + " " + *assignment + ")";
  const bool placed = has_place(mark);
  throw InputError(file_of(doc, path), placed ? mark.line + 1 : 0, placed ? mark.column + 1 : 0, path,
                   std::move(reason));
}

[[noreturn]] void fail_at(const DocumentState& doc, const Value& value, std::string reason) {
  fail_at(doc, value.mark, value.path, std::move(reason));
}

// Where to point at a key of the map at `section_path`. Nodes that came from a --set value carry
// marks into the --set text, not the file: inside an overridden map the map's own place is used.
YAML::Mark key_mark(const DocumentState& doc, std::string_view section_path, const YAML::Node& key,
                    const YAML::Mark& section_mark) {
  if (override_of(doc, section_path) != nullptr || !has_place(key.Mark())) return section_mark;
  return key.Mark();
}

// What a value is, for "got ..." in messages.
std::string kind_of(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsMap()) return "a map";
  if (node.IsSequence()) return "a list of " + std::to_string(node.size());
  const std::string& text = node.Scalar();
  if (text.size() > 60) return "'" + text.substr(0, 57) + "...'";  // hostile input makes long messages
  return "'" + text + "'";
}

// The place of an element of a list or map: an element of an overridden value has no place of
// its own in the file (its mark is in the --set text), so it takes its parent's.
Value child(const DocumentState& doc, const Value& parent, const YAML::Node& node, std::string path) {
  const YAML::Mark mark = override_of(doc, path) != nullptr || !has_place(node.Mark()) ? parent.mark : node.Mark();
  return {node, std::move(path), mark};
}

template <class Range_>
std::string listed(const Range_& names) {
  std::string out;
  for (const auto& name : names) {
    if (!out.empty()) out += ", ";
    out.append("'").append(name).append("'");
  }
  return out;
}

// Registers a map as a section: checks its keys (scalars, no duplicates) the first time.
void open_section(DocumentState& doc, const std::string& path, const YAML::Node& node, const YAML::Mark& mark) {
  if (doc.sections.count(path) > 0) return;
  std::map<std::string, int> first_line;
  for (auto it = node.begin(); it != node.end(); ++it) {
    // a copy (a cheap handle): yaml-cpp's it-> returns a temporary, so a reference to its key dangles
    // (AddressSanitizer: stack-use-after-scope, found by tests/fuzz/scene_parser_fuzz)
    const YAML::Node key = it->first;
    const YAML::Mark place = key_mark(doc, path, key, mark);
    if (!key.IsScalar()) fail_at(doc, place, path, "keys must be plain names, got " + kind_of(key));
    const auto [previous, inserted] = first_line.emplace(key.Scalar(), place.line + 1);
    if (!inserted)
      fail_at(doc, place, join_path(path, key.Scalar()),
              "duplicate key (first on line " + std::to_string(previous->second) + ")");
  }
  doc.sections[path] = {node, mark, {}};
}

// The value of `key` in the section at `path`, recording that it was asked for.
std::optional<Value> lookup(DocumentState& doc, const std::string& section_path, const YAML::Node& map,
                            std::string_view key) {
  doc.sections[section_path].asked.emplace(key);
  const auto entry = find_entry(map, key);
  if (!entry) return std::nullopt;
  Value value{entry->value, join_path(section_path, key), entry->value.Mark()};
  // A value set by --set has no place in the file: point at its key, or at the map for a new key.
  if (override_of(doc, value.path) != nullptr || !has_place(value.mark))
    value.mark = key_mark(doc, section_path, entry->key, doc.sections[section_path].mark);
  return value;
}

std::optional<double> parse_double(std::string_view text) {
  if (!text.empty() && text[0] == '+') text.remove_prefix(1);
  double value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

std::optional<std::int64_t> parse_integer(std::string_view text) {
  if (!text.empty() && text[0] == '+') text.remove_prefix(1);
  std::int64_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

void check_range(const DocumentState& doc, const Value& value, double number, const Range& range) {
  if (!range.contains(number)) fail_at(doc, value, "must be " + range.describe() + ", got " + value.node.Scalar());
}

// One converter per value type.
template <class T>
struct Converter;

template <>
struct Converter<double> {
  static double get(const DocumentState& doc, const Value& v, const Range& range) {
    if (!v.node.IsScalar()) fail_at(doc, v, "must be a number, got " + kind_of(v.node));
    const auto number = parse_double(v.node.Scalar());
    if (!number) fail_at(doc, v, "must be a number, got " + kind_of(v.node));
    if (!std::isfinite(*number)) fail_at(doc, v, "must be a finite number, got " + kind_of(v.node));
    check_range(doc, v, *number, range);
    return *number;
  }
};

template <>
struct Converter<std::int64_t> {
  static std::int64_t get(const DocumentState& doc, const Value& v, const Range& range) {
    if (!v.node.IsScalar()) fail_at(doc, v, "must be an integer, got " + kind_of(v.node));
    const auto number = parse_integer(v.node.Scalar());
    if (!number) fail_at(doc, v, "must be an integer, got " + kind_of(v.node));
    check_range(doc, v, static_cast<double>(*number), range);
    return *number;
  }
};

template <>
struct Converter<int> {
  static int get(const DocumentState& doc, const Value& v, const Range& range) {
    const std::int64_t number = Converter<std::int64_t>::get(doc, v, range);
    if (number < INT_MIN || number > INT_MAX) fail_at(doc, v, "integer out of range, got " + v.node.Scalar());
    return static_cast<int>(number);
  }
};

template <>
struct Converter<bool> {
  static bool get(const DocumentState& doc, const Value& v, const Range&) {
    bool flag = false;
    if (!v.node.IsScalar() || !YAML::convert<bool>::decode(v.node, flag))
      fail_at(doc, v, "must be true or false, got " + kind_of(v.node));
    return flag;
  }
};

template <>
struct Converter<std::string> {
  static std::string get(const DocumentState& doc, const Value& v, const Range&) {
    if (!v.node.IsScalar()) fail_at(doc, v, "must be a text value, got " + kind_of(v.node));
    return v.node.Scalar();
  }
};

template <>
struct Converter<Eigen::Vector3d> {
  static Eigen::Vector3d get(const DocumentState& doc, const Value& v, const Range& range) {
    if (!v.node.IsSequence() || v.node.size() != 3)
      fail_at(doc, v, "must be a list of 3 numbers [x, y, z], got " + kind_of(v.node));
    Eigen::Vector3d out;
    for (std::size_t i = 0; i < 3; ++i)
      out[static_cast<Eigen::Index>(i)] = Converter<double>::get(doc, child(doc, v, v.node[i], index_path(v.path, i)), range);
    return out;
  }
};

template <class T>
struct Converter<std::vector<T>> {
  static std::vector<T> get(const DocumentState& doc, const Value& v, const Range& range) {
    if (!v.node.IsSequence()) fail_at(doc, v, "must be a list, got " + kind_of(v.node));
    std::vector<T> out;
    out.reserve(v.node.size());
    for (std::size_t i = 0; i < v.node.size(); ++i)
      out.push_back(Converter<T>::get(doc, child(doc, v, v.node[i], index_path(v.path, i)), range));
    return out;
  }
};

}  // namespace

// ---------------------------------------------------------------------------------------------

bool Range::contains(double value) const {
  const bool above = low_inclusive_ ? value >= low_ : value > low_;
  const bool below = high_inclusive_ ? value <= high_ : value < high_;
  return above && below;
}

bool Range::is_any() const { return std::isinf(low_) && std::isinf(high_); }

std::string Range::describe() const {
  const bool has_low = !std::isinf(low_), has_high = !std::isinf(high_);
  if (has_low && has_high)
    return std::string("in ") + (low_inclusive_ ? "[" : "(") + format_number(low_) + ", " + format_number(high_) +
           (high_inclusive_ ? "]" : ")");
  if (has_low) return std::string(low_inclusive_ ? ">= " : "> ") + format_number(low_);
  if (has_high) return std::string(high_inclusive_ ? "<= " : "< ") + format_number(high_);
  return "any number";
}

// ---------------------------------------------------------------------------------------------

YamlSection::YamlSection(std::shared_ptr<DocumentState> document, std::string path, std::shared_ptr<YAML::Node> node)
    : document_(std::move(document)), path_(std::move(path)), node_(std::move(node)) {}

std::string YamlSection::key_path(std::string_view key) const { return join_path(path_, key); }

namespace {
// "required key missing", with the keys of this map nobody has asked for yet (the usual reason is a misspelt key,
// and a parser that reads before it lists its keys meets the missing one first)
std::string missing_key_reason(const DocumentState& doc, const std::string& section_path) {
  std::string strays;
  const auto record = doc.sections.find(section_path);
  if (record != doc.sections.end())
    for (auto it = record->second.node.begin(); it != record->second.node.end(); ++it)
      if (it->first.IsScalar() && record->second.asked.count(it->first.Scalar()) == 0)
        strays += (strays.empty() ? "'" : ", '") + it->first.Scalar() + "'";
  return strays.empty() ? "required key missing" : "required key missing (this map also has " + strays + ": misspelt?)";
}
}  // namespace

template <class T>
T YamlSection::required(std::string_view key, const Range& range) const {
  const auto value = lookup(*document_, path_, *node_, key);
  if (!value) fail(key, missing_key_reason(*document_, path_));
  return Converter<T>::get(*document_, *value, range);
}

template <class T>
T YamlSection::optional(std::string_view key, const T& fallback, const Range& range) const {
  const auto value = lookup(*document_, path_, *node_, key);
  if (!value) return fallback;
  return Converter<T>::get(*document_, *value, range);
}

#define ROLLSIM_YAML_VALUE_TYPE(T)                                               \
  template T YamlSection::required<T>(std::string_view, const Range&) const; \
  template T YamlSection::optional<T>(std::string_view, const T&, const Range&) const;
ROLLSIM_YAML_VALUE_TYPE(double)
ROLLSIM_YAML_VALUE_TYPE(int)
ROLLSIM_YAML_VALUE_TYPE(std::int64_t)
ROLLSIM_YAML_VALUE_TYPE(bool)
ROLLSIM_YAML_VALUE_TYPE(std::string)
ROLLSIM_YAML_VALUE_TYPE(Eigen::Vector3d)
ROLLSIM_YAML_VALUE_TYPE(std::vector<double>)
ROLLSIM_YAML_VALUE_TYPE(std::vector<int>)
ROLLSIM_YAML_VALUE_TYPE(std::vector<std::string>)
ROLLSIM_YAML_VALUE_TYPE(std::vector<std::vector<double>>)
#undef ROLLSIM_YAML_VALUE_TYPE

bool YamlSection::has(std::string_view key) const { return lookup(*document_, path_, *node_, key).has_value(); }

std::string_view YamlSection::spelling(std::string_view key, std::string_view former_key) const {
  const bool now = has(key), before = has(former_key);
  if (now && before)
    fail(former_key, "the former name of '" + std::string(key) + "': give one of the two, not both");
  return before ? former_key : key;
}

std::size_t YamlSection::required_choice(std::string_view key, std::span<const std::string_view> allowed) const {
  const auto value = lookup(*document_, path_, *node_, key);
  if (!value) fail(key, "required key missing (one of " + listed(allowed) + ")");
  const std::string name = Converter<std::string>::get(*document_, *value, Range::any());
  const auto it = std::find(allowed.begin(), allowed.end(), name);
  if (it != allowed.end()) return static_cast<std::size_t>(it - allowed.begin());
  std::string reason = "must be one of " + listed(allowed) + ", got '" + name + "'";
  if (const auto suggestion = nearest(name, allowed)) reason += "; did you mean '" + *suggestion + "'?";
  fail_at(*document_, *value, reason);
}

std::size_t YamlSection::optional_choice(std::string_view key, std::span<const std::string_view> allowed,
                                         std::size_t fallback_index) const {
  if (!has(key)) return fallback_index;
  return required_choice(key, allowed);
}

YamlSection YamlSection::section(std::string_view key) const {
  const auto value = lookup(*document_, path_, *node_, key);
  if (!value) fail(key, "required section missing");
  if (!value->node.IsMap()) fail_at(*document_, *value, "must be a map of keys, got " + kind_of(value->node));
  open_section(*document_, value->path, value->node, value->mark);
  return YamlSection(document_, value->path, std::make_shared<YAML::Node>(value->node));
}

std::optional<YamlSection> YamlSection::optional_section(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return section(key);
}

std::vector<YamlSection> YamlSection::section_list(std::string_view key) const {
  const auto value = lookup(*document_, path_, *node_, key);
  if (!value) fail(key, "required list missing");
  if (!value->node.IsSequence()) fail_at(*document_, *value, "must be a list of maps, got " + kind_of(value->node));
  std::vector<YamlSection> out;
  for (std::size_t i = 0; i < value->node.size(); ++i) {
    const Value item = child(*document_, *value, value->node[i], index_path(value->path, i));
    if (!item.node.IsMap()) fail_at(*document_, item, "must be a map of keys, got " + kind_of(item.node));
    open_section(*document_, item.path, item.node, item.mark);
    out.push_back(YamlSection(document_, item.path, std::make_shared<YAML::Node>(item.node)));
  }
  return out;
}

std::vector<YamlSection> YamlSection::optional_section_list(std::string_view key) const {
  if (!has(key)) return {};
  return section_list(key);
}

std::vector<std::pair<std::string, YamlSection>> YamlSection::named_sections(std::string_view key) const {
  const YamlSection container = section(key);
  std::vector<std::pair<std::string, YamlSection>> out;
  for (const std::string& name : container.keys()) out.emplace_back(name, container.section(name));
  return out;
}

std::filesystem::path YamlSection::required_file(std::string_view key) const {
  const auto value = lookup(*document_, path_, *node_, key);
  if (!value) fail(key, "required key missing (a file name)");
  const std::filesystem::path named = Converter<std::string>::get(*document_, *value, Range::any());
  const std::filesystem::path resolved = named.is_absolute() ? named : document_->directory / named;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(resolved, ec))
    fail_at(*document_, *value, "file not found: '" + named.string() + "' (looked for " + resolved.string() + ")");
  return std::filesystem::weakly_canonical(resolved, ec);
}

std::filesystem::path YamlSection::optional_folder(std::string_view key) const {
  const auto value = lookup(*document_, path_, *node_, key);
  if (!value) return {};
  const std::filesystem::path named = Converter<std::string>::get(*document_, *value, Range::any());
  if (named.empty()) fail_at(*document_, *value, "a folder name must not be empty");
  const std::filesystem::path resolved = named.is_absolute() ? named : document_->directory / named;
  std::error_code ec;
  if (std::filesystem::exists(resolved, ec) && !std::filesystem::is_directory(resolved, ec))
    fail_at(*document_, *value, "not a folder: '" + named.string() + "' (" + resolved.string() + " is a file)");
  return std::filesystem::weakly_canonical(resolved, ec);
}

std::vector<std::string> YamlSection::keys() const {
  std::vector<std::string> out;
  for (auto it = node_->begin(); it != node_->end(); ++it) out.push_back(it->first.Scalar());
  return out;
}

void expect_keys(const YamlSection& section, std::span<const std::string_view> keys) {
  for (const std::string_view key : keys) section.has(key);
  section.reject_unknown_keys();
}

std::string YamlSection::value_text(std::string_view key) const {
  const auto value = lookup(*document_, path_, *node_, key);
  if (!value) fail(key, missing_key_reason(*document_, path_));
  YAML::Emitter out;
  out.SetMapFormat(YAML::Flow);
  out.SetSeqFormat(YAML::Flow);
  out << value->node;
  return out.c_str();
}

namespace {

struct UnknownKey {
  const DocumentState::SectionRecord* record;
  std::string section_path;
  YAML::Node key;
};

std::optional<UnknownKey> first_unknown_key(const DocumentState& doc, const std::string& path) {
  const auto& record = doc.sections.at(path);
  for (auto it = record.node.begin(); it != record.node.end(); ++it)
    if (record.asked.count(it->first.Scalar()) == 0) return UnknownKey{&record, path, it->first};
  return std::nullopt;
}

[[noreturn]] void fail_unknown(const DocumentState& doc, const UnknownKey& unknown) {
  const std::string name = unknown.key.Scalar();
  std::string reason = "unknown key";
  if (const auto suggestion = nearest(name, unknown.record->asked))
    reason += "; did you mean '" + *suggestion + "'?";
  else if (unknown.record->asked.empty())
    reason += " (no keys are read here)";
  else
    reason += " (known keys here: " + listed(unknown.record->asked) + ")";
  fail_at(doc, key_mark(doc, unknown.section_path, unknown.key, unknown.record->mark),
          join_path(unknown.section_path, name), reason);
}

}  // namespace

void YamlSection::reject_unknown_keys() const {
  if (const auto unknown = first_unknown_key(*document_, path_)) fail_unknown(*document_, *unknown);
}

void YamlSection::fail(std::string_view key, const std::string& reason) const {
  const auto entry = find_entry(*node_, key);
  const auto& record = document_->sections[path_];
  const std::string path = key_path(key);
  YAML::Mark mark = record.mark;  // an absent key: point at its map
  if (entry) {
    if (override_of(*document_, path) == nullptr && has_place(entry->value.Mark()))
      mark = entry->value.Mark();
    else
      mark = key_mark(*document_, path_, entry->key, record.mark);
  }
  fail_at(*document_, mark, path, reason);
}

// ---------------------------------------------------------------------------------------------

YamlDocument YamlDocument::from_file(const std::filesystem::path& file, std::string_view kind) {
  std::string text = read_text(file, [&](const std::string& why) {
    throw InputError(file.string(), 0, 0, "", "cannot read the " + std::string(kind) + " file: " + why);
  });
  std::filesystem::path directory = file.parent_path();
  if (directory.empty()) directory = ".";
  return from_string(std::move(text), file.string(), std::filesystem::absolute(directory), kind);
}

namespace {

// `materials_file: FILE` (relative to the scene's folder): the file's `materials` and `interactions` become the
// scene's, as if written there, before any --set override is applied, so that overrides and calibration factors
// (`interactions.0.friction_static`) address them as usual. Errors about those keys name the materials file and
// its line. A key given both in the scene and in the file is refused: a value has one place. The key itself is
// taken out of the tree, so the scene as run (dump()) stands alone.
void include_materials_file(DocumentState& doc) {
  const YAML::Node name_node = std::as_const(doc.root)["materials_file"];
  if (!name_node) return;
  const YAML::Mark name_mark = name_node.Mark();
  const auto fail_here = [&](const std::string& reason) {
    throw InputError(doc.source_name, name_mark.line + 1, name_mark.column + 1, "materials_file", reason);
  };
  if (!name_node.IsScalar() || name_node.Scalar().empty())
    fail_here("must name a YAML file (relative to the scene's folder), got " + kind_of(name_node));
  const std::filesystem::path file = (doc.directory / name_node.Scalar()).lexically_normal();
  // named in messages as the scene's own name is, beside it when the scene's files resolve beside it
  const std::filesystem::path scene_dir = std::filesystem::path(doc.source_name).parent_path();
  const bool beside = scene_dir.has_relative_path() && std::filesystem::absolute(scene_dir).lexically_normal() ==
                                                           std::filesystem::absolute(doc.directory).lexically_normal();
  const std::string shown_name = (beside ? (scene_dir / name_node.Scalar()).lexically_normal() : file).string();
  const YAML::Node included = parse_yaml(read_text(file, [&](const std::string& why) {
    fail_here("cannot read the materials file '" + shown_name + "': " + why);
  }), shown_name);
  if (!included.IsDefined() || !included.IsMap())
    throw InputError(shown_name, 1, 1, "", "a materials file is a map with 'materials' and 'interactions', got " +
                                               kind_of(included));
  static const std::set<std::string, std::less<>> allowed = {"name", "description", "materials", "interactions"};
  for (auto it = included.begin(); it != included.end(); ++it) {
    const YAML::Node key = it->first;
    const std::string word = key.IsScalar() ? key.Scalar() : std::string();
    if (allowed.count(word) == 0) {
      std::string reason = "unknown key in a materials file";
      if (const auto near = nearest(word, allowed)) reason += "; did you mean '" + *near + "'?";
      reason += " (it may hold 'materials', 'interactions', 'name' and 'description')";
      throw InputError(shown_name, key.Mark().line + 1, key.Mark().column + 1, word, reason);
    }
  }
  for (const char* key : {"materials", "interactions"}) {
    const YAML::Node from_file = std::as_const(included)[key];
    if (!from_file) continue;
    if (const auto in_scene = find_entry(doc.root, key)) {  // the keys' own places, not their values'
      const YAML::Mark m = in_scene->key.Mark();
      throw InputError(doc.source_name, m.line + 1, m.column + 1, key,
                       fmt::format("is also given by the materials file '{}' (line {}); give it in one place",
                                   shown_name, find_entry(included, key)->key.Mark().line + 1));
    }
    doc.root[key] = from_file;
    doc.included.emplace_back(key, shown_name);
  }
  doc.materials_file = shown_name;
  doc.root.remove("materials_file");
}

}  // namespace

YamlDocument YamlDocument::from_string(std::string text, std::string source_name, std::filesystem::path directory,
                                       std::string_view kind) {
  auto state = std::make_shared<DocumentState>();
  state->source_name = std::move(source_name);
  state->directory = std::move(directory);
  state->text = std::move(text);
  state->root = parse_yaml(state->text, state->source_name);
  if (!state->root.IsDefined() || state->root.IsNull())
    throw InputError(state->source_name, 1, 1, "", "the " + std::string(kind) + " is empty: expected a map of keys");
  if (!state->root.IsMap())
    throw InputError(state->source_name, state->root.Mark().line + 1, state->root.Mark().column + 1, "",
                     "the top level must be a map of keys, got " + kind_of(state->root));
  // A scene written away from its files (the discrepancy loop's extended model) names the folder they are
  // resolved against, relative to its own; read_scene asks for the key so that it is not unknown.
  if (const YAML::Node base = std::as_const(state->root)["files_relative_to"]; base && base.IsScalar())
    state->directory = (state->directory / base.as<std::string>()).lexically_normal();
  include_materials_file(*state);
  return YamlDocument(std::move(state));
}

YamlSection YamlDocument::root() const {
  YAML::Mark mark = state_->root.Mark();
  if (!has_place(mark)) mark = YAML::Mark();  // line 1, column 1
  open_section(*state_, "", state_->root, mark);
  return YamlSection(state_, "", std::make_shared<YAML::Node>(state_->root));
}

void YamlDocument::reject_unknown_keys() const {
  std::optional<UnknownKey> earliest;
  const auto line_of = [&](const UnknownKey& u) {
    const YAML::Mark mark = key_mark(*state_, u.section_path, u.key, YAML::Mark::null_mark());
    return has_place(mark) ? mark.line : INT_MAX;  // keys added by --set last
  };
  for (const auto& [path, record] : state_->sections) {
    const auto unknown = first_unknown_key(*state_, path);
    if (unknown && (!earliest || line_of(*unknown) < line_of(*earliest))) earliest = unknown;
  }
  if (earliest) fail_unknown(*state_, *earliest);
}

const std::string& YamlDocument::source_name() const { return state_->source_name; }

const std::string& YamlDocument::materials_file() const { return state_->materials_file; }

bool YamlSection::from_materials_file() const { return file_of(*document_, path_) != document_->source_name; }

const std::string& YamlDocument::text() const { return state_->text; }

std::string YamlDocument::dump() const { return YAML::Dump(state_->root) + "\n"; }

}  // namespace rollsim::support
