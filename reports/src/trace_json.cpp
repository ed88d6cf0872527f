// Trace files as JSON (docs/checker.md). The reader is strict: a trace is
// evidence and is edited by hand, so every value must have its type and its
// range, and an error names the file and the JSON path of the value
// (e.g. "/steps/3/index"), never a library exception.

#include <fmt/format.h>

#include <array>
#include <climits>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string_view>

#include "morphcheck/organisms/content_digest.hpp"
#include "morphcheck/reports/trace.hpp"

namespace morphcheck::reports {

using nlohmann::json;

namespace {

// The words a trace may use. Written out here rather than taken from the
// model, so that the reader stays a reader of files (trace.hpp).
constexpr std::array<std::string_view, 2> kStrategies{"single", "multiple"};
constexpr std::array<std::string_view, 2> kVariants{"paper", "hardened"};
constexpr std::array<std::string_view, 2> kWorlds{"exclusive", "permissive"};
constexpr std::array<std::string_view, 3> kGiveUps{"off", "after-delivery", "any-time"};
constexpr std::array<std::string_view, 8> kProperties{
    "no-double-docking", "no-overlap",  "lock-on-sender",     "shape-correct",
    "beacon-discipline", "no-deadlock", "always-assemblable", "eventually-assembled"};
constexpr std::array<std::string_view, 4> kHeadings{"N", "E", "S", "W"};
// "front": an organism message that came from the parent (model/robot.cpp).
constexpr std::array<std::string_view, 5> kFaces{"", "front", "back", "left", "right"};
// A message's end at an organism robot's recruiting face.
constexpr std::array<std::string_view, 3> kSides{"back", "left", "right"};
// What a step that is only a fault is (TraceStep::fault).
constexpr std::array<std::string_view, 7> kFaultWords{"stall",    "death",   "copy-lost", "crosstalk",
                                                      "dock-fail", "bus-loss", "ir-loss"};

/// Control bytes and non-UTF-8 bytes as \xNN, so that an error message
/// that quotes the file cannot be cut short by a NUL or drive the terminal.
std::string escaped(std::string_view text) {
  std::string out;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x20 || c == 0x7F) {
      out += fmt::format("\\x{:02x}", c);
    } else {
      out += ch;
    }
  }
  return out;
}

/// A value as it appears in the file, for "got ..." (short, and escaped).
std::string shown(const json& v) {
  std::string text = v.dump(-1, ' ', false, json::error_handler_t::replace);
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return escaped(text);
}

class Reader {
 public:
  explicit Reader(const std::string& where) : where_(escaped(where)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& message) const {
    throw TraceFormatError(fmt::format("{}: error: {}: {}", where_, path.empty() ? "/" : path, message));
  }

  const json& member(const json& object, const std::string& path, const char* key) const {
    const auto it = object.find(key);
    if (it == object.end()) fail(path, fmt::format("missing \"{}\"", key));
    return *it;
  }
  const json& object(const json& v, const std::string& path) const {
    if (!v.is_object()) fail(path, fmt::format("expected an object, got {}", shown(v)));
    return v;
  }
  const json& array(const json& v, const std::string& path) const {
    if (!v.is_array()) fail(path, fmt::format("expected an array, got {}", shown(v)));
    return v;
  }
  std::int64_t integer(const json& v, const std::string& path, std::int64_t min, std::int64_t max) const {
    const std::string expected = fmt::format("expected an integer from {} to {}", min, max);
    // Booleans and floats (1.5, 1e29) are not integers; nlohmann would
    // convert them silently, and a float beyond the range is undefined.
    if (v.is_number_unsigned()) {
      const auto u = v.get<std::uint64_t>();
      if (u > static_cast<std::uint64_t>(max)) fail(path, fmt::format("{}, got {}", expected, u));
      if (static_cast<std::int64_t>(u) < min) fail(path, fmt::format("{}, got {}", expected, u));
      return static_cast<std::int64_t>(u);
    }
    if (v.is_number_integer()) {
      const auto i = v.get<std::int64_t>();
      if (i < min || i > max) fail(path, fmt::format("{}, got {}", expected, i));
      return i;
    }
    fail(path, fmt::format("{}, got {}", expected, shown(v)));
  }
  int int32(const json& v, const std::string& path, std::int64_t min = INT_MIN, std::int64_t max = INT_MAX) const {
    return static_cast<int>(integer(v, path, min, max));
  }
  std::string string(const json& v, const std::string& path) const {
    if (!v.is_string()) fail(path, fmt::format("expected a string, got {}", shown(v)));
    return v.get<std::string>();
  }
  template <std::size_t N>
  std::string word(const json& v, const std::string& path, const std::array<std::string_view, N>& words) const {
    std::string s = string(v, path);
    std::string list;
    for (std::string_view w : words) {
      if (w == s) return s;
      list += fmt::format("{}\"{}\"", list.empty() ? "" : ", ", w);
    }
    fail(path, fmt::format("unknown word {}: expected one of {}", shown(v), list));
  }
  bool boolean(const json& v, const std::string& path) const {
    if (!v.is_boolean()) fail(path, fmt::format("expected true or false, got {}", shown(v)));
    return v.get<bool>();
  }

