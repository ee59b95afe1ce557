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

// Moves a commanded TCP position toward waypoints at a bounded speed (base frame).
class WaypointFollower {
 public:
  explicit WaypointFollower(double speed_m_s, double dt) : step_(speed_m_s * dt) {}
  void Start(const Eigen::Vector3d& p) { cmd_ = p; }
  // Advances the command toward `goal` (at `scale` x the speed); true when it has arrived.
  bool Toward(const Eigen::Vector3d& goal, double scale = 1.0);
  [[nodiscard]] const Eigen::Vector3d& command() const { return cmd_; }

 private:
  double step_;
  Eigen::Vector3d cmd_ = Eigen::Vector3d::Zero();
};

// The action holding the start orientation with the TCP at p (base frame).
Action ActionAt(const TaskObservation& obs, const Eigen::Vector3d& p_base, double width,
                const Eigen::Vector3d& f_start = Eigen::Vector3d::Zero());

}  // namespace omniumi::tasks
