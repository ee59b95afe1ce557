#pragma once
// `omniumi run --task`: one episode of a benchmark task with a policy.

#include <cstdint>
#include <string>
#include <vector>

namespace omniumi::app {

struct TaskRunArgs {
  std::string task, policy, json, video, gains, gl = "osmesa";
  std::uint64_t seed = 0;
  bool trace = false;
  std::vector<std::string> params;  // key=value
};
int CmdRunTask(const TaskRunArgs& a);
// Lines for `omniumi list`.
std::string DescribeTasks();

}  // namespace omniumi::app
