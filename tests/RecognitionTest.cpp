// Tests agent/perception/ObjectRecognizer on frames the real world server's
// default world produces (the simserver library, no sockets).
#include <catch2/catch.hpp>

#include <set>

#include "TestPaths.h"
#include "agent/events/EventStore.h"
#include "agent/perception/ObjectRecognizer.h"
#include "agent/perception/PerceptualPredicates.h"
#include "common/PolygonClusters.h"
#include "common/WireGeometry.h"
#include "simserver/world/PerceptBuilder.h"
#include "simserver/world/WireConversion.h"
#include "simserver/world/World.h"

using namespace fetchworld;
using Eigen::Vector3d;

namespace {
// The default world as the server builds it, seen by its agent avatar.
struct DefaultRoom {
  sim::WorldSpec spec = sim::WorldSpec::defaultWorld();
  sim::World world{spec, 1};
  sim::PerceptBuilder builder{world};
  int dog = world.findAvatar("dog");
};

// The agent avatar's percept of the current frame.
wire::Percept frame(sim::World& world, const sim::PerceptBuilder& builder, int agent) {
  wire::Percept p;
  p.set_time(world.time());
  builder.addPolygonVision(agent, p);
  builder.addProprioception(agent, p);
  return p;
}

agent::PrototypeSet prototypes() {
  return agent::PrototypeSet::load(FETCHWORLD_AGENT_DATA_DIR "/prototypes.json");
}

// How many objects and avatars the agent can see, from the server's own knowledge.
int visibleBodies(const wire::Percept& p) {
  std::set<std::tuple<float, float, float>> colours;
  for (const auto& poly : p.polygons()) {
    colours.insert({poly.colour().r(), poly.colour().g(), poly.colour().b()});
  }
  return static_cast<int>(colours.size());
}

// Turns the agent towards a point, stepping the world until it faces it.
void face(sim::World& world, int agent, const Vector3d& point) {
  const Vector3d me = world.avatarState(agent).position;
  const double want = std::atan2(point.y() - me.y(), point.x() - me.x());
  double turn = want - world.avatarYaw(agent);
  while (turn > M_PI) turn -= 2 * M_PI;
  while (turn < -M_PI) turn += 2 * M_PI;
  world.turn(agent, turn, 1);
  for (int i = 0; i < 150; ++i) world.step();
}
}  // namespace

TEST_CASE("recognition finds the visible objects of the default world and their kinds") {
  DefaultRoom room;
  sim::World& world = room.world;
  const sim::PerceptBuilder& builder = room.builder;
  const int dog = room.dog;
  agent::ObjectRecognizer recognizer(prototypes());
  face(world, dog, Vector3d(-2.6, 0, 0));  // the teacher and the ball at its feet
  wire::Percept p = frame(world, builder, dog);
  recognizer.update(p);
  // Floor and walls are the room, not objects.
  const int bodies = visibleBodies(p) - 2;
  CHECK(static_cast<int>(recognizer.visible().size()) == bodies);
  std::multiset<std::string> kinds;
  for (const auto* o : recognizer.visible()) kinds.insert(o->kind);
  INFO("kinds seen: " << [&] {
    std::string s;
    for (const auto* o : recognizer.visible())
      s += o->name + " r=" + std::to_string(o->features.roundness) +
           " f=" + std::to_string(o->features.facets) + " s=" + std::to_string(o->features.size) +
           " h=" + std::to_string(o->features.height) + "; ";
    return s;
  }());
  CHECK(kinds.count("ball") == 1);
  CHECK(kinds.count("person") == 1);

  // Everything else in the room, seen from the middle facing each way.
  world.resetEpisode(-1);
  std::set<std::string> all_kinds;
  for (double angle : {0.0, 1.57, 3.14, -1.57}) {
    face(world, dog,
         world.avatarState(dog).position + Vector3d(std::cos(angle), std::sin(angle), 0));
    recognizer.update(frame(world, builder, dog));
    for (const auto* o : recognizer.visible()) all_kinds.insert(o->kind);
  }
  CHECK(all_kinds.count("block") == 1);
  CHECK(all_kinds.count("crate") == 1);
  CHECK(all_kinds.count("can") == 1);
  CHECK(all_kinds.count("thing") == 0);
}

