// chassis: the command-line tool. It composes library analyses and formats their results; it computes nothing
// itself. Exit codes: 0 success, 2 bad input (one message on stderr), 1 internal failure.

#include <CLI/CLI.hpp>
#include <iostream>
#include <string>
#include <vector>

#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "command_registry.hpp"

namespace {

// The first word when it is not an option and names no command: "unknown command 'perfomance'; did you mean
// 'performance'?", instead of the parser's "A subcommand is required".
void CheckCommandName(CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return;
  const std::string word = argv[1];
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    if (sub->get_name() == word) return;
    names.push_back(sub->get_name());
  }
  throw chassis::InputError("unknown command '" + word + "'" + chassis::text::DidYouMean(word, names) +
                            "; the commands are " + chassis::text::Join(names) + " (chassis --help)");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"chassis: automotive chassis engineering calculations (Barton & Fieldhouse, Automotive Chassis "
               "Engineering).\nEach analysis reads a vehicle file (TOML with units) and prints a table, --json, "
               "--csv or --html; --explain shows the worked calculation.",
               "chassis"};
  app.set_version_flag("--version", std::string("chassis ") + CHASSIS_VERSION);
  app.require_subcommand(1);
  app.failure_message(CLI::FailureMessage::help);
  chassis::cli::RegisterAllCommands(app);
  try {
    CheckCommandName(app, argc, argv);
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "chassis: " << e.what() << "\nRun 'chassis --help' or 'chassis COMMAND --help' for usage.\n";
    return 2;
  } catch (const chassis::InputError& e) {
    std::cerr << "chassis: " << e.what() << "\n";
    return 2;
  } catch (const chassis::SolverError& e) {
    // A solver that cannot converge on the user's input is an answer about the input (exit 2), not a defect.
    std::cerr << "chassis: the calculation did not converge on this input: " << e.what()
              << "\n(check the values it names against their plausible ranges in docs/vehicle-file.md)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "chassis: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
