#pragma once
// Subcommand registry: each apps/cmd_*.cpp registers itself with a static RegisterCommand, so
// adding a subcommand is adding one file. Names may be nested ("bench shell").
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace capsflow::app {

struct Command {
  std::string name;                       // "mesh", "bench shell", ...
  std::string summary;                    // one line for --help
  std::function<void(CLI::App&)> setup;   // adds options and the callback
};

std::vector<Command>& registry();

struct RegisterCommand {
  RegisterCommand(std::string name, std::string summary, std::function<void(CLI::App&)> setup) {
    registry().push_back({std::move(name), std::move(summary), std::move(setup)});
  }
};

}  // namespace capsflow::app
