#pragma once
// The processes of one benchmark run: an MPI job when the process was started by mpirun (and
// omniumi was built with OMNIUMI_WITH_MPI), else this process alone. Rank 0 writes every file;
// the other ranks send it their episode records. All calls come from the main thread
// (MPI_THREAD_FUNNELED).

#include <memory>
#include <string>
#include <vector>

namespace omniumi::bench {

class Cluster {
 public:
  virtual ~Cluster() = default;
  [[nodiscard]] virtual int rank() const { return 0; }
  [[nodiscard]] virtual int size() const { return 1; }
  // From rank 0 to every rank (all ranks call it; others get rank 0's text).
  virtual void Broadcast(std::string* text) { (void)text; }
  // Rank > 0: one record to rank 0; Done: this rank has sent all it will.
  virtual void Send(const std::string& record) { (void)record; }
  virtual void Done() {}
  // Rank 0: records that arrived since the last call; *finished counts ranks that said Done.
  virtual std::vector<std::string> Poll(int* finished) {
    (void)finished;
    return {};
  }
  // The run's exit code from rank 0 to all.
  virtual int AgreeExitCode(int code) { return code; }
};

// mpirun's environment (OMPI_COMM_WORLD_SIZE, PMI_SIZE, PMIX_RANK) present?
bool LaunchedByMpirun();
// An MPI cluster when launched by mpirun, else a single process. core::UserError when mpirun
// started a build without MPI (each process would otherwise run the whole suite).
std::unique_ptr<Cluster> JoinCluster();

}  // namespace omniumi::bench
