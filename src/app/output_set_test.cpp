// The output set (report/output_set.hpp) as a run writes it (app/run_case.cpp).
#include "report/output_set.hpp"

#include <gtest/gtest.h>
#include <sched.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "app/run_case.hpp"
#include "testing/file_text.hpp"
#include "testing/unique_temp_dir.hpp"

namespace imra::app {

using report::OutputSet;
using report::recover_output_set;

namespace {
namespace fs = std::filesystem;

std::string slurp(const fs::path& p) { return imra::testing::file_text(p); }
void put(const fs::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }

std::set<std::string> entries(const fs::path& d) {
  std::set<std::string> r;
  for (const auto& e : fs::directory_iterator(d)) r.insert(e.path().filename().string());
  return r;
}

// A pid that is certainly not running: a child that has exited and been reaped.
long dead_pid() {
  const pid_t p = ::fork();
  if (p == 0) ::_exit(0);
  int st = 0;
  ::waitpid(p, &st, 0);
  return p;
}

// A vacuum modes-only deck (no air, no chord): fast. `title` makes two versions differ.
std::string small_deck(const std::string& title) {
  return "UNITS, NONDIM\nTITLE " + title +
         "\nROTOR, 4, 1.0, 1.0, 0.0, 0.0\n"
         "BLSTA, 0.0, 1.0, 0.009963734922, 0.02990433356, 0.002292111211, , 0.0, 0.025\n"
         "BLSTA, 1.0, 1.0, 0.009963734922, 0.02990433356, 0.002292111211, , 0.0, 0.025\n"
         "MESH, 6\nMODES, 1, 2, 1\nENDDATA\n";
}

struct Set {
  std::string json, out;
  bool operator==(const Set&) const = default;
};
Set read_set(const fs::path& d) { return {slurp(d / "case.json"), slurp(d / "case.out")}; }
}  // namespace

TEST(OutputSet, NothingChangesUntilCommit) {
  const testing::UniqueTempDir tmp("imra_output_set");
  put(tmp / "c.json", "old json");
  put(tmp / "c.out", "old listing");
  {
    OutputSet set(tmp.path().string(), "c");
    set.add("c.json", "new json");
    set.add("c.out", "new listing");
    EXPECT_EQ(slurp(tmp / "c.json"), "old json");
    // destroyed without commit: a failure before the commit point
  }
  EXPECT_EQ(slurp(tmp / "c.json"), "old json");
  EXPECT_EQ(slurp(tmp / "c.out"), "old listing");
  EXPECT_EQ(entries(tmp.path()), (std::set<std::string>{"c.json", "c.out"}));
  {
    OutputSet set(tmp.path().string(), "c");
    set.add("c.json", "new json");
    set.add("c.out", "new listing");
    set.commit();
  }
  EXPECT_EQ(slurp(tmp / "c.json"), "new json");
  EXPECT_EQ(slurp(tmp / "c.out"), "new listing");
  EXPECT_EQ(entries(tmp.path()), (std::set<std::string>{"c.json", "c.out"}));
}

// What a killed run leaves: a committed folder is rolled forward, a staging folder and
// stray temporaries of the same case are removed; another case's files are untouched.
TEST(OutputSet, NextRunFinishesACommittedSetAndRemovesStaleFiles) {
  const testing::UniqueTempDir tmp("imra_output_recover");
  const std::string dead = std::to_string(dead_pid());
  put(tmp / "c.json", "old json");
  put(tmp / "c.out", "old listing");
  fs::create_directory(tmp / (".c.commit-" + dead));
  put(tmp / (".c.commit-" + dead) / "c.json", "new json");  // c.out already renamed:
  put(tmp / "c.out", "new listing");
  fs::create_directory(tmp / (".c.partial-" + dead));
  put(tmp / (".c.partial-" + dead) / "c.json", "half");
  put(tmp / (".c.json.tmp" + dead), "half");
  put(tmp / "other.json", "another case");
  fs::create_directory(tmp / (".other.partial-" + dead));
  const auto handled = recover_output_set(tmp.path().string(), "c");
  EXPECT_EQ(handled.size(), 3u);
  EXPECT_EQ(slurp(tmp / "c.json"), "new json");
  EXPECT_EQ(slurp(tmp / "c.out"), "new listing");
  EXPECT_EQ(entries(tmp.path()),
            (std::set<std::string>{"c.json", "c.out", "other.json", ".other.partial-" + dead}));
  // A staging folder of a live process (this one) is left alone.
  fs::create_directory(tmp / (".c.partial-" + std::to_string(::getpid())));
  EXPECT_TRUE(recover_output_set(tmp.path().string(), "c").empty());
}

// kill -9 at any moment of a run leaves every visible file complete (the old or the new
// version), and after the next run's recovery either the old set or the new set.
TEST(OutputSet, KillNineLeavesTheOldSetOrTheNewSet) {
  const testing::UniqueTempDir tmp("imra_output_kill");
  const fs::path deck = tmp / "case.deck", out = tmp / "out", old_ref = tmp / "old", new_ref = tmp / "new";
  std::ostringstream o, e;
  put(deck, small_deck("old"));
  ASSERT_EQ(run_deck(deck.string(), old_ref.string(), false, o, e), kExitOk) << e.str();
  put(deck, small_deck("new"));
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(run_deck(deck.string(), new_ref.string(), false, o, e), kExitOk) << e.str();
  const double run_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  const Set old_set = read_set(old_ref), new_set = read_set(new_ref);
  ASSERT_NE(old_set.json, new_set.json);
  int saw_old = 0, saw_new = 0;
  constexpr int kTries = 40;
  for (int k = 0; k < kTries; ++k) {
    fs::remove_all(out);
    fs::copy(old_ref, out);
    // Kill times spread over the whole run, a little past its end.
    const auto delay = std::chrono::microseconds(static_cast<long>(run_us * 1.2 * k / kTries));
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      std::ostringstream co, ce;
      ::_exit(run_deck(deck.string(), out.string(), false, co, ce));
    }
    // The last try is not killed: on a loaded machine the forked run can be slower than the
    // timed one, so no kill time is sure to fall after its end; this one shows the new set.
    if (k + 1 < kTries) {
      std::this_thread::sleep_for(delay);
      ::kill(child, SIGKILL);
    }
    int st = 0;
    ::waitpid(child, &st, 0);
    // Every visible file is whole: the old or the new version.
    for (const char* f : {"case.json", "case.out"}) {
      const std::string now = slurp(out / f), was = slurp(old_ref / f), will = slurp(new_ref / f);
      EXPECT_TRUE(now == was || now == will) << f << " is partial after a kill at " << delay.count() << " us";
    }
    recover_output_set(out.string(), "case");
    const Set s = read_set(out);
    EXPECT_TRUE(s == old_set || s == new_set) << "a mixed set after a kill at " << delay.count() << " us";
    saw_old += s == old_set;
    saw_new += s == new_set;
    EXPECT_EQ(entries(out), (std::set<std::string>{"case.json", "case.out"})) << "stray files after recovery";
  }
  EXPECT_GT(saw_new, 0);  // the late kills (and the last, unkilled run) let the run finish
  EXPECT_GT(saw_old, 0);  // the early ones did not
}

