#include "tasks/ref_policies.h"

#include "core/status.h"

namespace omniumi::tasks {

const std::vector<PolicyInfo>& ReferencePolicies() {
  static const std::vector<PolicyInfo> list = {
      {"ref-grasp-force", "bottle_pick_place",
       "depth-located grasp, grasp force from motor current regulated to 10 N"},
      {"ref-no-grasp-force", "bottle_pick_place",
       "same motion, width only: closes to the demonstrations' encoder width in the air"},
      {"ref-demo-command", "bottle_pick_place",
       "same motion, width only: closes to the demonstrations' commanded width in the air"},
      {"ref-stall-hold", "bottle_pick_place",
       "same motion, encoder only: closes until the fingers stall, holds that command"},
      {"ref-full-close", "bottle_pick_place",
       "same motion, no grasp sensing: commands the gripper fully closed (current limit)"},
      {"ref-wrench", "whiteboard_erase",
       "depth-fitted board, 10 N normal force predicted and corrected by the F/T sensor"},
      {"ref-no-wrench", "whiteboard_erase",
       "same motion, positions only: the TCP as far into the fitted board as demonstrated"},
      {"ref-ff-force", "whiteboard_erase",
       "same motion, no F/T: ref-wrench's 10 N force action fed forward without feedback"},
      {"ref-tactile", "nested_cup_release",
       "loosens until the pads' marker fields step as the inner cup leaves, then holds"},
      {"ref-no-tactile", "nested_cup_release",
       "loosens its command by the demonstrations' median release opening, then holds"},
      {"ref-force-release", "nested_cup_release",
       "loosens until the motor-current grasp force steps down as the inner cup leaves"},
      {"ref-width-release", "nested_cup_release",
       "loosens until the fingers' deflection beyond the command (encoder) steps down"},
  };
  return list;
}

void RequirePolicyOfTask(const std::string& policy, const std::string& task) {
  for (const auto& p : ReferencePolicies()) {
    if (p.name == policy && p.task != task)
      throw core::UserError("--policy " + policy + " is a reference policy of task " + p.task +
                            ", not " + task);
  }
}

std::unique_ptr<Policy> MakeReferencePolicy(const std::string& name) {
  for (const auto make : {MakeBottlePolicy, MakeWhiteboardPolicy, MakeCupPolicy})
    if (auto p = make(name)) return p;
  std::string known;
  for (const auto& p : ReferencePolicies()) known += (known.empty() ? "" : ", ") + p.name;
  throw core::UserError("--policy: unknown policy '" + name + "' (known: " + known + ")");
}

}  // namespace omniumi::tasks
