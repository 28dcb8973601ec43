#pragma once
// What a deck asks IMRA to do with the rotor model.
#include <string>
#include <vector>

#include "model/forward_flight.hpp"
#include "model/plot_request.hpp"
#include "model/rotor_model.hpp"
#include "model/structural_options.hpp"
#include "model/subcase.hpp"

namespace imra::model {

enum class TunedStiffness { EiFlap, EiLag, Gj };

// The TUNE card's name of a tuned stiffness.
inline const char* tuned_stiffness_name(TunedStiffness p) {
  switch (p) {
    case TunedStiffness::EiFlap: return "EIFLAP";
    case TunedStiffness::EiLag: return "EILAG";
    case TunedStiffness::Gj: return "GJ";
  }
  return "?";
}

struct TuneTarget {
  std::string mode_label;   // "FLAP1", "LAG2", "TORS1"
  double target = 0.0;      // per rev
  TunedStiffness param = TunedStiffness::EiFlap;
};

struct ModeSelection {
  int n_lag = 2, n_flap = 3, n_torsion = 1;
  double pitch = 0.0;  // collective pitch of the modal analysis, rad
  int n_print = 10;
  // Convergence of the Floquet exponents with the basis (doc/theory/modal-basis-convergence.md):
  // the stability points re-solved with check_add and 2 check_add more modes of each kind.
  bool check = false;
  int check_add = 1;
  double check_tolerance = 0.02;  // relative change of Re eta (absolute below 1e-4 per rev)
};

struct FanPlotRequest {
  bool requested = false;
  double speed_min = 0.0, speed_max = 1.2;  // / nominal rotor speed
  int steps = 12;
};

struct AnalysisCase {
  std::string name;        // file stem of the deck: names <case>.out and <case>.json
  std::string title;
  RotorModel rotor;
  int n_elements = 10;
  // Threads inside the case: the THREADS card's N (0: not given); the run driver replaces
  // it by the count it resolves (IMRA_THREADS, the card, the hardware; app/thread_count.hpp).
  int threads = 0;
  ModeSelection modes;
  FanPlotRequest fan;
  std::vector<TuneTarget> tune;
  std::vector<PlotRequest> plots;
  StructuralOptions structure;
  std::vector<StaticLoadCase> statics;
  ForwardFlightCase forward;  // TRIM card: trim, periodic response, Floquet, sweep
  std::vector<Subcase> subcases;
  bool report_timing = false;     // CPUTIME card: CPU times in the listing and the results  // SUBCASE cards, in ID order (empty: the deck is one configuration)
};

}  // namespace imra::model
