#include "teacher/scripted/ScriptedFetcher.h"

#include "common/Log.h"
#include "common/PolygonClusters.h"
#include "common/WireGeometry.h"

namespace fetchworld::teacher {
ScriptedFetcher::ScriptedFetcher(FetcherOptions options) : options_(std::move(options)) {}

void ScriptedFetcher::search(Client& client) {
  if (action_ != 0) {
    wire::Command wait;
    wait.mutable_wait();
    client.send(wait);
    return;
  }
  wire::Command turn;
  turn.mutable_turn()->set_angle(options_.search_turn);
  action_ = client.send(turn);
}

void ScriptedFetcher::approach(const Eigen::Vector3d& target, double now, Client& client) {
  if (action_ != 0 && now - last_goto_ < options_.retarget_period) {
    wire::Command wait;
    wait.mutable_wait();
    client.send(wait);
    return;
  }
  wire::Command go;
  setVec3(go.mutable_goto_()->mutable_target(), target);
  action_ = client.send(go);
  last_goto_ = now;
  goto_done_ = false;
}

void ScriptedFetcher::onPercept(const wire::Percept& p, Client& client) {
  if (p.objects_size() > 0 || p.avatars_size() > 0) saw_only_polygons_ = false;
  for (const auto& r : p.rewards()) {
    ++rewards_received_;
    reward_total_ += r.value();
  }
  for (const auto& h : p.heard()) {
    if (h.text() == options_.cue) {
      phase_ = Phase::kSeeking;
      action_ = 0;
    }
  }
  for (const auto& s : p.statuses()) {
    if (s.request_id() == action_ && s.state() != wire::ACTION_STARTED) {
      goto_done_ = s.state() == wire::ACTION_DONE && s.action() == "goto";
      action_ = 0;
    }
  }
  const Eigen::Vector3d me(p.self().position().x(), p.self().position().y(),
                           p.self().position().z());
  const auto clusters = clusterPolygons(p);
  const double now = p.time();
  switch (phase_) {
    case Phase::kWaiting:
    case Phase::kDone: {
      wire::Command wait;
      wait.mutable_wait();
      client.send(wait);
      return;
    }
    case Phase::kSeeking: {
      if (p.self().holding()) {
        phase_ = Phase::kReturning;
        break;
      }
      const PolygonCluster* object = findByColour(clusters, options_.object_colour, me);
      if (!object) return search(client);
      const double distance = (object->centroid - me).head<2>().norm();
      if (distance <= options_.lift_distance || goto_done_) {
        wire::Command lift;
        setVec3(lift.mutable_lift()->mutable_point(), object->centroid);
        lift.set_more(true);
        const auto reply = client.awaitReply(client.send(lift));
        goto_done_ = false;
        if (reply.accepted()) {
          ++lifts_;
          phase_ = Phase::kReturning;
          action_ = 0;
          FW_LOG(kDebug, "fetcher") << "lifted at t=" << now;
        }
        wire::Command wait;
        wait.mutable_wait();
        client.send(wait);
        return;
      }
      return approach(object->centroid, now, client);
    }
    case Phase::kReturning:
      break;
  }
  // Returning.
  const PolygonCluster* teacher = findByColour(clusters, options_.teacher_colour, me);
  if (!teacher) return search(client);
  Eigen::Vector3d feet = teacher->centroid;
  feet.z() = 0;
  const double distance = (feet - me).head<2>().norm();
  if (goto_done_ || distance < 0.8) {
    wire::Command drop;
    drop.mutable_drop();
    drop.set_more(true);
    if (client.awaitReply(client.send(drop)).accepted()) {
      ++drops_;
      phase_ = Phase::kDone;
    }
    goto_done_ = false;
    wire::Command wait;
    wait.mutable_wait();
    client.send(wait);
    return;
  }
  approach(feet, now, client);
}

}  // namespace fetchworld::teacher