TEST_CASE("a thrown, bouncing ball stays one object") {
  DefaultRoom room;
  sim::World& world = room.world;
  const sim::PerceptBuilder& builder = room.builder;
  const int dog = room.dog;
  const int teacher = world.findAvatar("teacher");
  const int ball = world.findObject("ball");
  // Stand back and watch the teacher throw along +x.
  world.setObjectMotion(ball, Vector3d(-2.3, 0, 0.1), Vector3d::Zero());
  agent::ObjectRecognizer recognizer(prototypes());
  face(world, dog, Vector3d(0, 0, 0));
  world.goTo(dog, Vector3d(-2, 3.5, 0), 0, 2);
  for (int i = 0; i < 300; ++i) world.step();
  face(world, dog, Vector3d(0, 0, 0));
  recognizer.update(frame(world, builder, dog));
  REQUIRE(world.throwObject(teacher, "ball", Vector3d(1, 0, 0.6), 5.0, 3).accepted());
  std::set<std::string> names;
  int frames_seen = 0, bounces = 0;
  double last_vz = 0, fastest = 0;
  for (int f = 0; f < 40; ++f) {
    world.advancePercept();
    recognizer.update(frame(world, builder, dog));
    const double vz = world.objectState(ball).velocity.z();
    if (last_vz < -0.5 && vz > 0.5) ++bounces;
    last_vz = vz;
    for (const auto* o : recognizer.visible()) {
      if (o->kind == "ball") {
        names.insert(o->name);
        ++frames_seen;
        fastest = std::max(fastest, o->velocity.norm());
        CHECK((o->position - world.objectState(ball).position).norm() < 0.15);
      }
    }
  }
  CHECK(bounces >= 1);
  CHECK(frames_seen > 30);
  CHECK(names.size() == 1);
  CHECK(fastest > 2.0);  // seen to move: thrown at 5 m/s
}

TEST_CASE("a crate walked up to is not seen to move as more of it comes into view") {
  DefaultRoom room;
  sim::World& world = room.world;
  const int crate = world.findObject("crate");
  REQUIRE(crate >= 0);
  agent::ObjectRecognizer recognizer(prototypes());
  const Vector3d at = world.objectState(crate).position;
  face(world, room.dog, at);
  REQUIRE(world.goTo(room.dog, at, 0, 2).accepted());
  double fastest = 0;
  int frames_seen = 0;
  for (int f = 0; f < 100; ++f) {
    world.advancePercept();
    recognizer.update(frame(world, room.builder, room.dog));
    for (const auto* o : recognizer.visible()) {
      if (o->kind != "crate") continue;
      ++frames_seen;
      fastest = std::max(fastest, o->velocity.norm());
    }
  }
  CHECK(frames_seen > 20);
  CHECK((world.objectState(crate).position - at).norm() < 0.01);  // it did not move
  CHECK(fastest < 0.3);  // the agent's "moving" (perception/Attention's kMovingSpeed)
}

TEST_CASE("an object out of sight for a while keeps its identity") {
  DefaultRoom room;
  sim::World& world = room.world;
  const sim::PerceptBuilder& builder = room.builder;
  const int dog = room.dog;
  agent::ObjectRecognizer recognizer(prototypes());
  face(world, dog, Vector3d(-2.6, 0, 0));
  recognizer.update(frame(world, builder, dog));
  const agent::PerceivedObject* before = nullptr;
  for (const auto* o : recognizer.visible()) {
    if (o->kind == "ball") before = o;
  }
  REQUIRE(before);
  const std::string name = before->name;
  const std::size_t count = recognizer.objects().size();
  // Turn away for two seconds, then back.
  face(world, dog, Vector3d(4, 1.5, 0));
  for (int f = 0; f < 20; ++f) {
    world.advancePercept();
    recognizer.update(frame(world, builder, dog));
  }
  CHECK(recognizer.find(name) != nullptr);
  CHECK_FALSE(recognizer.find(name)->visible);
  face(world, dog, Vector3d(-2.6, 0, 0));
  recognizer.update(frame(world, builder, dog));
  const agent::PerceivedObject* after = recognizer.find(name);
  REQUIRE(after);
  CHECK(after->visible);
  // Looking the other way showed new objects, but the ball is not one of them.
  int balls = 0;
  for (const auto& o : recognizer.objects()) balls += o.kind == "ball";
  CHECK(balls == 1);
  CHECK(recognizer.objects().size() >= count);
}