// A full disk (a small tmpfs in a private mount namespace; skipped where mounting is not
// permitted) at several sizes: the first run either writes its whole set or fails with
// exit 4 leaving nothing; a second run either replaces the whole set or fails with exit 4
// leaving the first set as it was. No staging folder or temporary file is ever left.
TEST(OutputSet, FullDiskLeavesTheOldSetOrTheNewSet) {
  const testing::UniqueTempDir tmp("imra_output_full");
  const fs::path deck = tmp / "case.deck", disk = tmp / "disk", ref_a = tmp / "a", ref_b = tmp / "b";
  std::ostringstream o, e;
  put(deck, small_deck("first"));
  ASSERT_EQ(run_deck(deck.string(), ref_a.string(), false, o, e), kExitOk) << e.str();
  put(deck, small_deck("second"));
  ASSERT_EQ(run_deck(deck.string(), ref_b.string(), false, o, e), kExitOk) << e.str();
  const Set a = read_set(ref_a), b = read_set(ref_b);
  fs::create_directory(disk);
  // Child exit codes: 0 = both runs wrote, 1 = the first failed cleanly, 2 = the second
  // failed cleanly, 77 = cannot mount here, 10+ = an invariant broken.
  auto trial = [&](int kib) {
    const pid_t child = ::fork();
    if (child == 0) {
      const int flags = ::getuid() == 0 ? CLONE_NEWNS : CLONE_NEWUSER | CLONE_NEWNS;
      if (::unshare(flags) != 0 || ::mount("none", "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0) ::_exit(77);
      const std::string opt = "size=" + std::to_string(kib) + "k";
      if (::mount("tmpfs", disk.c_str(), "tmpfs", 0, opt.c_str()) != 0) ::_exit(77);
      const fs::path out = disk / "out";
      std::ostringstream co, ce;
      put(deck, small_deck("first"));
      const int rc1 = run_deck(deck.string(), out.string(), false, co, ce);
      auto clean = [&](const std::set<std::string>& want) { return !fs::exists(out) ? want.empty() : entries(out) == want; };
      if (rc1 == kExitOutputError) {
        if (ce.str().find(out.string()) == std::string::npos) ::_exit(10);  // the message names the path
        ::_exit(clean({}) ? 1 : 11);
      }
      if (rc1 != kExitOk || !(read_set(out) == a) || !clean({"case.json", "case.out"})) ::_exit(12);
      put(deck, small_deck("second"));
      const int rc2 = run_deck(deck.string(), out.string(), false, co, ce);
      if (rc2 == kExitOutputError) ::_exit(read_set(out) == a && clean({"case.json", "case.out"}) ? 2 : 13);
      ::_exit(rc2 == kExitOk && read_set(out) == b && clean({"case.json", "case.out"}) ? 0 : 14);
    }
    int st = 0;
    ::waitpid(child, &st, 0);
    put(deck, small_deck("second"));
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  };
  std::set<int> outcomes;
  for (int kib : {4, 8, 16, 24, 32, 48, 64, 96, 128, 192, 256, 512, 1024}) {
    const int rc = trial(kib);
    if (rc == 77) GTEST_SKIP() << "cannot mount a tmpfs here (no mount namespace)";
    EXPECT_LE(rc, 2) << "tmpfs of " << kib << " KiB: invariant " << rc << " broken";
    outcomes.insert(rc);
  }
  // The sizes span all three outcomes: nothing fits, one set fits, two sets fit.
  EXPECT_EQ(outcomes, (std::set<int>{0, 1, 2}));
}

}  // namespace imra::app
