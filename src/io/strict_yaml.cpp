#include "strict_yaml.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>

#include "cdpr/io/safe_text.hpp"

namespace cdpr::io::internal {
namespace {

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "null";
    case YAML::NodeType::Sequence:
      return "a sequence";
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Scalar:
      return "'" + excerpt(node.Scalar()) + "'";
    default:
      return "nothing";
  }
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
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

}  // namespace

std::string suggest(std::string_view key, std::span<const std::string_view> allowed) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, key.size() / 3) + 1;
  for (const auto candidate : allowed) {
    const std::size_t distance = edit_distance(key, candidate);
    if (distance < best_distance) {
      best_distance = distance;
      best = std::string(candidate);
    }
  }
  return best;
}

void ReadContext::error(const YAML::Mark& mark, std::string path, std::string message) {
  // yaml-cpp marks are 0-based; a null mark (-1) means "no position known".
  const int line = mark.line >= 0 ? mark.line + 1 : 1;
  const int column = mark.column >= 0 ? mark.column + 1 : 1;
  diagnostics_.push_back(
      {file_, line, column, path.empty() ? "(root)" : std::move(path), std::move(message)});
}

void ReadContext::error_at_path(const std::string& path, std::string message) {
  std::string probe = path;
  while (true) {
    const auto it = marks_.find(probe);
    if (it != marks_.end()) {
      error(it->second, path, std::move(message));
      return;
    }
    const auto cut = probe.find_last_of(".[");
    if (cut == std::string::npos || probe.empty()) break;
    probe.resize(cut);
  }
  error(YAML::Mark(), path, std::move(message));
}

double positive(ReadContext& context, const MapReader& map, std::string_view key, bool required,
                double fallback, bool allow_zero) {
  const auto v = map.number(key, required);
  if (!v) return fallback;
  if (allow_zero ? *v < 0.0 : !(*v > 0.0)) {
    context.error(map.get(key, false), map.child_path(key),
                  fmt::format("must be {} 0, got {}", allow_zero ? ">=" : ">", *v));
    return fallback;
  }
  return *v;
}

void ReadContext::throw_if_errors() {
  if (diagnostics_.empty()) return;
  std::stable_sort(diagnostics_.begin(), diagnostics_.end(), [](const auto& a, const auto& b) {
    return a.line != b.line ? a.line < b.line : a.column < b.column;
  });
  throw FileError(std::move(diagnostics_));
}

MapReader::MapReader(ReadContext& context, const YAML::Node& node, std::string path,
                     std::span<const std::string_view> allowed)
    : context_(context), node_(node), path_(std::move(path)) {
  if (!node.IsDefined()) return;  // absent: a required key was reported missing by get()
  if (!node.IsMap()) {
    context_.error(node, path_, "expected a mapping, got " + describe(node));
    return;
  }
  valid_ = true;
  context_.remember(path_, node.Mark());
  std::set<std::string> seen;
  for (const auto& item : node) {
    if (!item.first.IsScalar()) {
      context_.error(item.first, path_, "keys must be plain names");
      continue;
    }
    const std::string key = item.first.Scalar();
    const std::string key_path = child_path(key);
    // scalars are located at their value, collections at their key
    context_.remember(key_path, item.second.IsScalar() ? item.second.Mark() : item.first.Mark());
    if (!seen.insert(key).second) {
      context_.error(item.first, key_path, "duplicate key");
      continue;
    }
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      const std::string hint = suggest(key, allowed);
      std::string list;
      for (const auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      context_.error(item.first, key_path,
                     "unknown key" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                         "; allowed: " + list);
    }
  }
}

std::string MapReader::child_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

bool MapReader::has(std::string_view key) const {
  return valid_ && node_[std::string(key)].IsDefined();
}

YAML::Node MapReader::get(std::string_view key, bool required) const {
  if (!valid_) return YAML::Node(YAML::NodeType::Undefined);
  const YAML::Node value = node_[std::string(key)];
  if (!value.IsDefined() && required) {
    context_.error(node_, child_path(key), "missing required key");
  }
  return value;
}

