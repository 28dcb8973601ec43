#include "report/output_set.hpp"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <unistd.h>

namespace imra::report {

namespace {

namespace fs = std::filesystem;

constexpr const char* kRun = ".run-";    // .<case>.run-<pid>-<stamp>/  a run folder
constexpr const char* kSwitch = ".set-"; // .<case>.set-<pid>           the new <case>.set link before its rename
constexpr const char* kLink = ".link-";  // .<case>.link-<pid>-<n>      a new name's link before its rename

[[noreturn]] void fail(const std::string& path, int err) {
  throw std::runtime_error("cannot write '" + path + "': " + std::strerror(err));
}

// fsync of a folder, so that the entries made inside it survive a crash.
void sync_dir(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

bool process_alive(long pid) { return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

// "<prefix><digits>[-...]" -> the pid, else -1.
long pid_after(const std::string& name, const std::string& prefix) {
  if (name.rfind(prefix, 0) != 0 || name.size() == prefix.size()) return -1;
  long pid = 0;
  size_t i = prefix.size();
  for (; i < name.size() && name[i] != '-'; ++i) {
    if (name[i] < '0' || name[i] > '9' || pid > 100000000) return -1;
    pid = pid * 10 + (name[i] - '0');
  }
  return i == prefix.size() ? -1 : pid;
}

// The target of a symbolic link, or "" if `p` is not one.
std::string link_target(const fs::path& p) {
  std::error_code ec;
  if (!fs::is_symlink(fs::symlink_status(p, ec))) return {};
  const fs::path t = fs::read_symlink(p, ec);
  return ec ? std::string() : t.string();
}

// Points `name` (in out_dir) at `target` by a temporary link renamed over it (one step).
void place_link(const fs::path& out_dir, const std::string& name, const std::string& target, const std::string& tmp) {
  const fs::path tmp_path = out_dir / tmp, final_path = out_dir / name;
  ::unlink(tmp_path.c_str());
  if (::symlink(target.c_str(), tmp_path.c_str()) != 0) fail(final_path.string(), errno);
  if (std::rename(tmp_path.c_str(), final_path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp_path.c_str());
    fail(final_path.string(), err);
  }
}

// The links of this case's names (<name> -> <case>.set/<name>) whose file the current set lacks.
std::vector<fs::path> dangling_names(const fs::path& out_dir, const std::string& case_name) {
  std::vector<fs::path> r;
  const std::string through = output_set_link(case_name) + "/";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(out_dir, ec)) {
    const std::string t = link_target(e.path());
    if (t.rfind(through, 0) != 0 || t.find('/', through.size()) != std::string::npos) continue;
    if (!fs::exists(out_dir / t, ec)) r.push_back(e.path());
  }
  return r;
}

}  // namespace

std::string output_set_link(const std::string& case_name) { return case_name + ".set"; }

std::vector<std::string> recover_output_set(const std::string& out_dir, const std::string& case_name) {
  std::vector<std::string> handled;
  std::error_code ec;
  if (!fs::is_directory(out_dir, ec)) return handled;
  const std::string dot = "." + case_name;
  const std::string current = link_target(fs::path(out_dir) / output_set_link(case_name));
  std::vector<fs::path> stale;
  for (const auto& e : fs::directory_iterator(out_dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind(dot, 0) != 0) continue;
    long pid = -1;
    for (const char* kind : {kRun, kSwitch, kLink})
      if (pid < 0) pid = pid_after(n, dot + kind);
    if (pid > 0) {
      if (!process_alive(pid) && n != current) stale.push_back(e.path());
    } else if (size_t t = n.rfind(".tmp"); t != std::string::npos) {
      // write_file_atomically's temporaries of this case's files: .<case>....tmp<pid>
      if (long p3 = pid_after(n.substr(t), ".tmp"); p3 > 0 && !process_alive(p3)) stale.push_back(e.path());
    }
  }
  for (const auto& s : stale) {
    fs::remove_all(s, ec);
    handled.push_back(s.string());
  }
  // Names a killed run made for its set and never switched to (their links dangle).
  for (const auto& d : dangling_names(out_dir, case_name)) {
    fs::remove(d, ec);
    handled.push_back(d.string());
  }
  if (!handled.empty()) sync_dir(out_dir);
  return handled;
}

OutputSet::OutputSet(std::string out_dir, std::string case_name) : out_dir_(std::move(out_dir)), case_(std::move(case_name)) {
  std::error_code ec;
  fs::create_directories(out_dir_, ec);
  if (ec) throw std::runtime_error("cannot create the output folder '" + out_dir_ + "': " + ec.message());
  recover_output_set(out_dir_, case_);
  // The pid says whose folder it is (recovery), the stamp keeps a reused pid from meeting an old folder.
  const auto stamp = std::chrono::system_clock::now().time_since_epoch().count();
  run_name_ = "." + case_ + kRun + std::to_string(::getpid()) + "-" + std::to_string(stamp);
  staging_ = (fs::path(out_dir_) / run_name_).string();
  if (!fs::create_directory(staging_, ec) || ec) fail(staging_, ec ? ec.value() : EEXIST);
}

OutputSet::~OutputSet() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
  for (const auto& n : made_links_) fs::remove(fs::path(out_dir_) / n, ec);
}

void OutputSet::add(const std::string& file_name, const std::string& contents) {
  const std::string final_path = (fs::path(out_dir_) / file_name).string();
  const std::string path = (fs::path(staging_) / file_name).string();
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) fail(final_path, errno);
  const bool ok = std::fwrite(contents.data(), 1, contents.size(), f) == contents.size() && std::fflush(f) == 0 &&
                  ::fsync(fileno(f)) == 0;
  const int err = errno;
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) fail(final_path, ok ? errno : err);
}

void OutputSet::commit() {
  const fs::path out(out_dir_);
  const std::string set_link = output_set_link(case_);
  const std::string pid = std::to_string(::getpid());
  sync_dir(staging_);
  // 1. Every name of the new set is a link through <case>.set (a name new to this case
  //    dangles until the switch: it shows nothing rather than a file of another set).
  std::error_code ec;
  int n = 0;
  for (const auto& e : fs::directory_iterator(staging_, ec)) {
    const std::string name = e.path().filename().string();
    const std::string target = set_link + "/" + name;
    if (link_target(out / name) == target) continue;
    place_link(out, name, target, "." + case_ + kLink + pid + "-" + std::to_string(n++));
    made_links_.push_back(name);
  }
  if (ec) fail(staging_, ec.value());
  sync_dir(out_dir_);
  // 2. The commit point: <case>.set names the new run folder, by one rename.
  const std::string previous = link_target(out / set_link);
  place_link(out, set_link, run_name_, "." + case_ + kSwitch + pid);
  committed_ = true;
  sync_dir(out_dir_);
  // 3. Tidy: the names the new set does not have, and the previous run folder.
  for (const auto& d : dangling_names(out, case_)) fs::remove(d, ec);
  if (!previous.empty() && previous != run_name_ && previous.rfind("." + case_ + kRun, 0) == 0 &&
      previous.find('/') == std::string::npos)
    fs::remove_all(out / previous, ec);
  sync_dir(out_dir_);
}

}  // namespace imra::report
