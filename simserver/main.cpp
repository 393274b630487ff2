// simserver: the fetchworld ODE world server.
#include <iostream>

#include "common/CommandLine.h"
#include "common/ConfigReader.h"
#include "common/Log.h"
#include "common/TokenFile.h"
#include "simserver/Server.h"

namespace po = boost::program_options;
using namespace fetchworld;

int main(int argc, char** argv) {
  po::options_description options("Options");
  options.add_options()("world", po::value<std::string>(),
                        "world file (JSON); default: the embedded fetch room")(
      "bind", po::value<std::string>()->default_value("127.0.0.1"), "address to listen on")(
      "port", po::value<std::int64_t>()->default_value(0), "TCP port; 0 picks a free one")(
      "speed", po::value<std::string>()->default_value("realtime"),
      "realtime | N (times real time) | max")(
      "lockstep", "advance one percept period only when every agent and teacher has answered")(
      "wait-clients", po::value<int>()->default_value(0),
      "keep the world paused until this many agents and teachers have joined (with --replay: "
      "observers)")(
      "lockstep-timeout",
      po::value<double>()->default_value(sim::SimulationOptions{}.lockstep_timeout),
      "wall seconds to wait for a lockstep answer; a client that takes longer is absent and not "
      "waited for until it answers again; 0 waits forever")(
      "seed", po::value<std::string>()->default_value("1"), "seed for repeatable runs")(
      "duration", po::value<double>()->default_value(0),
      "simulated seconds to run, then exit; 0 runs until SIGINT or SIGTERM")(
      "max-clients", po::value<unsigned>()->default_value(sim::ServerOptions{}.max_clients),
      "connections served at once; more are refused with 'server is full'")(
      "hello-timeout", po::value<double>()->default_value(sim::ConnectionLimits{}.hello_timeout),
      "seconds a new connection has to send its Hello")(
      "frame-budget", po::value<std::size_t>()->default_value(sim::ServerOptions{}.frame_budget),
      "bytes of unfinished client frames the server holds, all clients together")(
      "http", po::value<std::int64_t>(),
      "also serve the viewer's page and WebSocket clients (/ws) over HTTP on this port "
      "(0 picks a free one), on the --bind address")(
      "viewer-dir", po::value<std::string>(),
      "the page's folder; default: the installed viewer beside the data files")(
      "three-dir", po::value<std::string>()->default_value(sim::HttpOptions{}.three_dir),
      "three.js's folder (Debian's libjs-three)")(
      "record", po::value<std::string>(),
      "write every observer frame (world events and published minds included) to this file, "
      "for --replay")(
      "replay", po::value<std::string>(),
      "serve this recording to observers instead of a world, at --speed times its pace "
      "(max: 1000 times); observers pause, seek and set the pace with ReplayControl")(
      "teacher-token-file", po::value<std::string>(),
      "require the secret in this file of any client that asks for the teacher role")(
      "print-world", "print the world file in use (JSON) and exit")(
      "stats", "print run statistics as JSON on stdout at exit");
  po::variables_map vm;
  const std::string summary =
      "Serves an ODE world to agents, a teacher and observers over TCP (length-prefixed\n"
      "protobuf frames, proto/fetchworld.proto). Prints 'listening on HOST:PORT' once ready.";
  if (auto exit = parseCommandLine(argc, argv, "simserver", summary, options, vm)) return *exit;

  try {
    sim::WorldSpec spec = vm.count("world") ? sim::WorldSpec::load(vm["world"].as<std::string>())
                                            : sim::WorldSpec::defaultWorld();
    if (vm.count("print-world")) {
      std::cout << (vm.count("world")
                        ? ConfigReader::loadFile(vm["world"].as<std::string>()).dump(2)
                        : std::string(sim::defaultWorldJson()))
                << "\n";
      return kExitOk;
    }
    sim::ServerOptions o;
    o.bind = vm["bind"].as<std::string>();
    const auto port = portFlag(vm, "port", 0, "simserver");
    if (!port) return kExitUsage;
    o.port = *port;
    const std::string speed = vm["speed"].as<std::string>();
    if (speed == "realtime") {
      o.simulation.speed = 1.0;
    } else if (speed == "max") {
      o.simulation.speed = 0.0;
    } else {
      std::size_t used = 0;
      double n = 0;
      try {
        n = std::stod(speed, &used);
      } catch (const std::exception&) {
      }
      if (used != speed.size() || !(n > 0)) {
        throw po::error("--speed must be realtime, max or a positive number, not '" + speed + "'");
      }
      o.simulation.speed = n;
    }
    o.simulation.lockstep = vm.count("lockstep") > 0;
    o.simulation.wait_clients = vm["wait-clients"].as<int>();
    o.simulation.lockstep_timeout = vm["lockstep-timeout"].as<double>();
    const auto seed = seedFlag(vm, "seed", "simserver");
    if (!seed) return kExitUsage;
    o.simulation.seed = *seed;
    o.simulation.duration = vm["duration"].as<double>();
    if (o.simulation.duration < 0 || o.simulation.lockstep_timeout < 0) {
      throw po::error("--duration and --lockstep-timeout must not be negative");
    }
    o.max_clients = vm["max-clients"].as<unsigned>();
    if (o.max_clients < 1 || o.max_clients > 10000) {
      throw po::error("--max-clients must be from 1 to 10000");
    }
    o.frame_budget = vm["frame-budget"].as<std::size_t>();
    if (o.frame_budget < (64u << 10)) throw po::error("--frame-budget must be at least 65536");
    o.limits.hello_timeout = vm["hello-timeout"].as<double>();
    if (!(o.limits.hello_timeout > 0 && o.limits.hello_timeout <= 3600)) {
      throw po::error("--hello-timeout must be more than 0 and at most 3600 seconds");
    }

    if (vm.count("http")) {
      const auto http_port = portFlag(vm, "http", 0, "simserver");
      if (!http_port) return kExitUsage;
      o.http.emplace();
      o.http->port = *http_port;
      o.http->three_dir = vm["three-dir"].as<std::string>();
      if (vm.count("viewer-dir")) o.http->viewer_dir = vm["viewer-dir"].as<std::string>();
    }
    if (vm.count("record") && vm.count("replay")) {
      throw po::error("--record and --replay exclude each other");
    }
    if (vm.count("record")) {
      sim::RecordOptions record;
      record.path = vm["record"].as<std::string>();
      record.world_json = vm.count("world")
                              ? ConfigReader::loadFile(vm["world"].as<std::string>()).dump()
                              : std::string(sim::defaultWorldJson());
      for (int i = 1; i < argc; ++i) record.flags.emplace_back(argv[i]);
      o.simulation.record = std::move(record);
    }
    if (vm.count("replay")) o.replay = vm["replay"].as<std::string>();
    if (vm.count("teacher-token-file")) {
      o.simulation.teacher_token = readTokenFile(vm["teacher-token-file"].as<std::string>());
    } else {
      FW_LOG(kWarn, "simserver") << "the teacher role is open to any client: give "
                                    "--teacher-token-file to require a secret";
    }
    o.handle_signals = true;
    sim::Server server(spec, o);
    std::cout << "listening on " << server.address() << ":" << server.port() << std::endl;
    if (o.http) {
      std::cout << "viewer on http://" << server.address() << ":" << server.httpPort() << "/"
                << std::endl;
    }
    if (!o.replay.empty()) {
      FW_LOG(kInfo, "simserver") << "replaying " << o.replay << " at speed " << speed;
    } else {
      FW_LOG(kInfo, "simserver")
          << "world '" << spec.name << "' with " << spec.objects.size() << " objects, speed "
          << speed << (o.simulation.lockstep ? ", lockstep" : "") << ", seed " << o.simulation.seed
          << (o.simulation.record ? ", recording to " + o.simulation.record->path : std::string());
    }
    server.run();
    const sim::SimulationStats s = server.stats();
    FW_LOG(kInfo, "simserver") << "stopped after " << s.frames << " frames, " << s.sim_time
                               << " simulated s in " << s.wall_seconds << " wall s";
    if (vm.count("stats")) {
      nlohmann::json j = {{"frames", s.frames},
                          {"steps", s.steps},
                          {"sim_seconds", s.sim_time},
                          {"wall_seconds", s.wall_seconds},
                          {"realtime_factor", s.wall_seconds > 0 ? s.sim_time / s.wall_seconds : 0},
                          {"percepts_sent", s.percepts_sent},
                          {"percept_bytes", s.percept_bytes},
                          {"lockstep_timeouts", s.lockstep_timeouts},
                          {"clients_seen", s.clients_seen},
                          {"auth_refusals", s.auth_refusals},
                          {"step_failures", s.world.step_failures},
                          {"nonfinite_resets", s.world.nonfinite_resets},
                          {"strays_returned", s.world.strays_returned}};
      std::cout << j.dump() << std::endl;
    }
    return kExitOk;
  } catch (const ConfigError& e) {
    FW_LOG(kError, "simserver") << e.what();
    return kExitUsage;
  } catch (const po::error& e) {
    FW_LOG(kError, "simserver") << e.what();
    return kExitUsage;
  } catch (const std::exception& e) {
    FW_LOG(kError, "simserver") << e.what();
    return kExitFailure;
  }
}