std::optional<double> MapReader::number(std::string_view key, bool required) const {
  const YAML::Node value = get(key, required);
  if (!value.IsDefined()) return std::nullopt;
  return read_number(context_, value, child_path(key));
}

std::optional<std::string> MapReader::string(std::string_view key, bool required) const {
  const YAML::Node value = get(key, required);
  if (!value.IsDefined()) return std::nullopt;
  return read_string(context_, value, child_path(key));
}

std::optional<int> MapReader::integer(std::string_view key, bool required) const {
  const YAML::Node value = get(key, required);
  if (!value.IsDefined()) return std::nullopt;
  return read_integer(context_, value, child_path(key));
}

std::optional<Vec3> MapReader::vec3(std::string_view key, bool required) const {
  const YAML::Node value = get(key, required);
  if (!value.IsDefined()) return std::nullopt;
  return read_vec3(context_, value, child_path(key));
}

// A quoted scalar carries the non-specific tag "!": it is a string even if it looks numeric.
bool quoted(const YAML::Node& node) { return node.IsScalar() && node.Tag() == "!"; }

bool check_named_map(ReadContext& context, const YAML::Node& node, const std::string& path) {
  std::set<std::string> seen;
  bool ok = true;
  for (const auto& item : node) {
    if (!item.first.IsScalar() || item.first.Scalar().empty() ||
        has_control_characters(item.first.Scalar())) {
      context.error(item.first, path,
                    "names must be non-empty plain strings without control characters");
      ok = false;
      continue;
    }
    const std::string key = item.first.Scalar();
    if (!seen.insert(key).second) {
      context.error(item.first, path + "." + key, "duplicate name");
      ok = false;
    }
  }
  return ok;
}

std::optional<double> read_number(ReadContext& context, const YAML::Node& node,
                                  const std::string& path) {
  double x = 0.0;
  if (quoted(node)) {
    context.error(node, path,
                  "expected a number, got the string \"" + excerpt(node.Scalar()) + "\"");
    return std::nullopt;
  }
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, x)) {
    context.error(node, path, "expected a number, got " + describe(node));
    return std::nullopt;
  }
  if (!std::isfinite(x)) {
    context.error(node, path, "must be a finite number, got " + describe(node));
    return std::nullopt;
  }
  return x;
}

std::optional<std::string> read_string(ReadContext& context, const YAML::Node& node,
                                       const std::string& path) {
  if (!node.IsScalar()) {
    context.error(node, path, "expected a string, got " + describe(node));
    return std::nullopt;
  }
  // names and texts are echoed in messages, CSV headers and reports: no terminal controls
  if (has_control_characters(node.Scalar())) {
    context.error(node, path,
                  "must not hold control characters or bytes that are not UTF-8, got \"" +
                      excerpt(node.Scalar()) + "\"");
    return std::nullopt;
  }
  return node.Scalar();
}

std::optional<int> read_integer(ReadContext& context, const YAML::Node& node,
                                const std::string& path) {
  int x = 0;
  if (quoted(node)) {
    context.error(node, path,
                  "expected an integer, got the string \"" + excerpt(node.Scalar()) + "\"");
    return std::nullopt;
  }
  if (!node.IsScalar() || !YAML::convert<int>::decode(node, x)) {
    context.error(node, path, "expected an integer, got " + describe(node));
    return std::nullopt;
  }
  return x;
}

