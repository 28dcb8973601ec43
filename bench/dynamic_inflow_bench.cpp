// Dynamic inflow (doc/theory/dynamic-inflow.md): the cost of a stability point of the main job,
// decks/baseline.deck (6 modes, fully implicit path, mu = 0.3, propulsive trim with uniform
// momentum inflow, QL on 72 azimuths, Floquet), without and with the three Pitt-Peters inflow
// states (DYNINF PITT, CYCLIC closure) and with the Peters-He states (DYNINF PETERS, CYCLIC closure, the
// default truncation (3, 3): 10 states; (4, 4): 15), side by side, on one thread. The setup (not timed) reads
// the deck, tunes the blade, computes its rotating modes and the converged point.
//   BM_InflowStateMatrices/states:S  state_matrices at the 72 azimuths of the converged response
//                                    (S = 0: 2n = 12 states; S = 3: Pitt-Peters, 2n + 3 = 15, the inflow
//                                    blocks; S = 10, 15: Peters-He (3, 3), (4, 4), 22 and 27 states)
//   BM_InflowFloquet/states:S        floquet_stability on the converged response (72 linearizations +
//                                    the transition matrix of 2n + S columns)
//   BM_InflowStabilityPoint/states:S/pitt_trim:P  solve_forward_flight of the deck's point (trim + QL +
//                                    Floquet); P = 1: DYNINF BASE PITT, the trim and response on the steady
//                                    Pitt-Peters inflow (its moments iterated with the trim corrections),
//                                    P = 0: BASE MOMENT, the trim on the deck's uniform momentum inflow;
//                                    S = 10: the Peters-He (3, 3) states in the Floquet analysis
// Wall-clock (real) time; the CPU time of the whole process is reported beside it.
#include <benchmark/benchmark.h>

#include <iostream>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include "app/run_case.hpp"
#include "baseline_point.hpp"
#include "solve/dynamic_inflow_point.hpp"
#include "solve/forward_flight.hpp"
#include "solve/parallel_equations.hpp"
#include "solve/quasilinearization.hpp"
#include "solve/stability.hpp"

namespace {

using namespace imra;

struct Setup : bench::BaselinePoint {
  std::unique_ptr<solve::BladeEquations> eq;
  // By the number of inflow states (3: Pitt-Peters; 10, 15: Peters-He): the blade and the point's flight
  // state with the inflow-state equations.
  std::map<int, std::unique_ptr<solve::BladeEquations>> eq_states;
  std::map<int, solve::FlightState> flight_states;
};

model::DynamicInflowSpec spec_of(int states) {
  model::DynamicInflowSpec spec;
  spec.model = states == 3 ? model::DynamicInflowModel::PittPeters : model::DynamicInflowModel::PetersHe;
  spec.harmonics = spec.highest_power = states == 15 ? 4 : 3;
  return spec;
}

const Setup& setup() {
  static std::unique_ptr<Setup> s;
  if (s) return *s;
  s = std::make_unique<Setup>();
  bench::solve_baseline_point(*s, "inflow bench");
  solve::AeroOptions ao;
  s->eq = std::make_unique<solve::BladeEquations>(s->ac.rotor, s->modes, s->basis, s->ac.n_elements, s->ac.structure,
                                                  ao);
  for (int k : {3, 10, 15}) {
    const model::DynamicInflowSpec spec = spec_of(k);
    ao.inflow_states = solve::dynamic_inflow_model(spec, solve::disk_flow(s->point.flight)).labels();
    if (static_cast<int>(ao.inflow_states.size()) != k) throw std::logic_error("inflow bench: state count");
    s->eq_states[k] = std::make_unique<solve::BladeEquations>(s->ac.rotor, s->modes, s->basis, s->ac.n_elements,
                                                              s->ac.structure, ao);
    s->flight_states[k] = s->point.flight;
    s->flight_states[k].inflow_states =
        solve::dynamic_inflow_point(*s->eq_states[k], s->point.flight, s->point.response, spec).equations;
  }
  return *s;
}

const solve::BladeEquations& equations(const Setup& s, int states) { return states ? *s.eq_states.at(states) : *s.eq; }
const solve::FlightState& flight(const Setup& s, int states) {
  return states ? s.flight_states.at(states) : s.point.flight;
}

void bm_state_matrices(benchmark::State& st) {
  const Setup& s = setup();
  const int k = static_cast<int>(st.range(0));
  for (auto _ : st)
    benchmark::DoNotOptimize(solve::state_matrices(equations(s, k), flight(s, k), s.point.response).data());
}

void bm_floquet(benchmark::State& st) {
  const Setup& s = setup();
  const int k = static_cast<int>(st.range(0));
  const solve::ParallelEquations one(1);
  solve::StabilityOptions o;
  o.parallel = &one;
  for (auto _ : st)
    benchmark::DoNotOptimize(solve::floquet_stability(equations(s, k), flight(s, k), s.point.response, o).modes.data());
}

void bm_point(benchmark::State& st) {
  const Setup& s = setup();
  model::AnalysisCase ac = s.ac;
  if (st.range(0)) {
    const model::DynamicInflowSpec spec = spec_of(static_cast<int>(st.range(0)));
    ac.forward.dynamic_inflow.model = spec.model;
    ac.forward.dynamic_inflow.harmonics = spec.harmonics;
    ac.forward.dynamic_inflow.highest_power = spec.highest_power;
  }
  ac.forward.dynamic_inflow.steady_base = st.range(1) != 0;
  for (auto _ : st) {
    const solve::ForwardFlightResults r = solve::solve_forward_flight(ac, ac.rotor, s.modes, s.basis);
    if (!r.points.front().ok()) throw std::runtime_error("inflow bench: the point failed");
    benchmark::DoNotOptimize(r.points.data());
  }
}

}  // namespace

BENCHMARK(bm_state_matrices)->Name("BM_InflowStateMatrices")->ArgName("states")->Arg(0)->Arg(3)->Arg(10)->Arg(15)
    ->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(bm_floquet)->Name("BM_InflowFloquet")->ArgName("states")->Arg(0)->Arg(3)->Arg(10)->Arg(15)
    ->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(bm_point)->Name("BM_InflowStabilityPoint")->ArgNames({"states", "pitt_trim"})->Args({0, 0})->Args({3, 0})
    ->Args({3, 1})->Args({10, 1})
    ->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime()->Iterations(1);

BENCHMARK_MAIN();
