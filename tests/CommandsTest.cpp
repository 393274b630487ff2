// Tests common/Commands: the one table of the protocol's commands against the
// .proto's Command message, and the commands an agent can build from it.
#include <catch2/catch.hpp>

#include <set>
#include <string>

#include "common/Commands.h"

using namespace fetchworld;

TEST_CASE("every command of the proto has one row in the command table, and no more") {
  const auto* oneof = wire::Command::descriptor()->FindOneofByName("action");
  REQUIRE(oneof);
  CHECK(static_cast<std::size_t>(oneof->field_count()) == commandTable().size());
  std::set<std::string> names;
  for (int i = 0; i < oneof->field_count(); ++i) {
    const auto* field = oneof->field(i);
    const CommandInfo* info = findCommand(static_cast<wire::Command::ActionCase>(field->number()));
    REQUIRE(info);
    // The table's name is the field's, without the underscore of goto_ and throw_.
    std::string expected = field->name();
    if (expected.back() == '_') expected.pop_back();
    CHECK(info->name == expected);
    CHECK(findCommand(info->name) == info);
    names.insert(info->name);
  }
  CHECK(names.size() == commandTable().size());
  CHECK_FALSE(findCommand("fly"));
}

TEST_CASE("the role lists and the commands an agent builds come from the table") {
  const auto agent = commandNames(false), teacher = commandNames(true);
  CHECK(agent.size() == 11);
  CHECK(teacher.size() == 16);
  for (const auto& n : agent) CHECK_FALSE(findCommand(n)->teacher_only);
  const auto go = makeCommand(*findCommand("goto"), Eigen::Vector3d(1, 2, 3), 0);
  REQUIRE(go);
  CHECK(go->goto_().target().y() == 2);
  const auto turn = makeCommand(*findCommand("turn"), Eigen::Vector3d::Zero(), 0.5);
  REQUIRE(turn);
  CHECK(turn->turn().angle() == 0.5);
  const auto sit = makeCommand(*findCommand("sit"), Eigen::Vector3d::Zero(), 0);
  REQUIRE(sit);
  CHECK(sit->action_case() == wire::Command::kSit);
  CHECK_FALSE(makeCommand(*findCommand("say"), Eigen::Vector3d::Zero(), 0));
  CHECK_FALSE(makeCommand(*findCommand("throw"), Eigen::Vector3d::Zero(), 0));
}
