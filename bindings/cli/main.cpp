// footfall: the command-line tool. Bad input prints "footfall: error: ..." and
// exits with status 2; anything unexpected exits with status 1.

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <new>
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
    "  train    learn weights on flat ground or a terrain (--preset seed-report: the report's\n"
    "           experiment)\n"
    "  walk     walk greedily with learned weights or a baseline scorer\n"
    "  terrain  generate, import, inspect and sample terrain (OctoMap .bt/.ot)\n"
    "  plan     plan footsteps to a goal on a terrain (OMPL body path + scorer)\n"
    "  bench    run a benchmark suite (runs.csv, summary.md, ompl.log, pictures); merge shards\n"
    "\n"
    "  footfall <command> --help   explains every option of a command\n"
    "  footfall --version          prints the versions of footfall and its libraries\n";

int run(int argc, char** argv) {
  if (argc < 2) {
    std::fputs(kUsage, stderr);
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
  if (command == "terrain") return footfall::cli::terrain_command(rest);
  if (command == "plan") return footfall::cli::plan_command(rest);
  if (command == "bench") return footfall::cli::bench_command(rest);
  throw footfall::Error("unknown command '" + command +
                        "' (expected train, walk, terrain, plan or bench; see --help)");
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const footfall::Error& e) {
    std::fprintf(stderr, "footfall: error: %s\n", e.what());  // made printable by Error
    return 2;
  } catch (const std::bad_alloc&) {
    // Every input size is checked against a limit before allocating; this is
    // the backstop for a machine with less memory than those limits allow.
    std::fprintf(stderr,
                 "footfall: error: out of memory: the input needs more memory than is "
                 "available (the size limits are in docs/robustness.md)\n");
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "footfall: internal error: %s\n",
                 footfall::printable(e.what(), footfall::kMaxMessageBytes).c_str());
    return 1;
  }
}