TEST_CASE("the held object is the one at the hand") {
  DefaultRoom room;
  sim::World& world = room.world;
  const sim::PerceptBuilder& builder = room.builder;
  const int dog = room.dog;
  const int ball = world.findObject("ball");
  world.setObjectMotion(ball, world.avatarState(dog).position + Vector3d(0, -0.6, -0.15),
                        Vector3d::Zero());
  for (int i = 0; i < 30; ++i) world.step();
  REQUIRE(world.lift(dog, world.objectState(ball).position, 1).accepted());
  world.step();
  agent::ObjectRecognizer recognizer(prototypes());
  recognizer.update(frame(world, builder, dog));
  REQUIRE(recognizer.held() != nullptr);
  CHECK(recognizer.held()->kind == "ball");
}

TEST_CASE("prototype files with mistakes name the file and the field") {
  CHECK_THROWS_WITH(
      agent::PrototypeSet::parse(R"({"prototypes": [{"kind": "x", "size": [2, 1]}]})", "p.json"),
      "p.json: prototypes[0].size: expected [low, high] with low <= high");
  CHECK_THROWS_WITH(agent::PrototypeSet::parse(R"({"prototypes": []})", "p.json"),
                    "p.json: prototypes: expected at least one prototype");
  CHECK_THROWS_WITH(agent::PrototypeSet::parse(R"({"prototypes": [{"knd": "x"}]})", "p.json"),
                    "p.json: prototypes[0].knd: unknown field");
}

TEST_CASE("identity is kept through a short occlusion") {
  DefaultRoom room;
  sim::World& world = room.world;
  const sim::PerceptBuilder& builder = room.builder;
  const int dog = room.dog;
  const int ball = world.findObject("ball");
  const int crate = world.findObject("crate");
  // The ball 2.5 m in front of the dog, then the crate slides in between.
  const Vector3d me = world.avatarState(dog).position;
  world.setObjectMotion(ball, me + Vector3d(0, -2.5, -0.15), Vector3d::Zero());
  for (int i = 0; i < 20; ++i) world.step();
  agent::ObjectRecognizer recognizer(prototypes());
  recognizer.update(frame(world, builder, dog));
  std::string name;
  for (const auto* o : recognizer.visible()) {
    if (o->kind == "ball") name = o->name;
  }
  REQUIRE_FALSE(name.empty());
  world.setObjectMotion(crate, me + Vector3d(0, -1.3, 0.0), Vector3d::Zero());
  for (int f = 0; f < 10; ++f) {
    world.advancePercept();
    const wire::Percept p = frame(world, builder, dog);
    recognizer.update(p);
    CHECK_FALSE(recognizer.find(name)->visible);  // hidden behind the crate
  }
  world.setObjectMotion(crate, Vector3d(2, 3, 0.25), Vector3d::Zero());
  world.advancePercept();
  recognizer.update(frame(world, builder, dog));
  REQUIRE(recognizer.find(name));
  CHECK(recognizer.find(name)->visible);
  int balls = 0;
  for (const auto& o : recognizer.objects()) balls += o.kind == "ball";
  CHECK(balls == 1);
}

