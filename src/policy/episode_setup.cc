#include "policy/episode_setup.h"

#include "policy/remote_policy.h"
#include "tasks/registry.h"

namespace omniumi::policy {

TaskAndPolicy MakeTaskAndPolicy(const std::string& task, const std::string& policy,
                                const std::vector<std::string>& params,
                                const std::function<bool(const std::string& key)>& skip) {
  TaskAndPolicy tp;
  tp.task = tasks::MakeTask(task);
  tp.policy = MakePolicy(policy, task);
  for (const auto& kv : params)
    if (!skip || !skip(kv.substr(0, kv.find('=')))) tasks::ApplyParam(*tp.task, *tp.policy, kv);
  return tp;
}

}  // namespace omniumi::policy
