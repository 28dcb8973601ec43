#pragma once
// The outputs of one run (listing, results, CSV tables, figures) written as one
// unit (doc/user-guide.md, "Outputs"): every file goes first into a staging
// folder OUT/.<case>.partial-<pid>/; when all are complete the folder is renamed
// to OUT/.<case>.commit-<pid>/ (the commit point), then each file is renamed over
// its target and the folder removed. A failure before the commit point removes
// the staging folder and leaves the old set untouched; a run killed after it is
// finished (rolled forward) by the next run of the same case, a staging folder
// left by a killed run is removed by it.
#include <string>
#include <vector>

namespace imra::report {

class OutputSet {
 public:
  // Recovers what a killed run of `case_name` left in `out_dir`, then creates the
  // staging folder. Throws std::runtime_error naming the path on failure.
  OutputSet(std::string out_dir, std::string case_name);
  ~OutputSet();  // removes the staging folder unless committed
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  const std::string& staging_dir() const { return staging_; }
  // Writes (and flushes to disk) one file of the set; throws naming the final path.
  void add(const std::string& file_name, const std::string& contents);
  // Makes the set visible; throws naming the path on failure (before the commit
  // point nothing has changed; after it the next run finishes the renames).
  void commit();

 private:
  std::string out_dir_, case_, staging_;
  bool committed_ = false;
};

// Finishes or removes what killed runs of `case_name` left in `out_dir` (their
// process is gone): committed sets are rolled forward, staging folders and stray
// temporary files removed. Returns the entries it handled (for messages and tests).
std::vector<std::string> recover_output_set(const std::string& out_dir, const std::string& case_name);

}  // namespace imra::report
