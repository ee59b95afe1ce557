#include "policy/remote_policy.h"

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>
#include <zmq.hpp>

#include "core/rotation.h"
#include "core/status.h"
#include "policy/checkpoint_server.h"
#include "tasks/ref_policies.h"

namespace omniumi::policy {

using core::UserError;

bool IsRemotePolicy(const std::string& name) {
  return name.rfind("tcp://", 0) == 0 || name.rfind("ipc://", 0) == 0;
}

namespace {

zmq::context_t& Context() {
  static zmq::context_t ctx(1);
  return ctx;
}

std::string NewEpisodeId() {
  static std::atomic<std::uint64_t> counter{0};
  return std::to_string(::getpid()) + "-" + std::to_string(counter.fetch_add(1));
}

std::vector<tasks::ParamDoc> RemoteParams() {
  return {{"obs_horizon", 2, 1, 64, "observations per request (one control period apart)"},
          {"rgb", 1, 0, 1, "send the wrist fisheye RGB (1) or not (0)"},
          {"depth", 1, 0, 1, "send the wrist depth image (1) or not (0)"},
          {"tactile_z", 1, 0, 1, "send the PCA tactile embedding (1) or not (0)"},
          {"tactile_markers", 1, 0, 1, "send the raw marker fields (1) or not (0)"},
          {"execute_steps", 0, 0, 1000, "actions executed per chunk before asking again; 0: all"},
          {"timeout_s", 5, 0.01, 600, "s without a reply before the episode fails"},
          {"control_hz", 0, 0, 100, "actions per second; 0: the task's (10 Hz)"},
          {"latency_steps", 0, 0, 50,
           "inference latency in control periods: the last command is held that long, then "
           "the chunk runs from that row on"}};
}

}  // namespace

RemotePolicy::RemotePolicy(std::string endpoint, std::string task)
    : Policy(RemoteParams()), endpoint_(std::move(endpoint)), task_(std::move(task)) {
  const bool tcp = endpoint_.rfind("tcp://", 0) == 0;
  const std::string rest = endpoint_.substr(6);
  bool ok = !rest.empty();
  if (tcp) {
    const auto colon = rest.rfind(':');
    ok = colon != std::string::npos && colon > 0 && colon + 1 < rest.size() &&
         rest.find_first_not_of("0123456789", colon + 1) == std::string::npos;
  }
  if (!IsRemotePolicy(endpoint_) || !ok)
    throw UserError("--policy " + endpoint_ +
                    ": expected a reference policy name, tcp://HOST:PORT or ipc://PATH");
}

RemotePolicy::~RemotePolicy() = default;

std::unique_ptr<RemotePolicy> RemotePolicy::ForCheckpoint(const std::string& dir, std::string name,
                                                          std::string task) {
  const CheckpointReads reads = ReadCheckpoint(dir);
  auto p = std::make_unique<RemotePolicy>("ipc://" + dir, std::move(task));
  p->endpoint_.clear();  // resolved when the server is up
  p->checkpoint_ = dir;
  p->name_ = std::move(name);
  p->params_.Set("rgb", 0);
  p->params_.Set("tactile_markers", 0);
  p->params_.Set("depth", reads.depth ? 1 : 0);
  p->params_.Set("tactile_z", reads.tactile_z ? 1 : 0);
  return p;
}

ObsSpec RemotePolicy::spec() const {
  ObsSpec s;
  s.horizon = static_cast<int>(params_.Get("obs_horizon"));
  s.rgb = params_.Get("rgb") > 0.5;
  s.depth = params_.Get("depth") > 0.5;
  s.tactile_z = params_.Get("tactile_z") > 0.5;
  s.tactile_markers = params_.Get("tactile_markers") > 0.5;
  s.execute_steps = static_cast<int>(params_.Get("execute_steps"));
  s.timeout_s = params_.Get("timeout_s");
  s.control_hz = params_.Get("control_hz");
  s.latency_steps = static_cast<int>(params_.Get("latency_steps"));
  return s;
}

bool RemotePolicy::wants_depth() const { return params_.Get("depth") > 0.5; }
bool RemotePolicy::wants_fisheye() const { return params_.Get("rgb") > 0.5; }

void RemotePolicy::Reset(std::uint64_t seed) {
  seed_ = seed;
  const ObsSpec s = spec();
  history_ = std::make_unique<ObsHistory>(s);
  timeout_s_ = s.timeout_s;
  execute_steps_ = s.execute_steps;
  started_ = false;
  has_last_ = false;
  step_ = 0;
  failure_.clear();
  episode_id_ = NewEpisodeId();
  if (!checkpoint_.empty()) {
    try {
      endpoint_ = ServedCheckpoint(checkpoint_);
    } catch (const std::exception& e) {
      failure_ = "policy server for " + name_ + ": " + e.what();
      socket_.reset();
      return;
    }
  }
  // A fresh socket per episode: a REQ socket that timed out cannot be used again.
  socket_ = std::make_unique<zmq::socket_t>(Context(), zmq::socket_type::req);
  const int ms = static_cast<int>(std::ceil(timeout_s_ * 1000.0));
  socket_->set(zmq::sockopt::linger, 0);
  // A longer reply is dropped by libzmq before it is read into memory (the peer is
  // disconnected, so the call ends as a timeout that says so).
  socket_->set(zmq::sockopt::maxmsgsize, kMaxReplyBytes);
  socket_->set(zmq::sockopt::rcvtimeo, ms);
  socket_->set(zmq::sockopt::sndtimeo, ms);
  try {
    socket_->connect(endpoint_);
  } catch (const zmq::error_t& e) {
    failure_ = "policy connect: " + endpoint_ + ": " + e.what();
    socket_.reset();
  }
}

std::string RemotePolicy::Call(const MessageWriter& request, std::unique_ptr<Message>* reply) {
  if (!socket_) return failure_.empty() ? "policy connection is closed" : failure_;
  char secs[32];
  std::snprintf(secs, sizeof secs, "%g", timeout_s_);
  const std::string timeout = "policy timeout: no reply from " + endpoint_ + " within " + secs +
                              " s (request " + std::to_string(step_) + "; a reply over " +
                              std::to_string(kMaxReplyBytes) + " bytes is dropped unread)";
  try {
    if (!socket_->send(zmq::const_buffer(request.data(), request.size()), zmq::send_flags::none)) {
      socket_.reset();
      return timeout;
    }
    zmq::message_t msg;
    if (!socket_->recv(msg, zmq::recv_flags::none)) {
      socket_.reset();
      return timeout;
    }
    *reply = std::make_unique<Message>(msg.data(), msg.size());
  } catch (const zmq::error_t& e) {
    socket_.reset();
    return "policy connection: " + endpoint_ + ": " + e.what();
  } catch (const ProtocolError& e) {
    return "policy reply: " + core::PrintableText(e.what());
  }
  if ((*reply)->Has("error")) {
    try {
      return "policy error: " + core::PrintableText((*reply)->Str("error"));
    } catch (const ProtocolError& e) {
      return "policy reply: " + core::PrintableText(e.what());
    }
  }
  return "";
}

tasks::Action RemotePolicy::HoldAt(const tasks::TaskObservation& obs) {
  tasks::Action a;
  a.d = obs.T_start_tcp.translation();
  a.r6d = core::ToRot6d(obs.T_start_tcp.linear());
  a.w_g = obs.gripper_command;
  return a;
}

double RemotePolicy::control_hz() const { return params_.Get("control_hz"); }

void RemotePolicy::See(const tasks::TaskObservation& obs) {
  if (history_) history_->Push(obs);
}

tasks::ActionChunk RemotePolicy::Act(const tasks::TaskObservation& obs) {
  if (!history_) Reset(seed_);
  if (!failure_.empty()) return {};
  history_->Push(obs);
  std::unique_ptr<Message> reply;
  if (!started_) {
    MessageWriter reset(7);
    reset.Str("op", "reset");
    reset.Int("protocol", kProtocolVersion);
    reset.Str("episode", episode_id_);
    reset.Str("task", task_);
    reset.Int("seed", static_cast<std::int64_t>(seed_));
    reset.Json("spec", spec().ToJson());
    reset.Arrays("context", ObsHistory::Context(obs));
    failure_ = Call(reset, &reply);
    if (!failure_.empty()) return {};
    started_ = true;
  }
  MessageWriter act(5);
  act.Str("op", "act");
  act.Str("episode", episode_id_);
  act.Int("step", step_);
  act.Double("t", obs.t);
  act.Arrays("obs", history_->Build());
  last_bytes_ = act.size();
  failure_ = Call(act, &reply);
  ++step_;
  if (!failure_.empty()) return {};
  tasks::ActionChunk chunk;
  try {
    const std::string why = ActionsFromArray(reply->OneArray("actions"), &chunk);
    if (!why.empty()) failure_ = "policy reply: " + core::PrintableText(why);
  } catch (const ProtocolError& e) {
    failure_ = "policy reply: " + core::PrintableText(e.what());
  }
  if (!failure_.empty()) return {};
  // Inference latency: while the server "thinks", the robot holds the last command; the rows
  // meant for that time have passed and are dropped (UMI's latency matching).
  const auto latency = static_cast<std::size_t>(params_.Get("latency_steps"));
  if (latency > 0) {
    if (latency >= chunk.size()) {
      failure_ = "policy reply: a chunk of " + std::to_string(chunk.size()) +
                 " actions does not outlast latency_steps=" + std::to_string(latency);
      return {};
    }
    chunk.erase(chunk.begin(), chunk.begin() + static_cast<long>(latency));
  }
  if (execute_steps_ > 0 && chunk.size() > static_cast<std::size_t>(execute_steps_))
    chunk.resize(static_cast<std::size_t>(execute_steps_));
  if (latency > 0) {
    const tasks::Action hold = has_last_ ? last_ : HoldAt(obs);
    chunk.insert(chunk.begin(), latency, hold);
  }
  last_ = chunk.back();
  has_last_ = true;
  return chunk;
}

void RemotePolicy::End() {
  if (socket_ && started_ && failure_.empty()) {
    MessageWriter close(2);
    close.Str("op", "close");
    close.Str("episode", episode_id_);
    std::unique_ptr<Message> reply;
    (void)Call(close, &reply);  // the episode is over either way
  }
  socket_.reset();
}

std::unique_ptr<tasks::Policy> MakePolicy(const std::string& name, const std::string& task) {
  if (IsRemotePolicy(name)) return std::make_unique<RemotePolicy>(name, task);
  if (const std::string dir = FindCheckpoint(name); !dir.empty()) {
    std::ifstream in(std::filesystem::path(dir) / "meta.json");
    nlohmann::json meta;
    try {
      in >> meta;
      const std::string trained = meta.at("task").get<std::string>();
      if (trained != task)
        throw UserError("--policy " + name + ": a checkpoint of " + trained + ", not of " + task);
    } catch (const nlohmann::json::exception& e) {
      throw UserError("--policy " + name + ": meta.json: " + e.what());
    }
    return RemotePolicy::ForCheckpoint(dir, name, task);
  }
  if (std::error_code ec; std::filesystem::is_directory(name, ec))
    throw UserError("--policy " + name +
                    ": a directory but not a checkpoint (it needs config.json, meta.json and "
                    "weights.pt from scripts/learn train)");
  auto p = tasks::MakeReferencePolicy(name);
  tasks::RequirePolicyOfTask(name, task);
  return p;
}

}  // namespace omniumi::policy
