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

// The entries with every run folder of `c` shown as ".c.run-*" (their names carry a pid and a stamp).
std::multiset<std::string> layout(const fs::path& d, const std::string& c) {
  std::multiset<std::string> r;
  for (const auto& n : entries(d)) r.insert(n.rfind("." + c + ".run-", 0) == 0 ? "." + c + ".run-*" : n);
  return r;
}
// What a folder holds after a committed run of case `c` that wrote c.json and c.out.
std::multiset<std::string> one_set(const std::string& c) { return {c + ".json", c + ".out", c + ".set", "." + c + ".run-*"}; }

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

// run_deck in a child process (its pid is gone afterwards, as a previous run's is); its exit code.
int run_in_child(const fs::path& deck, const fs::path& out) {
  const pid_t child = ::fork();
  if (child == 0) {
    std::ostringstream co, ce;
    ::_exit(run_deck(deck.string(), out.string(), false, co, ce));
  }
  int st = 0;
  ::waitpid(child, &st, 0);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

struct Set {
  std::string json, out;
  bool operator==(const Set&) const = default;
};
Set read_set(const fs::path& d) { return {slurp(d / "case.json"), slurp(d / "case.out")}; }
}  // namespace

TEST(OutputSet, NothingChangesUntilCommit) {
  const testing::UniqueTempDir tmp("imra_output_set");
  {
    OutputSet set(tmp.path().string(), "c");
    set.add("c.json", "old json");
    set.add("c.out", "old listing");
    set.commit();
  }
  EXPECT_EQ(layout(tmp.path(), "c"), one_set("c"));
  {
    OutputSet set(tmp.path().string(), "c");
    set.add("c.json", "new json");
    set.add("c.out", "new listing");
    set.add("c_tip.csv", "new table");
    EXPECT_EQ(slurp(tmp / "c.json"), "old json");
    // destroyed without commit: a failure before the commit point
  }
  EXPECT_EQ(slurp(tmp / "c.json"), "old json");
  EXPECT_EQ(slurp(tmp / "c.out"), "old listing");
  EXPECT_EQ(layout(tmp.path(), "c"), one_set("c"));
  {
    OutputSet set(tmp.path().string(), "c");
    set.add("c.json", "new json");
    set.add("c_tip.csv", "new table");
    set.commit();
  }
  // The new set replaces the old one whole: c.out, which it lacks, is gone.
  EXPECT_EQ(slurp(tmp / "c.json"), "new json");
  EXPECT_EQ(slurp(tmp / "c_tip.csv"), "new table");
  EXPECT_EQ(layout(tmp.path(), "c"), (std::multiset<std::string>{"c.json", "c_tip.csv", "c.set", ".c.run-*"}));
  // The names a user scripts around are links through the one switched link.
  EXPECT_EQ(fs::read_symlink(tmp / "c.json").string(), "c.set/c.json");
  EXPECT_EQ(fs::read_symlink(tmp / "c.set").string().rfind(".c.run-", 0), 0u);
}

// An output folder of the older layout (plain files): the first run replaces them by its set.
TEST(OutputSet, PlainFilesOfTheOlderLayoutAreReplaced) {
  const testing::UniqueTempDir tmp("imra_output_plain");
  put(tmp / "c.json", "old json");
  put(tmp / "c.out", "old listing");
  {
    OutputSet set(tmp.path().string(), "c");
    set.add("c.json", "new json");
    set.add("c.out", "new listing");
    set.commit();
  }
  EXPECT_EQ(slurp(tmp / "c.json"), "new json");
  EXPECT_EQ(slurp(tmp / "c.out"), "new listing");
  EXPECT_EQ(layout(tmp.path(), "c"), one_set("c"));
}

// What killed runs leave: run folders that are not the current set, temporary links,
// names that dangle and stray temporaries of the same case are removed; the current
// set, another case's files and a live process's run folder are untouched.
TEST(OutputSet, NextRunRemovesWhatKilledRunsLeft) {
  const testing::UniqueTempDir tmp("imra_output_recover");
  const std::string dead = std::to_string(dead_pid());
  {
    OutputSet set(tmp.path().string(), "c");
    set.add("c.json", "json");
    set.add("c.out", "listing");
    set.commit();
  }
  fs::create_directory(tmp / (".c.run-" + dead + "-17"));
  put(tmp / (".c.run-" + dead + "-17") / "c.json", "half");
  fs::create_symlink(".c.run-" + dead + "-17", tmp / (".c.set-" + dead));
  fs::create_symlink("c.set/c_tip.csv", tmp / (".c.link-" + dead + "-0"));
  fs::create_symlink("c.set/c_tip.csv", tmp / "c_tip.csv");  // made before a switch that never came
  put(tmp / (".c.json.tmp" + dead), "half");
  put(tmp / "other.json", "another case");
  fs::create_directory(tmp / (".other.run-" + dead + "-1"));
  const auto handled = recover_output_set(tmp.path().string(), "c");
  EXPECT_EQ(handled.size(), 5u);
  EXPECT_EQ(slurp(tmp / "c.json"), "json");
  EXPECT_EQ(slurp(tmp / "c.out"), "listing");
  std::multiset<std::string> want = one_set("c");
  want.insert({"other.json", ".other.run-" + dead + "-1"});
  EXPECT_EQ(layout(tmp.path(), "c"), want);
  // A run folder of a live process (this one) is left alone.
  fs::create_directory(tmp / (".c.run-" + std::to_string(::getpid()) + "-5"));
  EXPECT_TRUE(recover_output_set(tmp.path().string(), "c").empty());
}

// kill -9 at any moment of a run leaves the old set or the new set, whole, at once (no
// recovery needed to read it), and the next run's recovery leaves nothing else.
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
    // The old set, written by another process (as the previous run of a case always is).
    put(deck, small_deck("old"));
    ASSERT_EQ(run_in_child(deck, out), kExitOk);
    put(deck, small_deck("new"));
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
    // What a user reads right after the kill: the old set or the new set, never a mixture.
    const Set seen = read_set(out);
    EXPECT_TRUE(seen == old_set || seen == new_set) << "a mixed or partial set after a kill at " << delay.count() << " us";
    recover_output_set(out.string(), "case");
    const Set s = read_set(out);
    EXPECT_TRUE(s == seen) << "recovery changed the visible set after a kill at " << delay.count() << " us";
    saw_old += s == old_set;
    saw_new += s == new_set;
    EXPECT_EQ(layout(out, "case"), one_set("case")) << "stray files after recovery";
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
      auto clean = [&](const std::multiset<std::string>& want) {
        return !fs::exists(out) ? want.empty() : layout(out, "case") == want;
      };
      if (rc1 == kExitOutputError) {
        if (ce.str().find(out.string()) == std::string::npos) ::_exit(10);  // the message names the path
        ::_exit(clean({}) ? 1 : 11);
      }
      if (rc1 != kExitOk || !(read_set(out) == a) || !clean(one_set("case"))) ::_exit(12);
      put(deck, small_deck("second"));
      const int rc2 = run_deck(deck.string(), out.string(), false, co, ce);
      if (rc2 == kExitOutputError) ::_exit(read_set(out) == a && clean(one_set("case")) ? 2 : 13);
      ::_exit(rc2 == kExitOk && read_set(out) == b && clean(one_set("case")) ? 0 : 14);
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
