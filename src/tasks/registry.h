#pragma once
// The benchmark's tasks by name.

#include <memory>
#include <string>
#include <vector>

#include "tasks/task.h"

namespace omniumi::tasks {

struct TaskInfo {
  std::string name, doc;
};
const std::vector<TaskInfo>& ListTasks();
// core::UserError for an unknown name (listing the known ones).
std::unique_ptr<Task> MakeTask(const std::string& name);

// "key=value" for an episode: the task's parameter of that name, else the policy's;
// core::UserError naming both key lists when neither has it.
void ApplyParam(Task& task, Policy& policy, const std::string& assignment);

}  // namespace omniumi::tasks
