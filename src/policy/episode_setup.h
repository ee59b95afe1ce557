#pragma once
// The one episode set-up every front end shares (bench rows and their checks, dataset
// recording, `omniumi run --task`): a task and a policy by name, with key=value parameters.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "tasks/task.h"

namespace omniumi::policy {

struct TaskAndPolicy {
  std::unique_ptr<tasks::Task> task;
  std::unique_ptr<tasks::Policy> policy;
};

// tasks::MakeTask(task) and MakePolicy(policy, task), then each of `params` through
// tasks::ApplyParam (the task's key first, else the policy's), in order. An assignment whose key
// (the text before '=') satisfies `skip` is left for the caller (a bench row's gains.* keys).
// core::UserError for an unknown name, key or value.
TaskAndPolicy MakeTaskAndPolicy(const std::string& task, const std::string& policy,
                                const std::vector<std::string>& params,
                                const std::function<bool(const std::string& key)>& skip = {});

}  // namespace omniumi::policy
