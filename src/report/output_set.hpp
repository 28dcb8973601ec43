#pragma once
// The outputs of one run (listing, results, CSV tables, figures) written as one
// unit (doc/user-guide.md, "Outputs"). Every file of a run goes into its own run
// folder OUT/.<case>.run-<pid>-<stamp>/. The user-visible names are symbolic links
// through one link per case:
//     OUT/<case>.set   -> .<case>.run-<pid>-<stamp>        (the current set)
//     OUT/<case>.json  -> <case>.set/<case>.json          (and so for every file)
// commit() makes the links of the new set's names (a new name dangles until the
// switch), then switches OUT/<case>.set to the new run folder by one rename: the
// commit point. Before it every name shows the old set, after it the new set; no
// moment shows a mixture, whatever kills the run. Afterwards the old run folder and
// the links of names the new set does not have are removed. A failure before the
// commit point removes the run folder and the links it made; what a killed run left
// (its run folder, temporary links, dangling names) is removed by the next run of
// the same case.
#include <string>
#include <vector>

namespace imra::report {

class OutputSet {
 public:
  // Removes what killed runs of `case_name` left in `out_dir`, then creates the
  // run folder. Throws std::runtime_error naming the path on failure.
  OutputSet(std::string out_dir, std::string case_name);
  ~OutputSet();  // removes the run folder (and the links made for it) unless committed
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  // The run folder; files written there directly (figures) join the set.
  const std::string& staging_dir() const { return staging_; }
  // Writes (and flushes to disk) one file of the set; throws naming the final path.
  void add(const std::string& file_name, const std::string& contents);
  // Makes the set visible; throws naming the path on failure (before the commit
  // point nothing visible has changed).
  void commit();

 private:
  std::string out_dir_, case_, run_name_, staging_;
  std::vector<std::string> made_links_;  // names whose link this run created (removed on failure)
  bool committed_ = false;
};

// The name of the link that selects the current set of `case_name`: "<case>.set".
std::string output_set_link(const std::string& case_name);

// Removes what killed runs of `case_name` left in `out_dir` (their process is gone):
// run folders that are not the current set, temporary links, names whose link
// dangles, and stray temporary files of write_file_atomically. Returns the entries
// it removed (for messages and tests).
std::vector<std::string> recover_output_set(const std::string& out_dir, const std::string& case_name);

}  // namespace imra::report
