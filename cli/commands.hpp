#pragma once
// The subcommands of the morphcheck executable. Each lives in its own
// cli/<name>_command.cpp (CMake globs them), defines its register function
// and a CommandRegistration object; main() builds the CLI::App and calls every
// registered function, so adding a command touches no other file.
//
//   // cli/check_command.cpp
//   namespace morphcheck::cli {
//   void register_check_command(CLI::App& app) { auto* cmd = app.add_subcommand("check", "..."); ... }
//   namespace { const CommandRegistration registration{30, register_check_command}; }
//   }

#include <CLI/CLI.hpp>

#include <stdexcept>
#include <string>

namespace morphcheck::cli {

/// Exit codes shared by every command.
inline constexpr int kExitSuccess = 0;
inline constexpr int kExitFailure = 1;     // an I/O failure or an internal error
inline constexpr int kExitBadInput = 2;    // bad arguments, shape, file or sequence, an unwritable output; message on stderr
inline constexpr int kExitIncomplete = 3;  // a limit or a signal stopped the work before everything was decided

/// Bad input found by a command itself (e.g. options that do not fit
/// together). main() prints it on stderr and exits with kExitBadInput.
/// organisms::ParseError, ShapeFileError and ShapeNotFound get the same.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

/// A command that ran but wants a non-zero exit (a violated property, say):
/// main() returns the last code set, or kExitSuccess.
void set_exit_code(int code);
int exit_code();

using RegisterCommand = void (*)(CLI::App& app);

/// Registers a command at static-initialisation time. `order` sets where it
/// appears in --help (shape 10, shapes 20; pick yours).
struct CommandRegistration {
  CommandRegistration(int order, RegisterCommand add);
};

/// Calls every registered function, by order.
void register_all_commands(CLI::App& app);

void register_shape_command(CLI::App& app);
void register_shapes_command(CLI::App& app);
void register_check_command(CLI::App& app);
void register_trace_command(CLI::App& app);

}  // namespace morphcheck::cli