TEST_CASE("perceptual predicates turn frames into events on the timeline") {
  using namespace fetchworld::agent;
  DefaultRoom room;
  sim::World& world = room.world;
  const sim::PerceptBuilder& builder = room.builder;
  const int dog = room.dog;
  const int teacher = world.findAvatar("teacher");
  const int ball = world.findObject("ball");
  AtomSpace space;
  EventStore events;
  ObjectRecognizer recognizer(prototypes());
  PredicateEvaluator predicates(PredicateSet::load(FETCHWORLD_AGENT_DATA_DIR "/predicates.json"),
                                space, events);
  auto tick = [&] {
    world.advancePercept();
    wire::Percept p = frame(world, builder, dog);
    const sim::AvatarInbox inbox = world.takeInbox(dog);
    for (const auto& s : inbox.statuses) *p.add_statuses() = sim::toWire(s);
    for (const auto& r : inbox.rewards) *p.add_rewards() = sim::toWire(r);
    for (const auto& h : inbox.heard) *p.add_heard() = sim::toWire(h);
    recognizer.update(p);
    predicates.update(p, recognizer);
  };
  world.setObjectMotion(ball, world.avatarState(dog).position + Vector3d(0, -2, -0.15),
                        Vector3d::Zero());
  tick();
  const PerceivedObject* seen = nullptr;
  for (const auto* o : recognizer.visible()) {
    if (o->kind == "ball") seen = o;
  }
  REQUIRE(seen);
  const std::string ball_name = seen->name;
  const Handle ball_node = space.findNode(AtomType::kConceptNode, ball_name);
  REQUIRE(ball_node);
  CHECK(space.findLink(AtomType::kInheritanceLink,
                       {ball_node, space.findNode(AtomType::kConceptNode, "ball")}));
  // goto the ball: try (persistent while it runs), then done.
  const Handle go = space.addLink(
      AtomType::kExecutionLink, {space.addNode(AtomType::kGroundedSchemaNode, "goto"), ball_node});
  world.goTo(dog, world.objectState(ball).position, 0, 7);
  predicates.actionSent(7, go, world.time());
  const Handle doing = predicates.evaluation("try", {go});
  CHECK(events.isOpen(doing));
  for (int i = 0; i < 60 && events.isOpen(doing); ++i) tick();
  CHECK_FALSE(events.isOpen(doing));
  CHECK(events.latest(predicates.evaluation("done", {go})));
  const Handle me = space.findNode(AtomType::kConceptNode, "me");
  CHECK(events.isOpen(predicates.evaluation("near", {me, ball_node})));
  // Lift: holding starts; a reward and a word arrive as instants.
  REQUIRE(world.lift(dog, world.objectState(ball).position, 8).accepted());
  world.reward(teacher, "dog", 1.0);
  world.say(teacher, "fetch", 9);
  tick();
  CHECK(events.isOpen(predicates.evaluation("holding", {ball_node})));
  CHECK(events.latest(predicates.evaluation("Reward", {})));
  CHECK(events.latest(predicates.evaluation("TeacherSay", {predicates.objectNode("fetch")})));
  REQUIRE(world.drop(dog, 10).accepted());
  tick();
  CHECK_FALSE(events.isOpen(predicates.evaluation("holding", {ball_node})));
  // The word heard last holds, as a state, until another word is heard.
  const Handle told_fetch = predicates.evaluation("Told", {predicates.objectNode("fetch")});
  CHECK(events.isOpen(told_fetch));
  for (int i = 0; i < 20; ++i) tick();
  CHECK(events.isOpen(told_fetch));
  world.say(teacher, "sit", 11);
  tick();
  CHECK_FALSE(events.isOpen(told_fetch));
  const Handle told_sit = predicates.evaluation("Told", {predicates.objectNode("sit")});
  CHECK(events.isOpen(told_sit));
  // ...or until the episode is over.
  world.advancePercept();
  wire::Percept reset = frame(world, builder, dog);
  reset.set_episode_reset(true);
  recognizer.update(reset);
  predicates.update(reset, recognizer);
  CHECK_FALSE(events.isOpen(told_sit));
}

