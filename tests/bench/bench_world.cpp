// bench-world: speed of the world server. Prints steps per second and the
// real-time factor of the real simserver process at --speed max for the
// default world and for worlds of 100 and 1000 objects, the same with one
// agent connected, and the size and encoding time of one percept frame.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "ServerProcess.h"
#include "common/Client.h"
#include "common/Framing.h"
#include "simserver/world/PerceptBuilder.h"
#include "simserver/world/World.h"
#include "simserver/world/WorldSpec.h"

using namespace fetchworld;
using Clock = std::chrono::steady_clock;

namespace {

// The default room, enlarged and filled with `count` objects in a grid, each
// dropped from a little height so that the run starts with real contacts.
std::string worldWithObjects(int count) {
  nlohmann::json w = nlohmann::json::parse(sim::defaultWorldJson());
  if (count <= static_cast<int>(w["objects"].size())) return w.dump();
  const int side = static_cast<int>(std::ceil(std::sqrt(count))) + 1;
  const double spacing = 1.0;
  const double half = side * spacing / 2 + 3;
  w["room"]["size"] = {2 * half, 2 * half};
  const char* shapes[] = {"box", "sphere", "cylinder"};
  for (int i = static_cast<int>(w["objects"].size()); i < count; ++i) {
    const int gx = i % side, gy = i / side;
    nlohmann::json o = {{"name", "thing" + std::to_string(i)},
                        {"shape", shapes[i % 3]},
                        {"mass", 0.5},
                        {"colour", {0.2 + 0.6 * (i % 5) / 4.0, 0.5, 0.3}},
                        {"position", {-half + 3 + gx * spacing, -half + 3 + gy * spacing, 0.6}}};
    if (i % 3 == 0) o["size"] = {0.3, 0.3, 0.3};
    if (i % 3 >= 1) o["radius"] = 0.12;
    if (i % 3 == 2) o["length"] = 0.3;
    w["objects"].push_back(o);
  }
  return w.dump();
}

std::string writeWorld(int count) {
  const std::string path = "/tmp/fetchworld-bench-world-" + std::to_string(getpid()) + "-" +
                           std::to_string(count) + ".json";
  std::ofstream(path) << worldWithObjects(count);
  return path;
}

nlohmann::json serverRun(const std::string& world, double seconds, bool with_agent, bool lockstep) {
  std::vector<std::string> args = {"--world", world,         "--speed",
                                   "max",     "--duration",  std::to_string(seconds),
                                   "--stats", "--log-level", "warn"};
  if (lockstep) args.push_back("--lockstep");
  if (with_agent) args.insert(args.end(), {"--wait-clients", "1"});
  test::ServerProcess server(args);
  if (with_agent) {
    Client agent;
    agent.connect("127.0.0.1", server.port());
    agent.hello(wire::ROLE_AGENT, "bench-agent");
    wire::Command wait;
    wait.mutable_wait();
    try {
      while (true) {
        auto e = agent.receive(std::chrono::milliseconds(10000));
        if (!e) break;
        if (e->has_percept() && lockstep) agent.send(wait);
      }
    } catch (const ClientError&) {
      // The server closed the connection at the end of its duration.
    }
  }
  server.waitForExit(600);
  const std::string out = server.readStdout();
  const auto brace = out.find('{');
  if (brace == std::string::npos) throw std::runtime_error("no stats from simserver: " + out);
  return nlohmann::json::parse(out.substr(brace));
}

struct FrameCost {
  std::size_t bytes = 0;
  std::size_t polygons = 0;
  double microseconds = 0;
};

// Builds and encodes the agent's polygon-vision percept, averaged over runs.
FrameCost perceptFrame(const std::string& world_path) {
  const sim::WorldSpec spec = sim::WorldSpec::load(world_path);
  sim::World world(spec, 1);
  for (int i = 0; i < 200; ++i) world.step();
  sim::PerceptBuilder builder(world);
  const int agent = world.findAvatar("dog");
  // Face the middle of the room so that the frame shows many objects.
  const Eigen::Vector3d me = world.avatarState(agent).position;
  world.turn(agent, std::atan2(-me.y(), -me.x()) - world.avatarYaw(agent), 1);
  for (int i = 0; i < 200; ++i) world.step();
  FrameCost cost;
  const int runs = 200;
  const auto start = Clock::now();
  for (int i = 0; i < runs; ++i) {
    wire::Envelope e;
    e.set_protocol_major(1);
    builder.addPolygonVision(agent, *e.mutable_percept());
    builder.addProprioception(agent, *e.mutable_percept());
    const std::string frame = encodeFrame(e);
    cost.bytes = frame.size();
    cost.polygons = static_cast<std::size_t>(e.percept().polygons_size());
  }
  cost.microseconds =
      std::chrono::duration<double, std::micro>(Clock::now() - start).count() / runs;
  return cost;
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 60.0;
  std::printf("bench-world: simserver at --speed max, %.0f simulated s per run, %ld cores\n",
              seconds, sysconf(_SC_NPROCESSORS_ONLN));
  std::printf("%-8s %-22s %14s %14s\n", "objects", "clients", "steps/s", "x real time");
  for (int count : {4, 100, 1000}) {
    const std::string path = writeWorld(count);
    struct Mode {
      const char* name;
      bool agent, lockstep;
    } modes[] = {{"none", false, false},
                 {"1 agent, free-running", true, false},
                 {"1 agent, lockstep", true, true}};
    for (const Mode& m : modes) {
      const nlohmann::json s =
          serverRun(path, count >= 1000 ? seconds / 4 : seconds, m.agent, m.lockstep);
      const double wall = s["wall_seconds"].get<double>();
      std::printf("%-8d %-22s %14.0f %14.1f\n", count, m.name, s["steps"].get<double>() / wall,
                  s["realtime_factor"].get<double>());
    }
    const FrameCost f = perceptFrame(path);
    std::printf("%-8d percept frame: %zu polygons, %zu bytes, %.1f us to build and encode\n", count,
                f.polygons, f.bytes, f.microseconds);
    std::remove(path.c_str());
  }
  return 0;
}
