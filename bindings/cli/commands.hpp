#pragma once
// The footfall subcommands. Each returns the process exit status and throws
// footfall::Error for bad input (main prints it and exits with status 2).

#include <span>

namespace footfall::cli {

[[nodiscard]] int train_command(std::span<char* const> argv);
[[nodiscard]] int walk_command(std::span<char* const> argv);
[[nodiscard]] int terrain_command(std::span<char* const> argv);
[[nodiscard]] int plan_command(std::span<char* const> argv);
[[nodiscard]] int bench_command(std::span<char* const> argv);

}  // namespace footfall::cli