TEST_CASE("near at two distances: each predicate holds within its own") {
  using namespace fetchworld::agent;
  DefaultRoom room;
  sim::World& world = room.world;
  const int ball = world.findObject("ball");
  AtomSpace space;
  EventStore events;
  ObjectRecognizer recognizer(prototypes());
  PredicateEvaluator predicates(PredicateSet::parse(R"({"predicates": [
        {"name": "near", "source": "near_self", "distance": 1.2},
        {"name": "close", "source": "near_self", "distance": 0.8}]})",
                                                    "two-near.json"),
                                space, events);
  const Vector3d dog = world.avatarState(room.dog).position;
  const double yaw = world.avatarYaw(room.dog);
  const Vector3d ahead(std::cos(yaw), std::sin(yaw), 0);
  auto seeAt = [&](double distance) {
    world.setObjectMotion(ball, Vector3d(dog.x(), dog.y(), 0.1) + distance * ahead,
                          Vector3d::Zero());
    world.advancePercept();
    wire::Percept p = frame(world, room.builder, room.dog);
    recognizer.update(p);
    predicates.update(p, recognizer);
    const PerceivedObject* seen = nullptr;
    for (const auto* o : recognizer.visible()) {
      if (o->kind == "ball") seen = o;
    }
    REQUIRE(seen);
    return seen->name;
  };
  const std::string name = seeAt(1.0);
  const Handle me = space.findNode(AtomType::kConceptNode, "me");
  const Handle it = space.findNode(AtomType::kConceptNode, name);
  CHECK(events.isOpen(predicates.evaluation("near", {me, it})));
  CHECK_FALSE(events.isOpen(predicates.evaluation("close", {me, it})));
  seeAt(0.6);
  CHECK(events.isOpen(predicates.evaluation("near", {me, it})));
  CHECK(events.isOpen(predicates.evaluation("close", {me, it})));
  seeAt(2.0);
  CHECK_FALSE(events.isOpen(predicates.evaluation("near", {me, it})));
  CHECK_FALSE(events.isOpen(predicates.evaluation("close", {me, it})));
}

TEST_CASE("predicate files with mistakes name the file and the field") {
  using fetchworld::agent::PredicateSet;
  CHECK_THROWS_WITH(
      PredicateSet::parse(R"({"predicates": [{"name": "x", "source": "smell"}]})", "q.json"),
      Catch::StartsWith(
          "q.json: predicates[0].source: expected near_self, near_objects, carried, holding"));
  CHECK_THROWS_WITH(
      PredicateSet::parse(
          R"({"predicates": [{"name": "a", "source": "reward"}, {"name": "b", "source": "reward"}]})",
          "q.json"),
      "q.json: predicates[1].source: 'reward' is already grounded by another predicate");
  // Nearness may come at several distances, each under its own name.
  const PredicateSet two = PredicateSet::parse(
      R"({"predicates": [{"name": "near", "source": "near_self", "distance": 1.2},
                         {"name": "close", "source": "near_self", "distance": 0.8}]})",
      "q.json");
  CHECK(two.predicates.size() == 2);
  CHECK_THROWS_WITH(PredicateSet::parse(
                        R"({"predicates": [{"name": "near", "source": "near_self", "distance": 1.2},
                             {"name": "near", "source": "near_self", "distance": 0.8}]})",
                        "q.json"),
                    "q.json: predicates[1].name: 'near' is defined twice");
}

namespace {
// A red ball and a red block of the same colour before the dog, who faces +x.
struct SameColourRoom {
  sim::WorldSpec spec = sim::WorldSpec::parse(R"J({
    "name": "same-colour",
    "objects": [
      { "name": "ball", "shape": "sphere", "radius": 0.12, "mass": 0.2,
        "colour": [0.9, 0.1, 0.1], "liftable": true, "position": [2, 0.4, 0.12] },
      { "name": "block", "shape": "box", "size": [0.25, 0.25, 0.25], "mass": 0.5,
        "colour": [0.9, 0.1, 0.1], "liftable": true, "position": [2, -0.4, 0.125] }
    ],
    "avatars": [
      { "name": "teacher", "role": "teacher", "position": [-5, 3, 0.9], "size": [0.4, 0.5, 1.8] },
      { "name": "dog", "role": "agent", "position": [0, 0, 0.25], "yaw": 0,
        "size": [0.8, 0.35, 0.5] }
    ]
  })J",
                                              "same-colour.json");
  sim::World world{spec, 1};
  sim::PerceptBuilder builder{world};
  int dog = world.findAvatar("dog");
  int ball = world.findObject("ball");
  int block = world.findObject("block");
  agent::ObjectRecognizer recognizer{prototypes()};

  void look() {
    world.advancePercept();
    recognizer.update(frame(world, builder, dog));
  }
  void put(int object, const Vector3d& at) { world.setObjectMotion(object, at, Vector3d::Zero()); }
  // The name of the remembered object nearest `at`, and its kind.
  std::pair<std::string, std::string> nearest(const Vector3d& at) const {
    const agent::PerceivedObject* best = nullptr;
    for (const auto& o : recognizer.objects()) {
      if (!best || (o.position - at).norm() < (best->position - at).norm()) best = &o;
    }
    return best ? std::pair(best->name, best->kind) : std::pair<std::string, std::string>();
  }
  // The red ones remembered: no more than there are.
  int redOnes() const {
    int n = 0;
    for (const auto& o : recognizer.objects()) n += o.features.colour.x() > 0.8f;
    return n;
  }
};
}  // namespace

