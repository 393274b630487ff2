#include "simserver/net/Handshake.h"

#include "common/Commands.h"
#include "common/Framing.h"
#include "common/TokenFile.h"
#include "common/Version.h"

namespace fetchworld::sim {

std::optional<Refusal> checkHello(const wire::Hello& hello, bool welcomed) {
  if (welcomed) return Refusal{wire::ERROR_BAD_HELLO, "Hello was already accepted", false};
  if (hello.protocol_major() != kProtocolMajor) {
    return Refusal{wire::ERROR_VERSION_MISMATCH,
                   "server speaks protocol " + std::to_string(kProtocolMajor) + "." +
                       std::to_string(kProtocolMinor) + ", client sent " +
                       std::to_string(hello.protocol_major()) + "." +
                       std::to_string(hello.protocol_minor()),
                   true};
  }
  if (hello.name().size() > kMaxClientName) {
    return Refusal{wire::ERROR_BAD_HELLO,
                   "name longer than " + std::to_string(kMaxClientName) + " bytes", true};
  }
  return std::nullopt;
}

std::optional<Refusal> checkTeacherToken(const wire::Hello& hello, const std::string& token) {
  if (hello.role() != wire::ROLE_TEACHER || token.empty() ||
      constantTimeEqual(hello.options().token(), token)) {
    return std::nullopt;
  }
  // Where a token comes from: a user's first question.
  const std::string where =
      ": the file of simserver's --teacher-token-file holds it (teacher-bot and scripted-demo "
      "take --token-file FILE; the page, ?token=)";
  return Refusal{wire::ERROR_UNAUTHORIZED,
                 hello.options().token().empty()
                     ? "the teacher role needs the server's token, and none was given" + where
                     : "the token given is not the server's" + where,
                 true};
}

void sendError(const Outbox& outbox, std::uint64_t client, std::uint64_t request_id,
               const Refusal& refusal) {
  wire::Error error;
  error.set_code(refusal.code);
  error.set_message(refusal.message);
  error.set_fatal(refusal.fatal);
  if (refusal.fatal) {
    outbox.fatal(client, error);
    return;
  }
  wire::Envelope envelope;
  envelope.set_protocol_major(kProtocolMajor);
  envelope.set_request_id(request_id);
  *envelope.mutable_error() = error;
  outbox.send(client, std::make_shared<const std::string>(encodeFrame(envelope)), false);
}

void sendReply(const Outbox& outbox, std::uint64_t client, std::uint64_t request_id, bool accepted,
               wire::RejectCode code, const std::string& reason) {
  wire::Envelope envelope;
  envelope.set_protocol_major(kProtocolMajor);
  envelope.set_request_id(request_id);
  wire::CommandReply* reply = envelope.mutable_reply();
  reply->set_accepted(accepted);
  reply->set_code(code);
  reply->set_reason(reason);
  outbox.send(client, std::make_shared<const std::string>(encodeFrame(envelope)), false);
}

wire::Welcome welcomeFor(const WorldSpec& spec, bool lockstep, const Welcomed* c) {
  wire::Welcome welcome;
  wire::Welcome* w = &welcome;
  if (c) w->set_session_id(c->session);
  w->set_protocol_major(kProtocolMajor);
  w->set_protocol_minor(kProtocolMinor);
  w->set_physics_step(spec.physics.step);
  w->set_percept_period(spec.physics.step * spec.stepsPerPercept());
  w->set_lockstep(lockstep);
  w->set_server_version(kVersion);
  if (c && c->avatar >= 0) w->set_avatar(spec.avatars[c->avatar].name);
  wire::WorldSummary* ws = w->mutable_world();
  ws->set_name(spec.name);
  ws->set_object_count(static_cast<std::uint32_t>(spec.objects.size()));
  ws->mutable_room_size()->set_x(spec.room.size.x());
  ws->mutable_room_size()->set_y(spec.room.size.y());
  ws->mutable_room_size()->set_z(spec.room.wall_height);
  for (const auto& a : spec.avatars) {
    wire::AvatarSummary* s = ws->add_avatars();
    s->set_name(a.name);
    s->set_role(a.role == AvatarRole::kAgent ? wire::ROLE_AGENT : wire::ROLE_TEACHER);
  }
  if (c && c->avatar >= 0) {
    for (const auto& a : commandNames(c->teacher)) ws->add_actions(a);
  }
  return welcome;
}

}  // namespace fetchworld::sim
