// The crash report of every component and of bilateral_container: a fatal signal names the
// signal and the thread (in the container, the component's), then the process dies of that
// signal as it would without the report (status 128 + signal, a core where enabled).
#include <gtest/gtest.h>

#include <csignal>
#include <thread>

#include "bilateral_dds/shutdown.hpp"

namespace bd = bilateral::dds;

namespace {
void crash_in_named_thread(int sig) {
  bd::install_crash_report();
  std::thread t([sig] {
    bd::name_this_thread("uav_sim");
    std::raise(sig);  // to this thread, as a fault in it would be
  });
  t.join();
}
}  // namespace

TEST(CrashReportDeathTest, ASegfaultNamesTheThreadAndStillDiesOfSigsegv) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(crash_in_named_thread(SIGSEGV), testing::KilledBySignal(SIGSEGV),
              "fatal signal SIGSEGV in thread 'uav_sim'; backtrace:");
}

TEST(CrashReportDeathTest, AnAbortIsReportedAndStillDiesOfSigabrt) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(crash_in_named_thread(SIGABRT), testing::KilledBySignal(SIGABRT),
              "fatal signal SIGABRT in thread 'uav_sim'");
}

TEST(CrashReport, ThreadNamesAreCutToTheKernelsFifteenCharacters) {
  std::thread t([] {
    bd::name_this_thread("position_controller");
    char name[17] = {0};
    pthread_getname_np(pthread_self(), name, sizeof name);
    EXPECT_STREQ(name, "position_contro");
  });
  t.join();
}