TEST_CASE("objects of one colour told apart by shape keep their own names") {
  SameColourRoom room;
  room.look();
  const auto [ball, ball_kind] = room.nearest(room.world.objectState(room.ball).position);
  const auto [block, block_kind] = room.nearest(room.world.objectState(room.block).position);
  REQUIRE(ball_kind == "ball");
  REQUIRE(block_kind == "block");
  REQUIRE(ball != block);
  auto stillTheirOwn = [&] {
    CHECK(room.nearest(room.world.objectState(room.ball).position).first == ball);
    CHECK(room.nearest(room.world.objectState(room.block).position).first == block);
    CHECK(room.recognizer.find(ball)->kind == "ball");
    CHECK(room.recognizer.find(block)->kind == "block");
  };

  SECTION("side by side, then touching") {
    for (double gap = 0.8; gap >= 0.25; gap -= 0.05) {
      room.put(room.ball, {2, gap / 2 + 0.02, 0.12});
      room.put(room.block, {2, -gap / 2 + 0.02, 0.125});
      room.look();
      stillTheirOwn();
    }
    CHECK(room.redOnes() == 2);
  }
  SECTION("passing each other, one hiding the other on the way") {
    // The ball rolls across in front of the block, hiding it for a while.
    for (double y = 0.4; y >= -0.8; y -= 0.05) {
      room.put(room.ball, {1.4, y, 0.12});
      room.put(room.block, {2, -0.4, 0.125});
      room.look();
    }
    stillTheirOwn();
    CHECK(room.redOnes() == 2);
  }
  SECTION("swapped places while out of sight") {
    face(room.world, room.dog, Vector3d(-3, 0, 0));
    room.put(room.ball, {2, -0.4, 0.12});
    room.put(room.block, {2, 0.4, 0.125});
    for (int f = 0; f < 10; ++f) room.look();
    face(room.world, room.dog, Vector3d(2, 0, 0));
    room.look();
    // Each is the one of its own shape, wherever it turned up.
    stillTheirOwn();
    CHECK(room.redOnes() == 2);
  }
}

namespace {
// The agent's perception of the default room, frame by frame, with the
// shipped predicates.
struct Perceiving {
  DefaultRoom& room;
  agent::AtomSpace space;
  agent::EventStore events;
  agent::ObjectRecognizer recognizer{prototypes()};
  agent::PredicateSet set = agent::PredicateSet::load(FETCHWORLD_AGENT_DATA_DIR "/predicates.json");
  agent::PredicateEvaluator predicates{set, space, events};
  explicit Perceiving(DefaultRoom& r) : room(r) {}
  void tick(bool new_episode = false) {
    room.world.advancePercept();
    wire::Percept p = frame(room.world, room.builder, room.dog);
    p.set_episode_reset(new_episode);
    recognizer.update(p);
    predicates.update(p, recognizer);
  }
  // The node of the object recognized within `within` of `at` on the floor (none: none there).
  agent::Handle nodeAt(const Vector3d& at, double within) {
    for (const auto& o : recognizer.objects()) {
      if ((o.position - at).head<2>().norm() < within) return predicates.objectNode(o.name);
    }
    return agent::Handle();
  }
};
}  // namespace

