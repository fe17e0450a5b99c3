// footfall: the command-line tool. Bad input prints "footfall: error: ..." and
// exits with status 2; anything unexpected exits with status 1.

#include <cstdio>
#include <exception>
#include <iostream>
#include <span>
#include <string>

#include "commands.hpp"
#include "footfall/error.hpp"
#include "footfall/planners/ompl_info.hpp"
#include "footfall/terrain/octree_file.hpp"
#include "footfall/versions.hpp"

namespace {

constexpr const char* kUsage =
    "usage: footfall <command> [options]\n"
    "\n"
    "Plans where a quadruped puts its feet, with a value learned by TD(0).\n"
    "\n"
    "commands:\n"
    "  train    learn weights on flat ground (--preset seed-report: the report's experiment)\n"
    "  walk     walk greedily with learned weights or a baseline scorer\n"
    "\n"
    "  footfall <command> --help   explains every option of a command\n"
    "  footfall --version          prints the versions of footfall and its libraries\n";

int run(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << kUsage;
    return 2;
  }
  const std::string command = argv[1];
  const std::span<char* const> rest(argv + 2, static_cast<std::size_t>(argc - 2));
  if (command == "--help" || command == "-h" || command == "help") {
    std::cout << kUsage;
    return 0;
  }
  if (command == "--version") {
    std::cout << "footfall " << footfall::version() << " (" << footfall::core_dependency_versions()
              << ", " << footfall::terrain::octomap_version() << ", "
              << footfall::planners::ompl_version() << ")\n";
    return 0;
  }
  if (command == "train") return footfall::cli::train_command(rest);
  if (command == "walk") return footfall::cli::walk_command(rest);
  throw footfall::Error("unknown command '" + command + "' (expected train or walk; see --help)");
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const footfall::Error& e) {
    std::fprintf(stderr, "footfall: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "footfall: internal error: %s\n", e.what());
    return 1;
  }
}
