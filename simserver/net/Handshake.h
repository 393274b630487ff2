#pragma once
// What every serving side (the Simulation, a Replay) checks of a Hello and
// sends back: errors and command replies as frames, through its Outbox.

#include <cstdint>
#include <optional>
#include <string>

#include "fetchworld.pb.h"
#include "simserver/net/Service.h"
#include "simserver/world/WorldSpec.h"

namespace fetchworld::sim {

inline constexpr std::size_t kMaxClientName = 128;  // bytes of a Hello's name

struct Refusal {
  wire::ErrorCode code;
  std::string message;
  bool fatal;
};
// A second Hello, another protocol major version, an over-long name; the
// checks of roles and slots are the caller's.
std::optional<Refusal> checkHello(const wire::Hello& hello, bool welcomed);
// A Hello for the teacher role without the server's token (none required
// when `token` is empty): a missing one and a wrong one told apart.
std::optional<Refusal> checkTeacherToken(const wire::Hello& hello, const std::string& token);

// An Error to `client` (fatal: the connection is closed after it).
void sendError(const Outbox& outbox, std::uint64_t client, std::uint64_t request_id,
               const Refusal& refusal);
// Who is welcomed: its session id, the avatar it controls (-1: none), whether it is the teacher.
struct Welcomed {
  std::uint64_t session = 0;
  int avatar = -1;
  bool teacher = false;
};
// What a client is told on joining `spec`'s world; no session or avatar for nullptr (a
// recording's).
wire::Welcome welcomeFor(const WorldSpec& spec, bool lockstep, const Welcomed* client);

void sendReply(const Outbox& outbox, std::uint64_t client, std::uint64_t request_id, bool accepted,
               wire::RejectCode code, const std::string& reason);

}  // namespace fetchworld::sim