TEST_CASE("what the agent handled lies by another thing until it is taken away") {
  using namespace fetchworld::agent;
  DefaultRoom room;
  sim::World& world = room.world;
  const int dog = room.dog;
  const int ball = world.findObject("ball");
  const int block = world.findObject("block");
  const int crate = world.findObject("crate");
  Perceiving mind(room);
  EventStore& events = mind.events;
  PredicateEvaluator& predicates = mind.predicates;
  const PredicateDefinition* by = mind.set.bySource(PredicateSource::kNearObjects);
  REQUIRE(by);
  auto tick = [&] { mind.tick(); };
  auto named = [&](int object) { return mind.nodeAt(world.objectState(object).position, 0.3); };
  // The crate before the dog, and the block touching it: neither was handled.
  const Vector3d me = world.avatarState(dog).position;
  world.setObjectMotion(crate, me + Vector3d(0, -2.2, 0), Vector3d::Zero());
  world.setObjectMotion(block, me + Vector3d(0.45, -2.2, -0.15), Vector3d::Zero());
  world.setObjectMotion(ball, me + Vector3d(0, -0.6, -0.15), Vector3d::Zero());
  for (int i = 0; i < 30; ++i) world.step();
  tick();
  auto relation = [&](int a, int b) {
    return predicates.evaluation(by->name, {named(a), named(b)});
  };
  CHECK_FALSE(events.latest(relation(block, crate)));
  // Lifted and put down by the crate's other side: it lies by the crate (the
  // smaller thing by the larger), not by the block beyond it.
  REQUIRE(world.lift(dog, world.objectState(ball).position, 1).accepted());
  tick();
  REQUIRE(world.drop(dog, 2).accepted());
  tick();
  world.setObjectMotion(ball, me + Vector3d(-0.42, -2.2, -0.15), Vector3d::Zero());
  for (int i = 0; i < 5; ++i) tick();
  const Handle ball_by_crate = relation(ball, crate);
  CHECK(events.isOpen(ball_by_crate));
  CHECK_FALSE(events.latest(relation(ball, block)));
  CHECK_FALSE(events.latest(relation(block, crate)));
  // It stays by it long after it drew attention, until it is taken away.
  for (int i = 0; i < 150; ++i) tick();
  CHECK(events.isOpen(ball_by_crate));
  world.setObjectMotion(ball, me + Vector3d(-1, -2.2, -0.15), Vector3d::Zero());
  for (int i = 0; i < 3; ++i) tick();
  CHECK_FALSE(events.isOpen(ball_by_crate));
  // Handled a moment ago, then a new episode sets the world anew: the ball
  // put back by the block is not something the agent did.
  world.setObjectMotion(ball, me + Vector3d(0, -0.6, -0.15), Vector3d::Zero());
  for (int i = 0; i < 3; ++i) tick();
  REQUIRE(world.lift(dog, world.objectState(ball).position, 1).accepted());
  tick();
  REQUIRE(world.drop(dog, 2).accepted());
  world.setObjectMotion(ball, me + Vector3d(-0.42, -2.2, -0.15), Vector3d::Zero());
  for (int i = 0; i < 5; ++i) tick();
  CHECK(events.isOpen(ball_by_crate));
  world.setObjectMotion(block, me + Vector3d(1.5, -1.5, -0.15), Vector3d::Zero());
  world.setObjectMotion(ball, me + Vector3d(1.5, -1.2, -0.15), Vector3d::Zero());
  mind.tick(true);
  for (int i = 0; i < 5; ++i) tick();
  CHECK_FALSE(events.isOpen(ball_by_crate));
  CHECK_FALSE(events.latest(relation(ball, block)));
}

TEST_CASE("a relation predicate states its distance, and only it has an attention time") {
  using agent::PredicateSet;
  CHECK_THROWS_WITH(PredicateSet::parse(
                        R"({"predicates": [{"name": "by", "source": "near_objects"}]})", "p.json"),
                    "p.json: predicates[0].distance: missing (required)");
  CHECK_THROWS_WITH(
      PredicateSet::parse(
          R"({"predicates": [{"name": "near", "source": "near_self", "distance": 1, "attention": 3}]})",
          "p.json"),
      "p.json: predicates[0].attention: only a near_objects predicate has an attention time");
  CHECK_THROWS_WITH(PredicateSet::parse(R"({"predicates": [{"name": "by", "source": "near_objects",
                                            "distance": 0.5, "attention": 0}]})",
                                        "p.json"),
                    "p.json: predicates[0].attention: expected seconds > 0");
  const PredicateSet two = PredicateSet::parse(
      R"({"predicates": [{"name": "by", "source": "near_objects", "distance": 0.5},
                         {"name": "touching", "source": "near_objects", "distance": 0.05, "attention": 4}]})",
      "p.json");
  REQUIRE(two.predicates.size() == 2);
  CHECK(two.predicates[1].relation.distance == 0.05);
  CHECK(two.predicates[1].relation.attention_seconds == 4);
}

