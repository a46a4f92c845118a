#include <gtest/gtest.h>

#include <stdexcept>

#include "roost/train/worker_pool.hpp"

namespace {

using roost::train::runJobs;

TEST(WorkerPool, EveryJobOnceInItsSlotForAnyWorkerCount) {
  for (unsigned workers : {1u, 2u, 5u, 40u}) {
    const auto out = runJobs(17, 2, workers, [](std::size_t i) {
      return std::vector<double>{static_cast<double>(i), static_cast<double>(i * i)};
    });
    ASSERT_EQ(out.size(), 34u);
    for (std::size_t i = 0; i < 17; ++i) {
      EXPECT_EQ(out[2 * i], static_cast<double>(i));
      EXPECT_EQ(out[2 * i + 1], static_cast<double>(i * i));
    }
  }
  EXPECT_TRUE(runJobs(0, 3, 4, [](std::size_t) { return std::vector<double>(3); }).empty());
}

TEST(WorkerPool, AJobErrorReachesTheCaller) {
  for (unsigned workers : {1u, 3u}) {
    try {
      runJobs(6, 1, workers, [](std::size_t i) {
        if (i == 4) throw std::runtime_error("job 4 broke");
        return std::vector<double>{1.0};
      });
      FAIL();
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "job 4 broke");
    }
  }
}

}  // namespace
