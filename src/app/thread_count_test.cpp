#include "app/thread_count.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace imra::app {

TEST(ThreadCount, EnvironmentThenCardThenHardware) {
  EXPECT_EQ(resolve_threads("3", 2, 8, 1).threads, 3);
  EXPECT_EQ(resolve_threads("3", 2, 8, 1).source, "IMRA_THREADS");
  EXPECT_EQ(resolve_threads(nullptr, 2, 8, 1).threads, 2);
  EXPECT_EQ(resolve_threads("", 2, 8, 1).source, "THREADS card");
  EXPECT_EQ(resolve_threads(nullptr, 0, 8, 1).threads, 8);
  EXPECT_EQ(resolve_threads(nullptr, 0, 8, 3).threads, 2);  // 8 hardware threads, 3 ranks on the node
  EXPECT_EQ(resolve_threads(nullptr, 0, 2, 4).threads, 1);  // oversubscribed: at least one
  EXPECT_EQ(resolve_threads(nullptr, 0, 0, 1).threads, 1);  // hardware_concurrency() unknown
}

TEST(ThreadCount, BadEnvironmentValueIsNamed) {
  for (const char* bad : {"two", "0", "-1", "3x", "257"}) {
    try {
      resolve_threads(bad, 0, 2, 1);
      ADD_FAILURE() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("IMRA_THREADS = '" + std::string(bad) + "'"), std::string::npos);
    }
  }
}

}  // namespace imra::app
