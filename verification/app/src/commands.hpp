#pragma once
// Registration of the subcommands of `shockbench`. Each command lives in its own file and sets
// the exit status through set_exit_status (0 success, 1 a gate or check failed, 2 bad input).

#include <filesystem>
#include <string>
#include <string_view>

#include <CLI/CLI.hpp>

namespace shockbench::app {

std::string_view version();
void add_all_commands(CLI::App& app);
void set_exit_status(int status);
int exit_status();

// Throws ParameterError naming `option` when `folder` could not be created and written: a
// path below a regular file, or an existing ancestor that is not writable.
void require_writable_folder(const std::filesystem::path& folder, const std::string& option);

// One entry per subcommand file.
void add_reference_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_perf_command(CLI::App& app);
void add_verify_command(CLI::App& app);   // suite_command.cpp
void add_compare_command(CLI::App& app);  // suite_command.cpp
void add_judge_command(CLI::App& app);

}  // namespace shockbench::app
