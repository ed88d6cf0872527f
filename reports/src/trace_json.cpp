#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "morphcheck/reports/trace.hpp"

namespace morphcheck::reports {

using nlohmann::json;

namespace {

json cells_json(const std::vector<TraceCell>& cells) {
  json a = json::array();
  for (const TraceCell& c : cells) a.push_back({{"robot", c.robot}, {"x", c.x}, {"y", c.y}, {"heading", c.heading}});
  return a;
}

std::vector<TraceCell> cells_from(const json& a) {
  std::vector<TraceCell> out;
  for (const json& c : a) {
    out.push_back({c.at("robot").get<std::string>(), c.at("x").get<int>(), c.at("y").get<int>(),
                   c.at("heading").get<std::string>()});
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
              {"property", t.config.property}};
  json steps = json::array();
  for (const TraceStep& s : t.steps) {
    json msgs = json::array();
    for (const TraceMessage& m : s.messages) {
      msgs.push_back({{"kind", m.kind}, {"sender", m.sender}, {"receiver", m.receiver}, {"delivered", m.delivered}});
    }
    json step{{"index", s.index}, {"robot", s.robot}, {"before", s.before}, {"after", s.after},
              {"event", s.event}, {"messages", msgs}};
    if (s.cells) step["cells"] = cells_json(*s.cells);
    steps.push_back(std::move(step));
  }
  json doc{{"format", kTraceFormat},
           {"version", kTraceVersion},
           {"configuration", config},
           {"initial_cells", cells_json(t.initial_cells)},
           {"steps", steps},
           {"violation", t.violation}};
  doc["loop_start"] = t.loop_start ? json(*t.loop_start) : json(nullptr);
  return doc.dump(2) + "\n";
}

Trace trace_from_json(const std::string& text, const std::string& where) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    const auto [line, column] = line_column(text, e.byte == 0 ? 0 : e.byte - 1);
    throw TraceFormatError(fmt::format("{}:{}:{}: error: not valid JSON: {}", where, line, column, e.what()));
  }
  try {
    if (!doc.is_object() || doc.value("format", "") != kTraceFormat) {
      throw TraceFormatError(fmt::format("{}: error: not a morphcheck trace: expected \"format\": \"{}\"", where, kTraceFormat));
    }
    const int version = doc.at("version").get<int>();
    if (version < 1 || version > kTraceVersion) {
      throw TraceFormatError(fmt::format("{}: error: trace version {} is not supported: expected 1 to {}", where, version,
                                         kTraceVersion));
    }
    Trace t;
    const json& c = doc.at("configuration");
    t.config.shape = c.at("shape").get<std::string>();
    t.config.sequence = c.at("sequence").get<std::string>();
    t.config.node_names = c.at("node_names").get<std::vector<std::string>>();
    t.config.strategy = c.at("strategy").get<std::string>();
    t.config.variant = c.at("variant").get<std::string>();
    t.config.mutation = c.value("mutation", "none");
    t.config.free_robots = c.at("free_robots").get<int>();
    t.config.faults = c.at("faults").get<std::string>();
    t.config.socket = c.value("socket", true);
    t.config.jostling = c.value("jostling", true);
    t.config.property = c.at("property").get<std::string>();
    t.initial_cells = cells_from(doc.value("initial_cells", json::array()));
    for (const json& s : doc.at("steps")) {
      TraceStep step;
      step.index = s.at("index").get<int>();
      step.robot = s.at("robot").get<std::string>();
      step.before = s.at("before").get<std::string>();
      step.after = s.at("after").get<std::string>();
      step.event = s.at("event").get<std::string>();
      for (const json& m : s.value("messages", json::array())) {
        step.messages.push_back({m.at("kind").get<std::string>(), m.at("sender").get<std::string>(),
                                 m.at("receiver").get<std::string>(), m.at("delivered").get<bool>()});
      }
      if (s.contains("cells")) step.cells = cells_from(s.at("cells"));
      t.steps.push_back(std::move(step));
    }
    if (doc.contains("loop_start") && !doc.at("loop_start").is_null()) t.loop_start = doc.at("loop_start").get<int>();
    t.violation = doc.value("violation", "");
    return t;
  } catch (const json::exception& e) {
    throw TraceFormatError(fmt::format("{}: error: malformed trace: {}", where, e.what()));
  }
}

}  // namespace morphcheck::reports
