// capsflow — thin-shell capsules in flow. One program, one subcommand per apps/cmd_*.cpp file.
//   capsflow --help            list subcommands
//   capsflow mesh --help       options of one subcommand
#include <iostream>
#include <new>
#include <map>
#include <sstream>

#include "apps/command.hpp"
#include "common/comm.hpp"
#include "common/error.hpp"

namespace capsflow::app {
std::vector<Command>& registry() {
  static std::vector<Command> r;
  return r;
}
}  // namespace capsflow::app

namespace {
// The exit of a failed command: in an MPI job the other ranks may be waiting in a collective, so the
// whole job ends (every rank that fails says why, with its rank).
int fail(int code, const std::string& message) {
  if (capsflow::comm::size() > 1 && !capsflow::comm::collective_error()) capsflow::comm::abort(code, message);
  std::cerr << "capsflow: " << message << "\n";
  capsflow::comm::finalize();
  return code;
}
}  // namespace

int main(int argc, char** argv) {
  using namespace capsflow::app;
  capsflow::comm::init(&argc, &argv);  // (only under mpirun / srun)
  CLI::App app{"capsflow: liquid capsules enclosed by thin Kirchhoff-Love shells in flow (Le & Tan 2010)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "capsflow 0.1.0");
  std::map<std::string, CLI::App*> groups;
  for (const Command& c : registry()) {
    std::istringstream words(c.name);
    std::string first, second;
    words >> first >> second;
    CLI::App* parent = &app;
    std::string leaf = first;
    if (!second.empty()) {
      auto it = groups.find(first);
      if (it == groups.end()) {
        CLI::App* g = app.add_subcommand(first, first == "bench" ? "benchmarks (run time against error)"
                                                                 : "verification programs");
        g->require_subcommand(1);
        it = groups.emplace(first, g).first;
      }
      parent = it->second;
      leaf = second;
    }
    c.setup(*parent->add_subcommand(leaf, c.summary));
  }
  // exit codes: 0 success, 2 a user error or a failed run (with a message), 3 an internal error (a bug)
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints --help / the option error
    capsflow::comm::finalize();
    return code == 0 ? 0 : 2;
  } catch (const capsflow::Error& e) {
    return fail(2, std::string("error: ") + e.what());
  } catch (const std::bad_alloc&) {
    return fail(2, "error: out of memory (reduce the problem size, e.g. flow.n or capsule.refine)");
  } catch (const std::exception& e) {
    return fail(3, std::string("internal error: ") + e.what());
  }
  capsflow::comm::finalize();
  return 0;
}
