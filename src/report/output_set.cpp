#include "report/output_set.hpp"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <stdexcept>
#include <unistd.h>

namespace imra::report {

namespace {

namespace fs = std::filesystem;

constexpr const char* kPartial = ".partial-";
constexpr const char* kCommit = ".commit-";

[[noreturn]] void fail(const std::string& path, int err) {
  throw std::runtime_error("cannot write '" + path + "': " + std::strerror(err));
}

// fsync of a folder, so that renames inside it survive a crash.
void sync_dir(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

bool process_alive(long pid) { return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

// "<prefix><digits>" -> the pid, else -1.
long pid_after(const std::string& name, const std::string& prefix) {
  if (name.rfind(prefix, 0) != 0 || name.size() == prefix.size()) return -1;
  long pid = 0;
  for (size_t i = prefix.size(); i < name.size(); ++i) {
    if (name[i] < '0' || name[i] > '9' || pid > 100000000) return -1;
    pid = pid * 10 + (name[i] - '0');
  }
  return pid;
}

// Moves every file of a committed folder over its target, then removes the folder.
void roll_forward(const fs::path& commit_dir, const fs::path& out_dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(commit_dir, ec)) {
    const fs::path target = out_dir / e.path().filename();
    if (std::rename(e.path().c_str(), target.c_str()) != 0) fail(target.string(), errno);
  }
  sync_dir(out_dir.string());
  fs::remove_all(commit_dir, ec);
}

}  // namespace

std::vector<std::string> recover_output_set(const std::string& out_dir, const std::string& case_name) {
  std::vector<std::string> handled;
  std::error_code ec;
  if (!fs::is_directory(out_dir, ec)) return handled;
  const std::string dot = "." + case_name;
  std::vector<fs::path> commits, stale;
  for (const auto& e : fs::directory_iterator(out_dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind(dot, 0) != 0) continue;
    if (long pid = pid_after(n, dot + kCommit); pid > 0 && !process_alive(pid)) commits.push_back(e.path());
    else if (long p2 = pid_after(n, dot + kPartial); p2 > 0 && !process_alive(p2)) stale.push_back(e.path());
    else if (size_t t = n.rfind(".tmp"); t != std::string::npos) {
      // write_file_atomically's temporaries of this case's files: .<case>....tmp<pid>
      if (long p3 = pid_after(n.substr(t), ".tmp"); p3 > 0 && !process_alive(p3)) stale.push_back(e.path());
    }
  }
  for (const auto& c : commits) {
    roll_forward(c, out_dir);
    handled.push_back(c.string());
  }
  for (const auto& s : stale) {
    fs::remove_all(s, ec);
    handled.push_back(s.string());
  }
  return handled;
}

OutputSet::OutputSet(std::string out_dir, std::string case_name) : out_dir_(std::move(out_dir)), case_(std::move(case_name)) {
  std::error_code ec;
  fs::create_directories(out_dir_, ec);
  if (ec) throw std::runtime_error("cannot create the output folder '" + out_dir_ + "': " + ec.message());
  recover_output_set(out_dir_, case_);
  staging_ = (fs::path(out_dir_) / ("." + case_ + kPartial + std::to_string(::getpid()))).string();
  fs::remove_all(staging_, ec);
  if (!fs::create_directory(staging_, ec) || ec) fail(staging_, ec ? ec.value() : EEXIST);
}

OutputSet::~OutputSet() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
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
  sync_dir(staging_);
  const std::string commit_dir = (fs::path(out_dir_) / ("." + case_ + kCommit + std::to_string(::getpid()))).string();
  if (std::rename(staging_.c_str(), commit_dir.c_str()) != 0) fail(commit_dir, errno);
  committed_ = true;  // from here on the new set is the one that will be seen
  sync_dir(out_dir_);
  roll_forward(commit_dir, out_dir_);
}

}  // namespace imra::report
