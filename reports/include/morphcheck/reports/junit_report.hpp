#pragma once
// A sweep as JUnit XML, which CI systems (GitHub Actions reporters, GitLab,
// Jenkins) show as test results: one testsuite per number of robots, one
// testcase per shape and configuration. A violated or incomplete case is a
// <failure> (a gate must not pass on either), a model error an <error>, and
// a shape the geometry condemns is <skipped> with the reason.

#include <string>

#include "morphcheck/reports/sweep_report.hpp"

namespace morphcheck::reports {

std::string sweep_to_junit(const SweepReport& report);
/// XML text and attribute escaping (&, <, >, ", ').
std::string xml_escape(const std::string& text);

}  // namespace morphcheck::reports
