#include "policy/checkpoint_server.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/status.h"
#include "sim/scene.h"

namespace omniumi::policy {

namespace fs = std::filesystem;

namespace {

bool IsCheckpointDir(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p / "weights.pt", ec) && fs::is_regular_file(p / "config.json", ec) &&
         fs::is_regular_file(p / "meta.json", ec);
}

constexpr double kStartTimeoutS = 120.0;  // importing torch and loading the model

struct Server {
  pid_t pid = -1;
  int out = -1;  // read end of the server's stdout/stderr (kept open so that it never blocks)
  std::string dir, endpoint, socket_path;
  std::thread::id owner;
};

void Stop(Server& s) {
  if (s.pid > 0) {
    ::kill(s.pid, SIGTERM);
    int status = 0;
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (::waitpid(s.pid, &status, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() > until) {
        ::kill(s.pid, SIGKILL);
        ::waitpid(s.pid, &status, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    s.pid = -1;
  }
  if (s.out >= 0) ::close(s.out);
  s.out = -1;
  std::error_code ec;
  if (!s.socket_path.empty()) fs::remove(s.socket_path, ec);
}

bool Alive(const Server& s) {
  int status = 0;
  return s.pid > 0 && ::waitpid(s.pid, &status, WNOHANG) == 0;
}

class Registry {
 public:
  ~Registry() { StopAll(); }

  std::string Endpoint(const std::string& dir) {
    const std::lock_guard<std::mutex> lock(mu_);
    const auto me = std::this_thread::get_id();
    for (auto& s : servers_) {
      if (s.dir != dir || s.owner != me) continue;
      if (Alive(s)) return s.endpoint;
      Stop(s);  // died (or its thread ended and took it along): start another
      s.dir.clear();
    }
    Server s = Start(dir);
    s.owner = me;
    servers_.push_back(s);
    return s.endpoint;
  }

  void StopAll() {
    const std::lock_guard<std::mutex> lock(mu_);
    for (auto& s : servers_) Stop(s);
    servers_.clear();
  }

 private:
  Server Start(const std::string& dir) {
    Server s;
    s.dir = dir;
    const char* tmp = std::getenv("TMPDIR");
    const fs::path base = tmp != nullptr && *tmp != '\0' ? fs::path(tmp) : fs::path("/tmp");
    s.socket_path =
        (base / ("omniumi-policy-" + std::to_string(::getpid()) + "-" + std::to_string(counter_++)))
            .string();
    s.endpoint = "ipc://" + s.socket_path;
    const std::string script = sim::DataDir() + "/scripts/policy_server.py";
    std::vector<std::string> args = {"/usr/bin/python3", script,     "--checkpoint", dir,
                                     "--bind",           s.endpoint, "--threads",    "1"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("pipe: " + std::to_string(errno));
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid < 0) {
      ::close(fds[0]);
      ::close(fds[1]);
      throw std::runtime_error("fork failed");
    }
    if (pid == 0) {  // child: async-signal-safe calls only, then exec
      ::dup2(fds[1], 1);
      ::dup2(fds[1], 2);
      ::prctl(PR_SET_PDEATHSIG, SIGTERM);
      if (::getppid() != parent) ::_exit(1);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    ::close(fds[1]);
    s.pid = pid;
    s.out = fds[0];
    // Wait for the line it prints once it serves ("policy_server: ... on ENDPOINT"), or for it
    // to exit, whose output is then the reason.
    std::string text;
    const auto until = std::chrono::steady_clock::now() +
                       std::chrono::milliseconds(static_cast<int>(kStartTimeoutS * 1000));
    while (text.find('\n') == std::string::npos) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                            until - std::chrono::steady_clock::now())
                            .count();
      pollfd p{s.out, POLLIN, 0};
      const int r = left > 0 ? ::poll(&p, 1, static_cast<int>(left)) : 0;
      if (r < 0 && errno == EINTR) continue;
      if (r <= 0) {
        Stop(s);
        throw std::runtime_error("the server of " + dir + " did not come up within " +
                                 std::to_string(static_cast<int>(kStartTimeoutS)) + " s");
      }
      char buf[4096];
      const ssize_t n = ::read(s.out, buf, sizeof buf);
      if (n <= 0) break;  // exited
      text.append(buf, static_cast<std::size_t>(n));
    }
    if (text.rfind("policy_server: checkpoint:", 0) != 0) {
      // It exited (or printed something else first): its last line says why.
      Stop(s);
      while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
      const auto nl = text.rfind('\n');
      std::string why = nl == std::string::npos ? text : text.substr(nl + 1);
      if (why.empty()) why = "it exited without a word";
      throw std::runtime_error(core::PrintableText(why));
    }
    return s;
  }

  std::mutex mu_;
  std::vector<Server> servers_;
  int counter_ = 0;
};

Registry& Servers() {
  static Registry r;
  return r;
}

}  // namespace

std::string FindCheckpoint(const std::string& name) {
  if (name.empty() || name.rfind("tcp://", 0) == 0 || name.rfind("ipc://", 0) == 0) return "";
  std::error_code ec;
  const fs::path p(name);
  if (IsCheckpointDir(p)) return fs::absolute(p, ec).lexically_normal().string();
  if (p.is_relative()) {
    const fs::path d = fs::path(sim::DataDir()) / p;
    if (IsCheckpointDir(d)) return d.lexically_normal().string();
  }
  return "";
}

CheckpointReads ReadCheckpoint(const std::string& dir) {
  const std::string path = (fs::path(dir) / "meta.json").string();
  std::ifstream in(path);
  nlohmann::json meta;
  try {
    in >> meta;
    CheckpointReads r;
    r.depth = meta.at("image").get<std::string>() == "depth";
    for (const auto& k : meta.at("lowdim_keys")) r.tactile_z = r.tactile_z || k == "tactile_z";
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw core::UserError(path + ": not a checkpoint's meta.json (" + e.what() + ")");
  }
}

std::string ServedCheckpoint(const std::string& dir) { return Servers().Endpoint(dir); }

void StopCheckpointServers() { Servers().StopAll(); }

}  // namespace omniumi::policy
