#pragma once
// The one table of exit codes of the `imra` command (doc/user-guide.md, "Exit codes").
// The application layer (app/) maps every outcome to one of them.

namespace imra::app {

// Exit codes of the `imra` command (doc/user-guide.md).
enum ExitCode : int {
  kExitOk = 0,
  kExitInputError = 1,     // the deck has errors (all reported)
  kExitUsage = 2,          // bad command line
  kExitSolverFailure = 3,  // a solver did not converge (history reported; one point: nothing written,
                           // a sweep: written with the failed points marked)
  kExitOutputError = 4,    // outputs could not be written
  kExitFigureError = 5,    // a requested figure could not be made (named; no image left behind)
  kExitInternal = 70,      // a bug
};

}  // namespace imra::app