  // Members that may be absent (they have a default).
  bool optional_boolean(const json& object, const std::string& path, const char* key, bool fallback) const {
    const auto it = object.find(key);
    return it == object.end() ? fallback : boolean(*it, path + "/" + key);
  }
  std::string optional_string(const json& object, const std::string& path, const char* key,
                              const std::string& fallback) const {
    const auto it = object.find(key);
    return it == object.end() ? fallback : string(*it, path + "/" + key);
  }

  std::string required_string(const json& object, const std::string& path, const char* key) const {
    return string(member(object, path, key), path + "/" + key);
  }

 private:
  std::string where_;
};

json cells_json(const std::vector<TraceCell>& cells) {
  json a = json::array();
  for (const TraceCell& c : cells) a.push_back({{"robot", c.robot}, {"x", c.x}, {"y", c.y}, {"heading", c.heading}});
  return a;
}

std::vector<TraceCell> cells_from(const Reader& r, const json& a, const std::string& path) {
  std::vector<TraceCell> out;
  r.array(a, path);
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string p = fmt::format("{}/{}", path, i);
    const json& c = r.object(a[i], p);
    TraceCell cell;
    cell.robot = r.required_string(c, p, "robot");
    cell.x = r.int32(r.member(c, p, "x"), p + "/x");
    cell.y = r.int32(r.member(c, p, "y"), p + "/y");
    cell.heading = r.word(r.member(c, p, "heading"), p + "/heading", kHeadings);
    out.push_back(std::move(cell));
  }
  return out;
}

json inputs_json(const std::vector<TraceInput>& inputs) {
  json a = json::array();
  for (const TraceInput& in : inputs) {
    json o{{"robot", in.robot}, {"event", in.event}, {"face", in.face}, {"in_position", in.in_position},
           {"after", in.after}};
    if (in.count) o["count"] = *in.count;
    if (in.sequence) o["sequence"] = *in.sequence;
    a.push_back(std::move(o));
  }
  return a;
}

std::vector<TraceInput> inputs_from(const Reader& r, const json& a, const std::string& path) {
  std::vector<TraceInput> out;
  r.array(a, path);
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string p = fmt::format("{}/{}", path, i);
    const json& o = r.object(a[i], p);
    TraceInput in;
    in.robot = r.required_string(o, p, "robot");
    in.event = r.required_string(o, p, "event");
    in.face = r.word(r.member(o, p, "face"), p + "/face", kFaces);
    in.in_position = r.optional_boolean(o, p, "in_position", true);
    if (const auto it = o.find("count"); it != o.end() && !it->is_null()) in.count = r.int32(*it, p + "/count", 0);
    if (const auto it = o.find("sequence"); it != o.end() && !it->is_null()) in.sequence = r.string(*it, p + "/sequence");
    in.after = r.required_string(o, p, "after");
    out.push_back(std::move(in));
  }
  return out;
}

/// 1-based line and column of a byte offset.
std::pair<std::size_t, std::size_t> line_column(const std::string& text, std::size_t offset) {
  std::size_t line = 1;
  std::size_t column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') { ++line; column = 1; } else { ++column; }
  }
  return {line, column};
}

// Versions 1 and 2 were written by a model whose `jostling` also let a
// competitor knock a robot out of Docking: the fault `jostle` today.
std::string with_jostle_fault(const std::string& faults) {
  if (faults == "none" || faults.empty()) return "jostle";
  return faults + ",jostle";
}

TraceShapeFile shape_file_from(const Reader& r, const json& j, const std::string& p) {
  r.object(j, p);
  TraceShapeFile f{r.required_string(j, p, "path"), r.required_string(j, p, "sha256")};
  if (f.path.empty()) r.fail(p + "/path", "expected the shape file's path, got \"\"");
  if (!organisms::is_sha256_hex(f.sha256)) {
    r.fail(p + "/sha256", fmt::format("expected 64 lowercase hex digits (SHA-256), got {}", shown(j.at("sha256"))));
  }
  return f;
}

}  // namespace

