#pragma once
// A policy served by another process (docs/policy_protocol.md): the twin is the ZeroMQ REQ
// client of a policy server at tcp://HOST:PORT (or ipc://PATH). Per episode: "reset" with the
// spec and the episode's calibration, then "act" with the observation arrays whenever a chunk
// is needed, then "close". No reply within timeout_s, a reply that is not an [N, 13] action
// array, or an "error" reply ends the episode as a policy_error whose reason says which
// ("policy timeout: ...", "policy reply: ...", "policy error: ...").

#include <cstdint>
#include <memory>
#include <string>

#include "policy/observation.h"
#include "policy/protocol.h"
#include "tasks/task.h"

namespace zmq {
class socket_t;
}

namespace omniumi::policy {

// true for a policy name that is a server address (tcp://, ipc://).
bool IsRemotePolicy(const std::string& name);

class RemotePolicy final : public tasks::Policy {
 public:
  // core::UserError for an address that is not tcp://HOST:PORT or ipc://PATH.
  RemotePolicy(std::string endpoint, std::string task);
  // A checkpoint directory (policy/checkpoint_server.h): its server is started on the first
  // Reset of this thread; the options default to what the model reads (no fisheye, no marker
  // fields; depth and tactile_z as the model needs), and `name` is how it is called.
  static std::unique_ptr<RemotePolicy> ForCheckpoint(const std::string& dir, std::string name,
                                                     std::string task);
  ~RemotePolicy() override;
  [[nodiscard]] std::string name() const override { return name_.empty() ? endpoint_ : name_; }
  void Reset(std::uint64_t seed) override;
  tasks::ActionChunk Act(const tasks::TaskObservation& obs) override;
  [[nodiscard]] bool wants_depth() const override;
  [[nodiscard]] bool wants_fisheye() const override;
  [[nodiscard]] bool observes_every_step() const override { return true; }
  void See(const tasks::TaskObservation& obs) override;
  [[nodiscard]] std::string failure() const override { return failure_; }
  void End() override;
  [[nodiscard]] double control_hz() const override;

  // The spec from the policy parameters (--param obs_horizon=..., rgb=0, ...).
  [[nodiscard]] ObsSpec spec() const;
  // Bytes of the last "act" request (benchmarks).
  [[nodiscard]] std::size_t last_request_bytes() const { return last_bytes_; }

 private:
  // Sends and waits for the reply; "" or the failure reason.
  std::string Call(const MessageWriter& request, std::unique_ptr<Message>* reply);
  // Holding the current pose and width (the command before the first chunk).
  static tasks::Action HoldAt(const tasks::TaskObservation& obs);

  std::string endpoint_, task_, episode_id_;
  std::string checkpoint_, name_;  // a checkpoint directory served by the twin itself
  std::uint64_t seed_ = 0;
  std::unique_ptr<ObsHistory> history_;
  std::unique_ptr<zmq::socket_t> socket_;
  bool started_ = false;
  std::int64_t step_ = 0;
  double timeout_s_ = 5.0;
  int execute_steps_ = 0;
  std::string failure_;
  std::size_t last_bytes_ = 0;
  tasks::Action last_;  // the last action handed out (held during latency)
  bool has_last_ = false;
};

// A reference policy by name (checked against the task), a RemotePolicy for an address, or one
// for a checkpoint directory (served by the twin; checked against the task).
std::unique_ptr<tasks::Policy> MakePolicy(const std::string& name, const std::string& task);

}  // namespace omniumi::policy
