// morphcheck: a model checker for the recruitment protocols of
// self-assembling swarm robots. This file only wires the subcommands and
// turns errors into the documented exit codes (commands.hpp), a failed
// write of standard output included.

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <utility>
#include <vector>

#include "atomic_write.hpp"
#include "commands.hpp"
#include "morphcheck/organisms/resolve.hpp"
#include "morphcheck/organisms/sequence.hpp"
#include "morphcheck/organisms/shape_file.hpp"
#include "standard_streams.hpp"
#include "text_escape.hpp"

namespace morphcheck::cli {

namespace {

std::vector<std::pair<int, RegisterCommand>>& registry() {
  // Constructed on first use: registrations run during static
  // initialisation, in an order C++ leaves open.
  static std::vector<std::pair<int, RegisterCommand>> commands;
  return commands;
}

int g_exit_code = kExitSuccess;

}  // namespace

CommandRegistration::CommandRegistration(int order, RegisterCommand add) { registry().emplace_back(order, add); }

void register_all_commands(CLI::App& app) {
  auto& commands = registry();
  std::stable_sort(commands.begin(), commands.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [order, add] : commands) add(app);
}

void set_exit_code(int code) { g_exit_code = code; }
int exit_code() { return g_exit_code; }

}  // namespace morphcheck::cli

namespace {

int run_command_line(int argc, char** argv) {
  using namespace morphcheck;
  CLI::App app{"morphcheck: checks the recruitment protocols of self-assembling swarm robots (SYMBRION)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "morphcheck " MORPHCHECK_VERSION);
  // Option values come from the user and are echoed in messages: escape
  // them like every other message (text_escape.hpp).
  app.failure_message([](const CLI::App* a, const CLI::Error& e) {
    return cli::escape_text(CLI::FailureMessage::simple(a, e), true);
  });
  cli::register_all_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the message and a hint to stderr
    return cli::kExitBadInput;
  } catch (const organisms::ShapeFileError& e) {
    fmt::print(stderr, "{}\n", cli::escape_text(e.what(), true));  // already "file:line:column: error: ..."
    return cli::kExitBadInput;
  } catch (const organisms::ParseError& e) {
    fmt::print(stderr, "morphcheck: error: bad sequence: {}\n", cli::escape_text(e.what(), true));
    return cli::kExitBadInput;
  } catch (const organisms::ShapeNotFound& e) {
    fmt::print(stderr, "morphcheck: error: {}\n", cli::escape_text(e.what(), true));
    return cli::kExitBadInput;
  } catch (const cli::OutputError& e) {
    fmt::print(stderr, "morphcheck: error: {}\n", cli::escape_text(e.what(), true));
    return cli::kExitBadInput;
  } catch (const cli::InputError& e) {
    fmt::print(stderr, "morphcheck: error: {}\n", cli::escape_text(e.what(), true));
    return cli::kExitBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "morphcheck: failed: {}\n", cli::escape_text(e.what(), true));
    return cli::kExitFailure;
  }
  return cli::exit_code();
}

}  // namespace

int main(int argc, char** argv) {
  morphcheck::cli::reserve_standard_descriptors();
  const int code = run_command_line(argc, argv);
  if (const std::string why = morphcheck::cli::standard_output_error(); !why.empty()) {
    fmt::print(stderr, "morphcheck: error: cannot write standard output: {}\n", why);
    return morphcheck::cli::kExitBadInput;
  }
  return code;
}
