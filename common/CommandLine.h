#pragma once
// The flags every fetchworld executable shares, and its exit codes.

#include <cstdint>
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

// Adds --host (127.0.0.1 by default) and --port, for the clients of simserver.
void addServerOptions(boost::program_options::options_description& options);
// Adds --token-file, the server's teacher secret, for the teacher's clients.
void addTeacherTokenOption(boost::program_options::options_description& options);
// The token of --token-file, or "" when none was given; throws ConfigError
// when the file cannot be read.
std::string teacherToken(const boost::program_options::variables_map& values);
// The --port given; nothing (after a message on stderr) when it is missing or out of range.
std::optional<std::uint16_t> serverPort(const boost::program_options::variables_map& values,
                                        const std::string& program);
// A TCP port flag (declared as std::int64_t) from `low` to 65535; nothing (after a
// message on stderr naming the flag) otherwise.
std::optional<std::uint16_t> portFlag(const boost::program_options::variables_map& values,
                                      const std::string& name, std::int64_t low,
                                      const std::string& program);
// A seed flag (declared as a string): a whole number from 0 to 2^64 - 1 ("-5"
// is refused, not wrapped); nothing (after a message on stderr) otherwise.
std::optional<std::uint64_t> seedFlag(const boost::program_options::variables_map& values,
                                      const std::string& name, const std::string& program);

}  // namespace fetchworld
