#pragma once
// Reference policies: scripted from observations only (proprioception, the sensing stack's
// modalities, the wrist depth camera), acting through the same 13-D action chunks as a learned
// policy. Per task one uses the task's modality and one does without it, as well as it can with
// the rest (README "Tasks").

#include <memory>
#include <string>
#include <vector>

#include "tasks/task.h"

namespace omniumi::tasks {

struct PolicyInfo {
  std::string name, task, doc;
};
const std::vector<PolicyInfo>& ReferencePolicies();
// core::UserError for an unknown name (listing the known ones).
std::unique_ptr<Policy> MakeReferencePolicy(const std::string& name);
// core::UserError when `policy` is a reference policy of another task than `task`.
void RequirePolicyOfTask(const std::string& policy, const std::string& task);

// The reference policies of one task by name, null for another name: one file per task
// (tasks/bottle_policy.cc, whiteboard_policy.cc, cup_policy.cc) over tasks/policy_kit.h.
std::unique_ptr<Policy> MakeBottlePolicy(const std::string& name);
std::unique_ptr<Policy> MakeWhiteboardPolicy(const std::string& name);
std::unique_ptr<Policy> MakeCupPolicy(const std::string& name);

}  // namespace omniumi::tasks
