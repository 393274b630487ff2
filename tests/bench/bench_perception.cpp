// bench-perception: per-frame cost of the agent's perception on real polygon
// frames from the world server library: object recognition (clustering and
// tracking), and predicates plus mining, with 10, 100 and 1000 visible objects.
#include <chrono>
#include <cstdio>
#include <random>

#include <nlohmann/json.hpp>

#include "TestPaths.h"
#include "agent/events/EventStore.h"
#include "agent/mining/PatternMiner.h"
#include "agent/perception/ObjectRecognizer.h"
#include "agent/perception/PerceptualPredicates.h"
#include "simserver/world/PerceptBuilder.h"
#include "simserver/world/World.h"

using namespace fetchworld;
using Clock = std::chrono::steady_clock;

namespace {

// A room with `count` objects in a fan in front of the agent, all in view.
sim::WorldSpec fanWorld(int count) {
  nlohmann::json w = nlohmann::json::parse(sim::defaultWorldJson());
  w["objects"] = nlohmann::json::array();
  w["room"]["size"] = {40, 40};
  w["perception"]["occlusion"] = false;  // every object in view, so the count is exact
  w["perception"]["range"] = 30;
  const int rows = std::max(1, static_cast<int>(std::sqrt(count / 2.0)));
  const int per_row = (count + rows - 1) / rows;
  const char* shapes[] = {"box", "sphere", "cylinder"};
  for (int i = 0; i < count; ++i) {
    const int row = i / per_row, col = i % per_row;
    const double x = -17 + 2.0 + row * 0.6;
    const double y = (col - per_row / 2.0) * 0.4;
    nlohmann::json o = {{"name", "thing" + std::to_string(i)},
                        {"shape", shapes[i % 3]},
                        {"mass", 0.5},
                        {"colour", {(i % 7) / 7.0, (i % 11) / 11.0, (i % 13) / 13.0}},
                        {"position", {x, y, 0.15}}};
    if (i % 3 == 0) o["size"] = {0.2, 0.2, 0.2};
    if (i % 3 >= 1) o["radius"] = 0.1;
    if (i % 3 == 2) o["length"] = 0.2;
    w["objects"].push_back(o);
  }
  w["avatars"] = {{{"name", "dog"},
                   {"role", "agent"},
                   {"position", {-18.5, 0, 0.25}},
                   {"yaw", 0},
                   {"size", {0.8, 0.35, 0.5}}},
                  {{"name", "teacher"},
                   {"role", "teacher"},
                   {"position", {-18.5, 5, 0.9}},
                   {"size", {0.4, 0.5, 1.8}}}};
  return sim::WorldSpec::parse(w.dump(), "bench-perception");
}

}  // namespace

int main() {
  std::printf("bench-perception: real polygon frames, objects moving, a reward every 5 s\n");
  std::printf("%8s %10s %10s %16s %18s %14s\n", "objects", "visible", "polygons", "recognition ms",
              "predicates+mining ms", "events/s mined");
  for (int count : {10, 100, 1000}) {
    const sim::WorldSpec spec = fanWorld(count);
    sim::World world(spec, 1);
    sim::PerceptBuilder builder(world);
    const int dog = world.findAvatar("dog");
    agent::AtomSpace space;
    agent::EventStore events;
    agent::ObjectRecognizer recognizer(
        agent::PrototypeSet::load(FETCHWORLD_AGENT_DATA_DIR "/prototypes.json"));
    agent::PredicateEvaluator predicates(
        agent::PredicateSet::load(FETCHWORLD_AGENT_DATA_DIR "/predicates.json"), space, events);
    agent::MinerOptions mo = agent::MinerOptions::load(FETCHWORLD_AGENT_DATA_DIR "/miner.json");
    mo.antecedents.push_back("moving");
    agent::PatternMiner miner(space, events, mo);
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> unit(-1, 1);
    const int frames = count >= 1000 ? 100 : 300;
    double recognition = 0, mining = 0;
    std::size_t visible = 0, polygons = 0;
    for (int f = 0; f < frames; ++f) {
      // Nudge a tenth of the objects so that things move and come to rest.
      for (int i = 0; i < count; i += 10) {
        const int o = (i + f) % count;
        if (world.holder(o) < 0) {
          world.setObjectMotion(o, world.objectState(o).position,
                                Eigen::Vector3d(unit(rng), unit(rng), 0.5));
        }
      }
      world.advancePercept();
      wire::Percept p;
      p.set_time(world.time());
      builder.addPolygonVision(dog, p);
      builder.addProprioception(dog, p);
      if (f % 50 == 49) p.add_rewards()->set_value(1.0);
      polygons += static_cast<std::size_t>(p.polygons_size());
      const auto t0 = Clock::now();
      recognizer.update(p);
      const auto t1 = Clock::now();
      predicates.update(p, recognizer);
      miner.advance(p.time());
      events.forget(p.time());
      const auto t2 = Clock::now();
      recognition += std::chrono::duration<double, std::milli>(t1 - t0).count();
      mining += std::chrono::duration<double, std::milli>(t2 - t1).count();
      visible += recognizer.visible().size();
    }
    std::printf("%8d %10.0f %10.0f %16.3f %18.3f %14.0f\n", count,
                static_cast<double>(visible) / frames, static_cast<double>(polygons) / frames,
                recognition / frames, mining / frames,
                static_cast<double>(miner.stats().events) / (mining / 1000.0));
  }
  return 0;
}
