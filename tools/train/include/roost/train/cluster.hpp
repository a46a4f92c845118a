#pragma once
// Who evaluates what: one process (local threads only), or every rank of an MPI job. Every rank runs the
// same deterministic GA, evaluates the individuals i with i % size == rank on its own threads, and the
// fitness arrays are summed across ranks (each entry is non-zero on one rank only, so the sum is exact):
// all ranks hold the same population and fitness, and only rank 0 writes files.

#include <memory>
#include <vector>

namespace roost::train {

class Cluster {
 public:
  virtual ~Cluster() = default;
  virtual int rank() const { return 0; }
  virtual int size() const { return 1; }
  // Element-wise sum over all ranks, in place.
  virtual void sum(std::vector<double>& values) { (void)values; }
  virtual void barrier() {}
};

// True when the library was built with MPI.
bool mpiBuilt();
// True when the environment says this process was started by mpirun / mpiexec (Open MPI, PMI, MPICH).
bool launchedByMpi();
// MPI_Init here, MPI_Finalize in the destructor. std::runtime_error when built without MPI.
std::unique_ptr<Cluster> makeMpiCluster(int* argc, char*** argv);

}  // namespace roost::train
