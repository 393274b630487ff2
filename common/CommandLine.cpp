#include "common/CommandLine.h"

#include <charconv>
#include <limits>

#include "common/TokenFile.h"

#include <iostream>

#include "common/Log.h"
#include "common/Version.h"

namespace po = boost::program_options;

namespace fetchworld {

std::optional<int> parseCommandLine(int argc, char** argv, const std::string& program,
                                    const std::string& summary, po::options_description& options,
                                    po::variables_map& values) {
  options.add_options()("help,h", "print this help and exit")(
      "version", "print the version and exit")("log-level",
                                               po::value<std::string>()->default_value("info"),
                                               "error | warn | info | debug (logs go to stderr)");
  try {
    po::store(po::parse_command_line(argc, argv, options), values);
    po::notify(values);
    if (values.count("help")) {
      std::cout << "Usage: " << program << " [options]\n" << summary << "\n\n" << options << "\n";
      std::cout << "Exit codes: 0 success, 1 failure, 2 bad usage or input file.\n";
      return kExitOk;
    }
    if (values.count("version")) {
      std::cout << program << " " << kVersion << " (protocol " << kProtocolMajor << "."
                << kProtocolMinor << ")\n";
      return kExitOk;
    }
    log::setLevel(log::parseLevel(values["log-level"].as<std::string>()));
  } catch (const std::exception& e) {
    std::cerr << program << ": " << e.what() << "\nTry '" << program << " --help'.\n";
    return kExitUsage;
  }
  return std::nullopt;
}

void addServerOptions(po::options_description& options) {
  auto add = options.add_options();
  add("host", po::value<std::string>()->default_value("127.0.0.1"), "simserver host");
  add("port", po::value<std::int64_t>(), "simserver port (required)");
}

void addTeacherTokenOption(po::options_description& options) {
  options.add_options()("token-file", po::value<std::string>(),
                        "the teacher's secret, when simserver requires one "
                        "(its --teacher-token-file)");
}

std::string teacherToken(const po::variables_map& values) {
  return values.count("token-file") ? readTokenFile(values["token-file"].as<std::string>()) : "";
}

std::optional<std::uint16_t> serverPort(const po::variables_map& values,
                                        const std::string& program) {
  if (!values.count("port")) {
    std::cerr << program << ": --port is required (1-65535)\n";
    return std::nullopt;
  }
  return portFlag(values, "port", 1, program);
}

std::optional<std::uint16_t> portFlag(const po::variables_map& values, const std::string& name,
                                      std::int64_t low, const std::string& program) {
  const std::int64_t port = values[name].as<std::int64_t>();
  if (port < low || port > 65535) {
    std::cerr << program << ": --" << name << " must be a port from " << low << " to 65535, not "
              << port << "\n";
    return std::nullopt;
  }
  return static_cast<std::uint16_t>(port);
}

std::optional<std::uint64_t> seedFlag(const po::variables_map& values, const std::string& name,
                                      const std::string& program) {
  const std::string text = values[name].as<std::string>();
  std::uint64_t seed = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), seed);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) {
    std::cerr << program << ": --" << name << " must be a whole number from 0 to "
              << std::numeric_limits<std::uint64_t>::max() << ", not '" << text << "'\n";
    return std::nullopt;
  }
  return seed;
}

}  // namespace fetchworld
