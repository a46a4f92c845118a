// End-to-end tiny runs of roost-train: in-process (the library, local worker processes), the binary, and
// the binary under `mpirun -np 2` (skipped, saying why, where Open MPI is not installed). All of them must
// end with the same population and best fitness for the same seed.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "roost/motion/gait_loader.hpp"
#include "roost/train/cluster.hpp"
#include "roost/train/trainer.hpp"

namespace {

using namespace roost::train;
namespace fs = std::filesystem;

struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("roost_train_e2e_" + std::to_string(::getpid()));
  Scratch() {
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "tiny.xml") << R"(<train>
  <ga seed="5" population="6" generations="3" elitism="1" crossover="0.3"/>
  <genotype frequency="harmonic" freq_max="8"/>
  <init gait=")" << (fs::path(ROOST_SOURCE_DIR) / "conf" / "gaits" / "omni.xml").string()
                                    << R"(" sigma="0.02"/>
  <fitness duration="1" settle="0.2" trials="2"/>
  <output gait_name="tiny"/>
</train>
)";
  }
  ~Scratch() { fs::remove_all(dir); }
};

Checkpoint inProcess(const Scratch& s) {
  const Problem problem(loadTrainConfig(s.dir / "tiny.xml"));
  Cluster local;
  RunOptions o;
  o.outDir = s.dir / "local";
  o.threads = 2;
  return runTraining(problem, o, local).state;
}

int shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(TrainRun, InProcessTinyRunWritesEveryOutput) {
  Scratch s;
  const auto state = inProcess(s);
  EXPECT_EQ(state.next, 3);
  EXPECT_EQ(state.history.size(), 3u);
  EXPECT_TRUE(fs::exists(s.dir / "local" / "generations.csv"));
  EXPECT_TRUE(fs::exists(s.dir / "local" / "fitness.svg"));
  const auto gait = roost::motion::loadGaitFile(s.dir / "local" / "tiny.xml");
  EXPECT_EQ(gait.name, "tiny");
  // The hand gait seeds the run and walks: the best individual walked forward.
  EXPECT_GT(state.best.evaluation.progress, 0.05);
}

TEST(TrainRun, BinaryGivesTheSameResultAsTheLibrary) {
  Scratch s;
  const auto expected = inProcess(s);
  const std::string cmd = std::string(ROOST_TRAIN_BIN) + " --quiet -j 3 --config " +
                          (s.dir / "tiny.xml").string() + " --out " + (s.dir / "bin").string();
  ASSERT_EQ(shell(cmd), 0) << cmd;
  const auto got = loadCheckpoint(s.dir / "bin" / "checkpoint.json");
  EXPECT_EQ(got.population, expected.population);
  EXPECT_EQ(got.best.evaluation.fitness, expected.best.evaluation.fitness);
}

TEST(TrainRun, MpiTwoRanksGiveTheSameResultAsThreads) {
  const std::string mpirun = ROOST_MPIEXEC;
  if (mpirun.empty() || !fs::exists(mpirun)) {
    GTEST_SKIP() << "Open MPI is not installed (scripts/setup installs libopenmpi-dev and openmpi-bin); "
                    "the mpirun run is not tested here";
  }
  if (!mpiBuilt())
    GTEST_SKIP() << "roost-train was built without MPI (reconfigure after installing Open MPI)";
  Scratch s;
  const auto expected = inProcess(s);
  // --allow-run-as-root: CI and these machines run as root; --oversubscribe: 2 ranks on any core count.
  const std::string cmd = mpirun + " --allow-run-as-root --oversubscribe -np 2 " + ROOST_TRAIN_BIN +
                          " --quiet --config " + (s.dir / "tiny.xml").string() + " --out " +
                          (s.dir / "mpi").string() + " > " + (s.dir / "mpi.log").string() + " 2>&1";
  ASSERT_EQ(shell(cmd), 0) << cmd << "\n" << readFile(s.dir / "mpi.log");
  const auto got = loadCheckpoint(s.dir / "mpi" / "checkpoint.json");
  EXPECT_EQ(got.population, expected.population);
  EXPECT_EQ(got.best.evaluation.fitness, expected.best.evaluation.fitness);
  EXPECT_EQ(got.history.back().mean, expected.history.back().mean);
}

}  // namespace
