#include "tasks/registry.h"

#include "core/status.h"
#include "tasks/bottle_task.h"
#include "tasks/cup_task.h"
#include "tasks/whiteboard_task.h"

namespace omniumi::tasks {

const std::vector<TaskInfo>& ListTasks() {
  static const std::vector<TaskInfo> list = {
      {"bottle_pick_place", "full water bottle into the tray without slipping (grasp force)"},
      {"whiteboard_erase", "pick the eraser up, wipe the drawings off, put it back (wrench)"},
      {"nested_cup_release", "drop the inner of two nested cups, keep the outer (tactile)"},
  };
  return list;
}

std::unique_ptr<Task> MakeTask(const std::string& name) {
  if (name == "bottle_pick_place") return std::make_unique<BottleTask>();
  if (name == "nested_cup_release") return std::make_unique<CupTask>();
  if (name == "whiteboard_erase") return std::make_unique<WhiteboardTask>();
  std::string known;
  for (const auto& t : ListTasks()) known += (known.empty() ? "" : ", ") + t.name;
  throw core::UserError("--task: unknown task '" + name + "' (known: " + known + ")");
}

void ApplyParam(Task& task, Policy& policy, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw core::UserError("--param " + assignment + ": expected key=value");
  const std::string key = assignment.substr(0, eq);
  if (task.params().Has(key)) return task.params().SetFromString(assignment);
  if (policy.params().Has(key)) return policy.params().SetFromString(assignment);
  const auto keys = [](const Params& p) {
    std::string s;
    for (const auto& d : p.docs()) s += (s.empty() ? "" : ", ") + d.key;
    return s.empty() ? std::string("none") : s;
  };
  throw core::UserError("--param " + key + ": unknown key (task " + task.name() +
                        " has: " + keys(task.params()) + "; policy " + policy.name() +
                        " has: " + keys(policy.params()) + ")");
}

}  // namespace omniumi::tasks