TEST_CASE("another body carrying a thing: picked up, carried about, put down") {
  using namespace fetchworld::agent;
  DefaultRoom room;
  sim::World& world = room.world;
  const int dog = room.dog;
  const int teacher = world.findAvatar("teacher");
  const int ball = world.findObject("ball");
  const int crate = world.findObject("crate");
  Perceiving mind(room);
  EventStore& events = mind.events;
  PredicateEvaluator& predicates = mind.predicates;
  const PredicateDefinition* carrying = mind.set.bySource(PredicateSource::kCarried);
  REQUIRE(carrying);
  auto tick = [&] { mind.tick(); };
  // The dog faces the teacher; the ball lies before the teacher, the crate beside it.
  const Vector3d t = world.avatarState(teacher).position;
  world.setObjectMotion(ball, t + Vector3d(0.5, 0, -0.8), Vector3d::Zero());
  world.setObjectMotion(crate, t + Vector3d(0.3, -1.2, -0.65), Vector3d::Zero());
  face(world, dog, t);
  tick();
  auto nodeAt = [&](const Vector3d& at) { return mind.nodeAt(at, 0.35); };
  const Handle person = nodeAt(t), ball_node = nodeAt(world.objectState(ball).position);
  REQUIRE(person);
  REQUIRE(ball_node);
  const Handle carried = predicates.evaluation(carrying->name, {person, ball_node});
  // Lying on the floor before it, the ball is not carried.
  for (int i = 0; i < 3; ++i) tick();
  CHECK_FALSE(events.latest(carried));
  REQUIRE(world.lift(teacher, world.objectState(ball).position, 1).accepted());
  for (int i = 0; i < 3; ++i) tick();
  CHECK(events.isOpen(carried));
  // Carried while the teacher walks, and put down.
  REQUIRE(world.goTo(teacher, t + Vector3d(0, 1.5, 0), 0, 2).accepted());
  for (int i = 0; i < 10; ++i) tick();
  CHECK(events.isOpen(carried));
  REQUIRE(world.drop(teacher, 3).accepted());
  for (int i = 0; i < 10; ++i) tick();
  CHECK_FALSE(events.isOpen(carried));
  CHECK(events.latest(carried));
  // A thing lying on top of another is not carried by it.
  world.setObjectMotion(ball, world.objectState(crate).position + Vector3d(0, 0, 0.36),
                        Vector3d::Zero());
  for (int i = 0; i < 10; ++i) tick();
  const Handle crate_node = nodeAt(world.objectState(crate).position);
  REQUIRE(crate_node);
  CHECK_FALSE(events.latest(predicates.evaluation(carrying->name, {crate_node, ball_node})));
}

TEST_CASE(
    "a percept in the form before protocol 1.4, corners as messages, is recognised the same") {
  // Recordings and older servers send each corner as a Vec3 of its own.
  DefaultRoom room;
  const wire::Percept packed = frame(room.world, room.builder, room.dog);
  wire::Percept old = packed;
  for (auto& poly : *old.mutable_polygons()) {
    for (int k = 0; k < cornerCount(poly); ++k) setVec3(poly.add_corners(), corner(poly, k));
    poly.clear_corner_xyz();
  }
  REQUIRE(old.polygons_size() > 0);
  CHECK(old.polygons(0).corner_xyz_size() == 0);
  CHECK(old.polygons(0).corners_size() >= 3);
  const auto a = clusterPolygons(packed), b = clusterPolygons(old);
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].polygons == b[i].polygons);
    CHECK((a[i].centroid - b[i].centroid).norm() == 0);
    CHECK(a[i].area == Approx(b[i].area));
  }
  agent::ObjectRecognizer x(prototypes()), y(prototypes());
  x.update(packed);
  y.update(old);
  REQUIRE(x.visible().size() == y.visible().size());
  for (std::size_t i = 0; i < x.visible().size(); ++i) {
    CHECK(x.visible()[i]->name == y.visible()[i]->name);
  }
}
