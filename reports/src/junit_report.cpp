#include "morphcheck/reports/junit_report.hpp"

#include <fmt/format.h>

#include <map>

namespace morphcheck::reports {

using checker::CaseStatus;

std::string xml_escape(const std::string& text) {
  std::string out;
  for (char ch : text) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // Control characters are not allowed in XML 1.0.
        if (static_cast<unsigned char>(ch) < 0x20 && ch != '\n' && ch != '\t') {
          out += ' ';
        } else {
          out += ch;
        }
    }
  }
  return out;
}

std::string sweep_to_junit(const SweepReport& r) {
  std::map<std::size_t, std::vector<const checker::SweepCase*>> by_n;
  for (const auto& c : r.cases) by_n[c.robots].push_back(&c);
  std::size_t tests = 0, failures = 0, errors = 0, skipped = 0;
  double seconds = 0;
  std::string suites;
  for (const auto& [n, cases] : by_n) {
    std::size_t f = 0, e = 0, s = 0;
    double t = 0;
    std::string body;
    for (const checker::SweepCase* c : cases) {
      t += c->seconds;
      const std::string shape = c->sequence.empty() ? "seed" : c->sequence;
      body += fmt::format("    <testcase classname=\"morphcheck.sweep.n{}.{}\" name=\"{}\" time=\"{:.3f}\"", n,
                          xml_escape(checker::config_name(c->config)), xml_escape(shape), c->seconds);
      const std::string trace = c->trace_file.empty() ? "" : "\ntrace: " + c->trace_file;
      switch (c->status) {
        case CaseStatus::Holds: body += "/>\n"; break;
        case CaseStatus::Violated:
          ++f;
          body += fmt::format(">\n      <failure type=\"violated\" message=\"{}: {}\">{}</failure>\n    </testcase>\n",
                              xml_escape(c->property), xml_escape(c->reason),
                              xml_escape(fmt::format("{} is violated: {}{}", c->property, c->reason, trace)));
          break;
        case CaseStatus::Incomplete:
          ++f;
          body += fmt::format(">\n      <failure type=\"incomplete\" message=\"{}: {}\">{}</failure>\n    </testcase>\n",
                              xml_escape(c->property), xml_escape(c->reason),
                              xml_escape("a limit stopped the search: " + c->reason));
          break;
        case CaseStatus::Error:
          ++e;
          body += fmt::format(">\n      <error type=\"model\" message=\"{}\"/>\n    </testcase>\n", xml_escape(c->reason));
          break;
        case CaseStatus::Condemned:
          ++s;
          body += fmt::format(">\n      <skipped message=\"condemned by the geometry: {}\"/>\n    </testcase>\n",
                              xml_escape(c->reason));
          break;
      }
    }
    suites += fmt::format("  <testsuite name=\"morphcheck sweep, {} robot{}\" tests=\"{}\" failures=\"{}\" errors=\"{}\" "
                          "skipped=\"{}\" time=\"{:.3f}\">\n{}  </testsuite>\n",
                          n, n == 1 ? "" : "s", cases.size(), f, e, s, t, body);
    tests += cases.size();
    failures += f;
    errors += e;
    skipped += s;
    seconds += t;
  }
  return fmt::format("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                     "<!-- {} {} as JUnit XML -->\n"
                     "<testsuites name=\"morphcheck sweep\" tests=\"{}\" failures=\"{}\" errors=\"{}\" skipped=\"{}\" "
                     "time=\"{:.3f}\">\n{}</testsuites>\n",
                     kSweepFormat, kSweepVersion, tests, failures, errors, skipped, seconds, suites);
}

}  // namespace morphcheck::reports