std::optional<Vec3> read_vec3(ReadContext& context, const YAML::Node& node,
                              const std::string& path) {
  if (!node.IsSequence() || node.size() != 3) {
    context.error(node, path, "expected a sequence of 3 numbers [x, y, z], got " + describe(node));
    return std::nullopt;
  }
  Vec3 v;
  bool ok = true;
  for (std::size_t i = 0; i < 3; ++i) {
    const auto x = read_number(context, node[i], path + "[" + std::to_string(i) + "]");
    if (x) {
      v(static_cast<Eigen::Index>(i)) = *x;
    } else {
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  return v;
}

std::optional<bool> read_bool(ReadContext& context, const YAML::Node& node,
                              const std::string& path) {
  if (node.IsScalar() && !quoted(node)) {
    if (node.Scalar() == "true") return true;
    if (node.Scalar() == "false") return false;
  }
  context.error(node, path, "expected true or false, got " + describe(node));
  return std::nullopt;
}

void check_schema_version(ReadContext& context, const MapReader& root, int expected) {
  if (const auto version = root.integer("schema_version", true); version && *version != expected) {
    context.error(
        root.get("schema_version", true), "schema_version",
        fmt::format("unsupported schema_version {} (this cdprsim reads {})", *version, expected));
  }
}

namespace {

// Records where each document of a stream starts (its first token, and its first node, which is
// where an extra document is reported), building no nodes.
class DocumentStarts : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;
  std::vector<YAML::Mark> first_nodes;
  void OnDocumentStart(const YAML::Mark& mark) override {
    starts.push_back(mark);
    first_nodes.push_back(mark);
    fresh_ = true;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string&) override {
    node(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnMapEnd() override {}

 private:
  void node(const YAML::Mark& mark) {
    if (fresh_) first_nodes.back() = mark;
    fresh_ = false;
  }
  bool fresh_{false};
};

struct KindSignature {
  FileKind kind;
  const char* name;                    // "a scenario file"
  const char* command;                 // which command takes it
  std::vector<std::string_view> keys;  // top-level keys no other kind has
};

const KindSignature kKinds[] = {
    {FileKind::kModel,
     "a model file",
     "`cdprsim validate`, `show`, `ik` and `fk` take it, as does a scenario's `model` key",
     {"frame", "carrier", "segments", "runs", "winches", "reference_position",
      "reference_orientation", "seed_adaptation", "min_tension", "max_tension", "pretension",
      "gravity"}},
    {FileKind::kScenario,
     "a scenario file",
     "`cdprsim simulate` runs it",
     {"model", "actuators", "disturbance", "initial_state", "initial_position",
      "compare_constant_drums"}},
    {FileKind::kCwuScenario,
     "a CWU (winch) scenario file",
     "`cdprsim cwu` runs it",
     {"winch", "load", "actuator", "form"}},
    {FileKind::kCatalogue,
     "a motor and gearbox catalogue",
     "`cdprsim catalogue FILE` checks it",
     {"motors", "gearboxes", "gearheads", "catalogue"}},
    {FileKind::kChooseTask,
     "a choose task file",
     "`cdprsim choose` takes it",
     {"task", "payload_mass", "drums", "candidates", "duty", "supply_voltage", "min_fraction"}},
};

// The distinctive keys of a kind that the document holds, in file order.
std::vector<std::string> keys_of(const YAML::Node& document, const KindSignature& kind) {
  std::vector<std::string> found;
  for (const auto& item : document) {
    if (!item.first.IsScalar()) continue;
    const std::string& key = item.first.Scalar();
    if (std::find(kind.keys.begin(), kind.keys.end(), key) != kind.keys.end()) {
      found.push_back(key);
    }
  }
  return found;
}

}  // namespace

bool check_file_kind(ReadContext& context, const YAML::Node& document, FileKind expected) {
  if (!document.IsMap()) return true;  // MapReader reports it
  const KindSignature* want = nullptr;
  const KindSignature* best = nullptr;
  std::vector<std::string> best_keys;
  for (const auto& kind : kKinds) {
    if (kind.kind == expected) {
      want = &kind;
      continue;
    }
    auto found = keys_of(document, kind);
    if (found.size() > best_keys.size()) best = &kind, best_keys = std::move(found);
  }
  if (best == nullptr || !keys_of(document, *want).empty()) return true;
  std::string list;
  for (const auto& key : best_keys) list += (list.empty() ? "" : ", ") + key;
  context.error(document, "",
                fmt::format("not {}: it looks like {} (top-level key{} {}); {}", want->name,
                            best->name, best_keys.size() > 1 ? "s" : "", list, best->command));
  return false;
}

std::optional<FileKind> detect_file_kind(const YAML::Node& document, std::string* name) {
  if (!document.IsMap()) return std::nullopt;
  const KindSignature* best = nullptr;
  std::size_t most = 0;
  for (const auto& kind : kKinds) {
    const std::size_t found = keys_of(document, kind).size();
    if (found > most) best = &kind, most = found;
  }
  if (best == nullptr) return std::nullopt;
  if (name != nullptr) *name = best->name;
  return best->kind;
}

std::optional<YAML::Node> parse_document(ReadContext& context, std::string_view text) {
  if (text.size() > kMaxFileSize) {
    context.error(YAML::Mark(), "",
                  fmt::format("file is too large ({} bytes, limit {})", text.size(), kMaxFileSize));
    return std::nullopt;
  }
  // a binary file (or one not in UTF-8) is one message, not its bytes quoted back
  if (const std::size_t at = find_binary(text); at != std::string_view::npos) {
    YAML::Mark mark;
    mark.pos = static_cast<int>(at);
    mark.line = static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
    const std::size_t newline = at == 0 ? std::string_view::npos : text.rfind('\n', at - 1);
    mark.column = static_cast<int>(at - (newline == std::string_view::npos ? 0 : newline + 1));
    context.error(mark, "",
                  fmt::format("not a YAML text file: byte {} ('{}') is {}; model, scenario and "
                              "catalogue files are UTF-8 text",
                              at, excerpt(text.substr(at, 1)),
                              text[at] == '\0' ? "a NUL (binary data)" : "not UTF-8"));
    return std::nullopt;
  }
  try {
    const std::string owned(text);
    // The built-in texts are this project's own single documents (every one is loaded by the
    // tests): one parse instead of two, a third of a paper-case process's YAML cost. A
    // document marker in one still takes the checked path.
    const bool builtin = context.file().rfind("builtin:", 0) == 0 &&
                         text.find("\n---") == std::string_view::npos &&
                         text.find("\n...") == std::string_view::npos && text.rfind("---", 0) != 0;
    if (builtin) {
      const YAML::Node document = YAML::Load(owned);
      if (document.IsDefined() && !document.IsNull()) return document;
    }
    // Count the documents (at most three) instead of calling YAML::LoadAll: on a token that no
    // rule consumes (a lone ',') yaml-cpp 0.7 returns an empty document without advancing, and
    // LoadAll then loops forever, allocating (jbeder/yaml-cpp#1040, fixed after 0.7 by #1319).
    // Such a stall shows as two documents starting at the same place.
    std::istringstream stream(owned);
    YAML::Parser parser(stream);
    DocumentStarts starts;
    while (starts.starts.size() < 3 && parser.HandleNextDocument(starts)) {
    }
    for (std::size_t i = 1; i < starts.starts.size(); ++i) {
      const YAML::Mark& at = starts.starts[i];
      if (at.pos == starts.starts[i - 1].pos) {
        const auto pos = static_cast<std::size_t>(at.pos);
        context.error(at, "",
                      pos < owned.size()
                          ? fmt::format("malformed YAML: unexpected '{}'",
                                        excerpt(std::string_view(owned).substr(pos, 1)))
                          : std::string("malformed YAML"));
        return std::nullopt;
      }
    }
    if (starts.starts.size() > 1) {
      const std::size_t n = starts.starts.size();
      context.error(starts.first_nodes[1], "",
                    fmt::format("the file holds {}{} YAML documents; a model or scenario file "
                                "holds exactly one",
                                n, n >= 3 ? " or more" : ""));
      return std::nullopt;
    }
    const YAML::Node document = YAML::Load(owned);  // one document: no loop to stall in
    if (!document.IsDefined() || document.IsNull()) {
      context.error(YAML::Mark(), "", "the file is empty; expected a mapping");
      return std::nullopt;
    }
    return document;
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's own message for its depth guard is only "bad file"
    context.error(e.mark, "", "malformed YAML: nested too deeply");
    return std::nullopt;
  } catch (const YAML::Exception& e) {
    context.error(e.mark, "", "malformed YAML: " + e.msg);
    return std::nullopt;
  }
}

}  // namespace cdpr::io::internal
