// One policy call over the protocol on the loopback interface: the twin's request (encode the
// observation arrays, ZeroMQ REQ over tcp://127.0.0.1) to a server that decodes it and replies
// with a 16 x 13 action chunk, which the client decodes. Target: under 2 ms per call with a
// 224 x 224 RGB + 224 x 224 depth observation. Baseline in the same run: the same round trip
// with an empty observation (ZeroMQ's own latency).
#include <benchmark/benchmark.h>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <thread>

#include <nlohmann/json.hpp>
#include <zmq.hpp>

#include "policy/observation.h"
#include "policy/protocol.h"

namespace omniumi::policy {
namespace {

// A C++ server thread: decode every array, reply with a fixed chunk.
class EchoServer {
 public:
  EchoServer() : rep_(ctx_, zmq::socket_type::rep) {
    rep_.bind("tcp://127.0.0.1:*");
    url_ = rep_.get(zmq::sockopt::last_endpoint);
    rep_.set(zmq::sockopt::rcvtimeo, 100);
    tasks::ActionChunk chunk(16);
    MessageWriter w(1);
    w.OneArray("actions", ActionsToArray(chunk));
    reply_.assign(w.data(), w.size());
    thread_ = std::thread([this] { Serve(); });
  }
  ~EchoServer() {
    stop_ = true;
    thread_.join();
  }
  [[nodiscard]] const std::string& url() const { return url_; }

 private:
  void Serve() {
    while (!stop_) {
      zmq::message_t m;
      if (!rep_.recv(m)) continue;
      const Message req(m.data(), m.size());
      if (req.Has("obs")) {
        const ArrayMap obs = req.Arrays("obs");
        benchmark::DoNotOptimize(obs.size());
      }
      rep_.send(zmq::buffer(reply_), zmq::send_flags::none);
    }
  }
  zmq::context_t ctx_{1};
  zmq::socket_t rep_;
  std::string url_, reply_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
};

ArrayMap Observation(int side, int horizon, bool images) {
  ArrayMap m;
  const std::int64_t h = horizon;
  auto add = [&](const std::string& k, DType t, std::vector<std::int64_t> s) {
    s.insert(s.begin(), h);
    Array a(t, s);
    for (std::size_t i = 0; i < a.data.size(); ++i) a.data[i] = static_cast<unsigned char>(i * 31);
    m[k] = std::move(a);
  };
  add("t", DType::kF64, {});
  add("tcp_pos", DType::kF64, {3});
  add("tcp_rot6d", DType::kF64, {6});
  add("gripper_width", DType::kF64, {1});
  add("gripper_command", DType::kF64, {1});
  add("f_int", DType::kF64, {1});
  add("f_ext", DType::kF64, {6});
  add("tactile_z", DType::kF32, {2, 16});
  if (images) {
    add("rgb", DType::kU8, {side, side, 3});
    add("depth", DType::kF32, {side, side});
  }
  return m;
}

void RoundTrip(benchmark::State& st, const ArrayMap& obs, const std::string& url) {
  zmq::context_t ctx(1);
  zmq::socket_t req(ctx, zmq::socket_type::req);
  req.set(zmq::sockopt::linger, 0);
  req.set(zmq::sockopt::rcvtimeo, 10000);
  req.connect(url);
  {  // the episode's reset (the Python server keeps per-episode state)
    MessageWriter w(7);
    w.Str("op", "reset");
    w.Int("protocol", kProtocolVersion);
    w.Str("episode", "bench");
    w.Str("task", "bench");
    w.Int("seed", 0);
    w.Json("spec", nlohmann::json{{"horizon", 1}});
    w.Arrays("context", {});
    req.send(zmq::const_buffer(w.data(), w.size()), zmq::send_flags::none);
    zmq::message_t m;
    if (!req.recv(m)) {
      st.SkipWithError("the server did not answer the reset");
      return;
    }
  }
  std::size_t bytes = 0;
  for (auto _ : st) {
    MessageWriter w(3);
    w.Str("op", "act");
    w.Str("episode", "bench");
    w.Arrays("obs", obs);
    bytes = w.size();
    req.send(zmq::const_buffer(w.data(), w.size()), zmq::send_flags::none);
    zmq::message_t m;
    if (!req.recv(m)) {
      st.SkipWithError("no reply");
      break;
    }
    const Message reply(m.data(), m.size());
    if (reply.Has("error")) {
      st.SkipWithError(("server: " + reply.Str("error")).c_str());
      break;
    }
    tasks::ActionChunk chunk;
    if (!ActionsFromArray(reply.OneArray("actions"), &chunk).empty()) st.SkipWithError("reply");
    benchmark::DoNotOptimize(chunk.data());
  }
  st.counters["request_kB"] = static_cast<double>(bytes) / 1e3;
}

// scripts/policy_server.py --policy hold (the reference Python server: msgpack + numpy decode).
class PythonServer {
 public:
  PythonServer() {
    url_ = "tcp://127.0.0.1:" + std::to_string(20000 + ::getpid() % 20000);
    const std::string script = std::string(OMNIUMI_SOURCE_DIR) + "/scripts/policy_server.py";
    const char* argv[] = {"/usr/bin/python3", script.c_str(), "--policy", "hold",
                          "--bind",           url_.c_str(),   nullptr};
    if (posix_spawn(&pid_, argv[0], nullptr, nullptr, const_cast<char* const*>(argv), environ) != 0)
      pid_ = -1;
  }
  ~PythonServer() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);  // it keeps no state; do not wait on its shutdown
      ::waitpid(pid_, nullptr, 0);
    }
  }
  [[nodiscard]] const std::string& url() const { return url_; }
  [[nodiscard]] bool ok() const { return pid_ > 0; }

 private:
  pid_t pid_ = -1;
  std::string url_;
};

// Baseline: low-dimensional observation only.
void BM_PolicyCall_LowDim(benchmark::State& st) {
  EchoServer server;
  RoundTrip(st, Observation(0, 1, false), server.url());
}
// The target: 224 x 224 RGB + 224 x 224 float depth, one step.
void BM_PolicyCall_Rgb224Depth224(benchmark::State& st) {
  EchoServer server;
  RoundTrip(st, Observation(224, 1, true), server.url());
}
// The twin's default spec sends horizon 2 (and depth at 320 x 240: see the README).
void BM_PolicyCall_Rgb224Depth224_Horizon2(benchmark::State& st) {
  EchoServer server;
  RoundTrip(st, Observation(224, 2, true), server.url());
}
// The same observation to the reference Python server.
void BM_PolicyCall_Rgb224Depth224_PythonServer(benchmark::State& st) {
  PythonServer server;
  if (!server.ok()) {
    st.SkipWithError("cannot start /usr/bin/python3 scripts/policy_server.py");
    return;
  }
  RoundTrip(st, Observation(224, 1, true), server.url());
}

BENCHMARK(BM_PolicyCall_LowDim)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PolicyCall_Rgb224Depth224)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PolicyCall_Rgb224Depth224_Horizon2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PolicyCall_Rgb224Depth224_PythonServer)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(1.0);

}  // namespace
}  // namespace omniumi::policy