std::string trace_to_json(const Trace& t) {
  json config{{"shape", t.config.shape},
              {"sequence", t.config.sequence},
              {"node_names", t.config.node_names},
              {"strategy", t.config.strategy},
              {"variant", t.config.variant},
              {"mutation", t.config.mutation},
              {"free_robots", t.config.free_robots},
              {"faults", t.config.faults},
              {"socket", t.config.socket},
              {"jostling", t.config.jostling},
              {"stalled_keep_cell", t.config.stalled_keep_cell},
              {"world", t.config.world},
              {"docking_give_up", t.config.docking_give_up},
              {"property", t.config.property}};
  if (t.config.shape_file) config["shape_file"] = {{"path", t.config.shape_file->path}, {"sha256", t.config.shape_file->sha256}};
  json steps = json::array();
  for (const TraceStep& s : t.steps) {
    json msgs = json::array();
    for (const TraceMessage& m : s.messages) {
      json msg{{"kind", m.kind}, {"sender", m.sender}, {"receiver", m.receiver}, {"delivered", m.delivered}};
      if (!m.sender_face.empty()) msg["sender_face"] = m.sender_face;
      if (!m.receiver_face.empty()) msg["receiver_face"] = m.receiver_face;
      msgs.push_back(std::move(msg));
    }
    json step{{"index", s.index}, {"robot", s.robot}, {"before", s.before}, {"after", s.after},
              {"event", s.event}, {"messages", msgs}, {"inputs", inputs_json(s.inputs)}};
    if (s.cells) step["cells"] = cells_json(*s.cells);
    if (!s.becomes.empty()) step["becomes"] = s.becomes;
    if (!s.fault.empty()) step["fault"] = s.fault;
    steps.push_back(std::move(step));
  }
  json doc{{"format", kTraceFormat},
           {"version", kTraceVersion},
           {"configuration", config},
           {"initial_cells", cells_json(t.initial_cells)},
           {"steps", steps},
           {"violation", t.violation}};
  doc["loop_start"] = t.loop_start ? json(*t.loop_start) : json(nullptr);
  // Text the model wrote is ASCII; replace rather than throw should a
  // name ever carry a byte that is not UTF-8.
  return doc.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

Trace trace_from_json(const std::string& text, const std::string& where) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    const auto [line, column] = line_column(text, e.byte == 0 ? 0 : e.byte - 1);
    throw TraceFormatError(fmt::format("{}:{}:{}: error: not valid JSON: {}", escaped(where), line, column, escaped(e.what())));
  } catch (const json::exception& e) {
    // e.g. 1e400, a number no double holds. The library gives no offset,
    // but it quotes the number: its first occurrence is the place.
    const std::string what = e.what();
    const std::size_t quote = what.find("parsing '");
    std::size_t offset = std::string::npos;
    if (quote != std::string::npos && what.back() == '\'') {
      offset = text.find(what.substr(quote + 9, what.size() - quote - 10));
    }
    if (offset == std::string::npos) {
      throw TraceFormatError(fmt::format("{}: error: not valid JSON: {}", escaped(where), escaped(what)));
    }
    const auto [line, column] = line_column(text, offset);
    throw TraceFormatError(fmt::format("{}:{}:{}: error: not valid JSON: {}", escaped(where), line, column, escaped(what)));
  }
  const Reader r(where);
  if (!doc.is_object() || !doc.contains("format") || doc.at("format") != kTraceFormat) {
    throw TraceFormatError(
        fmt::format("{}: error: not a morphcheck trace: expected \"format\": \"{}\"", escaped(where), kTraceFormat));
  }
  const json& v = r.member(doc, "", "version");
  if (!v.is_number_integer()) r.fail("/version", fmt::format("expected an integer, got {}", shown(v)));
  if (!(v >= 1 && v <= kTraceVersion)) {
    throw TraceFormatError(fmt::format("{}: error: trace version {} is not supported: expected 1 to {}", escaped(where),
                                       shown(v), kTraceVersion));
  }
  const int version = v.get<int>();
  Trace t;
  t.version = version;
  const json& c = r.object(r.member(doc, "", "configuration"), "/configuration");
  const std::string cp = "/configuration";
  t.config.shape = r.required_string(c, cp, "shape");
  t.config.sequence = r.required_string(c, cp, "sequence");
  if (const auto it = c.find("shape_file"); it != c.end()) t.config.shape_file = shape_file_from(r, *it, cp + "/shape_file");
  const json& names = r.array(r.member(c, cp, "node_names"), cp + "/node_names");
  for (std::size_t i = 0; i < names.size(); ++i) {
    t.config.node_names.push_back(r.string(names[i], fmt::format("{}/node_names/{}", cp, i)));
  }
  t.config.strategy = r.word(r.member(c, cp, "strategy"), cp + "/strategy", kStrategies);
  t.config.variant = r.word(r.member(c, cp, "variant"), cp + "/variant", kVariants);
  t.config.mutation = r.optional_string(c, cp, "mutation", "none");
  t.config.free_robots = r.int32(r.member(c, cp, "free_robots"), cp + "/free_robots", 1, INT_MAX);
  t.config.faults = r.required_string(c, cp, "faults");
  t.config.socket = r.optional_boolean(c, cp, "socket", true);
  t.config.jostling = r.optional_boolean(c, cp, "jostling", true);
  if (version <= 2 && t.config.jostling) t.config.faults = with_jostle_fault(t.config.faults);
  t.config.stalled_keep_cell = r.optional_boolean(c, cp, "stalled_keep_cell", true);
  // Version 1 traces were all written in the world now called permissive.
  t.config.world = version >= 2 ? r.word(r.member(c, cp, "world"), cp + "/world", kWorlds) : "permissive";
  // Versions 1 to 3 were written by a model whose Docking had no give-up.
  t.config.docking_give_up =
      version >= 4 ? r.word(r.member(c, cp, "docking_give_up"), cp + "/docking_give_up", kGiveUps) : "off";
  t.config.property = r.word(r.member(c, cp, "property"), cp + "/property", kProperties);
  if (const auto it = doc.find("initial_cells"); it != doc.end()) t.initial_cells = cells_from(r, *it, "/initial_cells");

  const json& steps = r.array(r.member(doc, "", "steps"), "/steps");
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const std::string p = fmt::format("/steps/{}", i);
    const json& s = r.object(steps[i], p);
    TraceStep step;
    // Steps are numbered from 0 in order: a gap means a step was removed.
    step.index = r.int32(r.member(s, p, "index"), p + "/index", 0, INT_MAX);
    if (static_cast<std::size_t>(step.index) != i) {
      r.fail(p + "/index", fmt::format("expected {} (steps are numbered from 0, in order), got {}", i, step.index));
    }
    step.robot = r.required_string(s, p, "robot");
    step.before = r.required_string(s, p, "before");
    step.after = r.required_string(s, p, "after");
    step.event = r.required_string(s, p, "event");
    if (const auto it = s.find("messages"); it != s.end()) {
      r.array(*it, p + "/messages");
      for (std::size_t k = 0; k < it->size(); ++k) {
        const std::string mp = fmt::format("{}/messages/{}", p, k);
        const json& m = r.object((*it)[k], mp);
        TraceMessage msg{r.required_string(m, mp, "kind"), r.required_string(m, mp, "sender"),
                         r.required_string(m, mp, "receiver"), r.boolean(r.member(m, mp, "delivered"), mp + "/delivered"),
                         "", ""};
        if (m.contains("sender_face")) msg.sender_face = r.word(m.at("sender_face"), mp + "/sender_face", kSides);
        if (m.contains("receiver_face")) msg.receiver_face = r.word(m.at("receiver_face"), mp + "/receiver_face", kSides);
        step.messages.push_back(std::move(msg));
      }
    }
    if (const auto it = s.find("cells"); it != s.end()) step.cells = cells_from(r, *it, p + "/cells");
    if (version >= 2) step.inputs = inputs_from(r, r.member(s, p, "inputs"), p + "/inputs");
    step.becomes = r.optional_string(s, p, "becomes", "");
    if (s.contains("fault")) step.fault = r.word(s.at("fault"), p + "/fault", kFaultWords);
    t.steps.push_back(std::move(step));
  }
  if (const auto it = doc.find("loop_start"); it != doc.end() && !it->is_null()) {
    if (t.steps.empty()) r.fail("/loop_start", fmt::format("expected null: the trace has no steps, got {}", shown(*it)));
    t.loop_start = r.int32(*it, "/loop_start", 0, static_cast<std::int64_t>(t.steps.size()) - 1);
  }
  t.violation = r.optional_string(doc, "", "violation", "");
  return t;
}

}  // namespace morphcheck::reports
