#pragma once
// The simulation thread's side of the server: it owns the World (and so every
// ODE call), the table of client sessions and the frame loop with its pacing;
// lockstep is its LockstepGate's, a command's routing to the World
// CommandRouting's. The I/O thread hands it envelopes through an Inbox; it
// hands encoded frames back through an Outbox.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "fetchworld.pb.h"
#include "simserver/CommandRouting.h"
#include "simserver/LockstepGate.h"
#include "simserver/net/Connection.h"
#include "simserver/net/Inbox.h"
#include "simserver/net/Service.h"
#include "simserver/replay/Recording.h"
#include "simserver/world/PerceptBuilder.h"
#include "simserver/world/World.h"

namespace fetchworld::sim {

// simserver --record: where, and what the header says of the run.
struct RecordOptions {
  std::string path;
  std::string world_json;          // the world file in use
  std::vector<std::string> flags;  // simserver's command line
};

struct SimulationOptions {
  double speed = 1.0;     // multiples of real time; 0 runs as fast as possible
  bool lockstep = false;  // advance only when every agent and teacher answered
  int wait_clients = 0;   // agents and teachers to wait for before the world starts
  // Wall seconds to wait for a lockstep answer; a client that takes longer is
  // absent, and not waited for again until it answers. 0 waits forever.
  double lockstep_timeout = 2.0;
  std::uint64_t seed = 1;
  double duration = 0;  // simulated seconds, then stop; 0 runs until stopped
  // When set, a teacher's Hello must carry it (HelloOptions.token).
  std::string teacher_token;
  std::optional<RecordOptions> record;
};

class Simulation : public Service {
 public:
  // Throws std::runtime_error when the recording (options.record) cannot be created.
  Simulation(const WorldSpec& spec, SimulationOptions options, Outbox outbox);
  ~Simulation() override;

  // The frame loop; returns after requestStop() or when the duration is reached.
  void run() override;

  SimulationStats stats() const override;

 private:
  using Clock = std::chrono::steady_clock;
  struct Client;

  void handle(Incoming& item);
  // In lockstep, a turn's last command waits for every controller's, so that
  // the frame's commands apply in avatar order, not in order of arrival.
  bool holdTurnEnd(Incoming& item);
  void applyHeld();
  void handleHello(Client& client, const wire::Envelope& envelope);
  void handleCommand(Client& client, const wire::Envelope& envelope);
  void handleMind(Client& client, const wire::Envelope& envelope);
  // What a client is told on joining; no session id or avatar for nullptr (the recording's).
  wire::Welcome welcome(const Client* client) const;
  void deliverPercept(const Client& client, std::shared_ptr<const std::string> frame);
  // What a client means by `id`: a name for a teacher, an opaque id for an agent.
  Target resolveTarget(const Client& client, const std::string& id) const;
  void reply(const Client& client, std::uint64_t request_id, const CommandResult& result);
  void sendError(const Client& client, std::uint64_t request_id, wire::ErrorCode code,
                 const std::string& message, bool fatal);
  // Observers' percepts of one frame: one view for all of them but the dropped
  // count, so it is built and serialized once (`percept`, without the count)
  // and each count's frame is made from it (encodePerceptFrame).
  struct ObserverFrames {
    std::string percept;
    std::map<std::uint64_t, std::shared_ptr<const std::string>> frames;
  };
  void sendPercept(Client& client, const std::vector<wire::WorldEvent>& events,
                   ObserverFrames* shared = nullptr);
  wire::Percept buildPercept(Client& client, const std::vector<wire::WorldEvent>& events,
                             std::uint64_t dropped);
  void advance();
  // False once stopped.
  bool waitForInput(std::vector<Incoming>& batch, Clock::time_point next_frame);
  void handleBatch(std::vector<Incoming>& batch);
  // Whether the world has started: --wait-clients agents and teachers joined.
  bool startWhenJoined();
  void publishStats(Clock::time_point wall_start);
  bool isController(const Client& client) const;

  const WorldSpec spec_;
  SimulationOptions options_;
  Outbox outbox_;
  std::unique_ptr<World> world_;
  std::unique_ptr<PerceptBuilder> percepts_;
  std::map<std::uint64_t, std::unique_ptr<Client>> clients_;
  std::unique_ptr<RecordingWriter> recorder_;  // an observer of its own, from frame 1
  std::map<int, wire::Mind> minds_;            // each avatar's latest published Mind
  std::vector<int> minds_changed_;             // avatars whose Mind came since the last percept
  std::uint64_t frame_ = 0;
  bool started_ = false;
  LockstepGate gate_;
  std::vector<char> controller_items_;  // per item of a batch: from an agent or the teacher
  SimulationStats live_;                // the simulation thread's own counters
  mutable std::mutex stats_mutex_;
  SimulationStats stats_;  // a copy published under stats_mutex_ after each frame
};

}  // namespace fetchworld::sim
