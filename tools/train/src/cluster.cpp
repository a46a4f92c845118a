#include "roost/train/cluster.hpp"

#include <cstdlib>
#include <stdexcept>

#ifdef ROOST_HAVE_MPI
#include <mpi.h>
#endif

namespace roost::train {

bool mpiBuilt() {
#ifdef ROOST_HAVE_MPI
  return true;
#else
  return false;
#endif
}

bool launchedByMpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"}) {
    if (std::getenv(v) != nullptr) return true;
  }
  return false;
}

#ifdef ROOST_HAVE_MPI
namespace {

class MpiCluster final : public Cluster {
 public:
  MpiCluster(int* argc, char*** argv) {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised) {
      MPI_Init(argc, argv);
      owner_ = true;
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiCluster() override {
    int finalised = 0;
    MPI_Finalized(&finalised);
    if (owner_ && !finalised) MPI_Finalize();
  }
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void sum(std::vector<double>& values) override {
    MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE, MPI_SUM,
                  MPI_COMM_WORLD);
  }
  void barrier() override { MPI_Barrier(MPI_COMM_WORLD); }

 private:
  int rank_ = 0;
  int size_ = 1;
  bool owner_ = false;
};

}  // namespace
#endif

std::unique_ptr<Cluster> makeMpiCluster(int* argc, char*** argv) {
#ifdef ROOST_HAVE_MPI
  return std::make_unique<MpiCluster>(argc, argv);
#else
  (void)argc;
  (void)argv;
  throw std::runtime_error("roost-train was built without MPI (install libopenmpi-dev and reconfigure)");
#endif
}

}  // namespace roost::train
