#include "bench/cluster.h"

#include <cstdlib>

#include "core/status.h"

#ifdef OMNIUMI_WITH_MPI
#include <mpi.h>
#endif

namespace omniumi::bench {

bool LaunchedByMpirun() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (const char* s = std::getenv(v); s && *s) return true;
  return false;
}

#ifdef OMNIUMI_WITH_MPI
namespace {

constexpr int kTagRecord = 1, kTagDone = 2;

class MpiCluster final : public Cluster {
 public:
  MpiCluster() {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiCluster() override { MPI_Finalize(); }
  [[nodiscard]] int rank() const override { return rank_; }
  [[nodiscard]] int size() const override { return size_; }
  void Broadcast(std::string* text) override {
    int n = rank_ == 0 ? static_cast<int>(text->size()) : 0;
    MPI_Bcast(&n, 1, MPI_INT, 0, MPI_COMM_WORLD);
    text->resize(static_cast<std::size_t>(n));
    if (n > 0) MPI_Bcast(text->data(), n, MPI_CHAR, 0, MPI_COMM_WORLD);
  }
  void Send(const std::string& record) override {
    MPI_Send(record.data(), static_cast<int>(record.size()), MPI_CHAR, 0, kTagRecord,
             MPI_COMM_WORLD);
  }
  void Done() override {
    char c = 0;
    MPI_Send(&c, 1, MPI_CHAR, 0, kTagDone, MPI_COMM_WORLD);
  }
  std::vector<std::string> Poll(int* finished) override {
    std::vector<std::string> out;
    for (;;) {
      int flag = 0;
      MPI_Status st;
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
      if (!flag) break;
      int n = 0;
      MPI_Get_count(&st, MPI_CHAR, &n);
      std::string buf(static_cast<std::size_t>(n), '\0');
      MPI_Recv(buf.data(), n, MPI_CHAR, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD,
               MPI_STATUS_IGNORE);
      if (st.MPI_TAG == kTagDone)
        ++*finished;
      else
        out.push_back(std::move(buf));
    }
    return out;
  }
  int AgreeExitCode(int code) override {
    MPI_Bcast(&code, 1, MPI_INT, 0, MPI_COMM_WORLD);
    return code;
  }

 private:
  int rank_ = 0, size_ = 1;
};

}  // namespace
#endif

std::unique_ptr<Cluster> JoinCluster() {
  if (!LaunchedByMpirun()) return std::make_unique<Cluster>();
#ifdef OMNIUMI_WITH_MPI
  return std::make_unique<MpiCluster>();
#else
  throw core::UserError(
      "started by mpirun, but this omniumi was built without MPI (OMNIUMI_WITH_MPI=OFF): "
      "install libopenmpi-dev (scripts/install-deps) and rebuild, or use --shard i/n");
#endif
}

}  // namespace omniumi::bench
