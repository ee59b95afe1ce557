#pragma once
// Checkpoint directories as policies: `--policy DIR` (or a suite row's `policy: DIR`) names a
// checkpoint of `scripts/learn train`. The twin then starts scripts/policy_server.py
// --checkpoint DIR itself, one server per worker thread on a private ipc:// socket, waits until
// it answers, and stops it when the process ends. A server dies with its parent (on a crash or
// SIGKILL too: PR_SET_PDEATHSIG), and Ctrl-C reaches it with the rest of the process group.

#include <string>

namespace omniumi::policy {

// The directory `name` names, if it holds a checkpoint (config.json, meta.json and weights.pt):
// as given when it exists relative to the working directory, else under the data directory
// (where the committed checkpoints live); "" when `name` names no checkpoint.
std::string FindCheckpoint(const std::string& name);

// What the model of a checkpoint reads (meta.json): the options its episodes must send.
struct CheckpointReads {
  bool depth = false, tactile_z = false;
};
// core::UserError naming the file for a meta.json that cannot be read.
CheckpointReads ReadCheckpoint(const std::string& dir);

// The ipc:// endpoint of this thread's server of checkpoint `dir`, started on first use (and
// again if it died). std::runtime_error with the server's own message if it does not come up.
std::string ServedCheckpoint(const std::string& dir);

// Stops every server this process started (also done at exit).
void StopCheckpointServers();

}  // namespace omniumi::policy
