#pragma once
// The flags every fetchworld executable shares, and its exit codes.

#include <optional>
#include <string>

#include <boost/program_options.hpp>

namespace fetchworld {

// Exit codes of every executable.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;  // the run failed (an error is logged)
inline constexpr int kExitUsage = 2;    // bad flags or a bad input file

// Parses argv against `options` plus --help, --version and --log-level.
// Returns an exit code when the program should stop now (help or version
// printed, or a usage error reported on stderr), otherwise nothing.
std::optional<int> parseCommandLine(int argc, char** argv, const std::string& program,
                                    const std::string& summary,
                                    boost::program_options::options_description& options,
                                    boost::program_options::variables_map& values);

}  // namespace fetchworld
