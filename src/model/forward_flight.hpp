#pragma once
// What a deck asks of the forward-flight analysis (cards TRIM, PERIOD,
// FLOQUET, SWEEP, AIRFOIL and the flight condition): trim, periodic response,
// Floquet stability, and a sweep of one parameter (doc/user-guide.md).
#include <optional>
#include <memory>
#include <string>
#include <vector>

namespace imra::aero {
class AirfoilTable;  // aero/airfoil_table.hpp
}

namespace imra::model {

enum class TrimKind { Prescribed, WindTunnel, Propulsive };
enum class WindTunnelTarget { Flapping, HubMoments };
enum class InflowModel { Uniform, Drees, None, Given };

struct TrimSpec {
  TrimKind kind = TrimKind::Propulsive;
  WindTunnelTarget target = WindTunnelTarget::Flapping;
  InflowModel inflow = InflowModel::Uniform;
  double weight_coefficient = 0.005;  // C_W (propulsive) or C_T target (wind tunnel)
  double flat_plate = 0.0;            // fuselage equivalent flat-plate area / disk area, f / (pi R^2)
  double x_cg = 0.0, h_cg = 0.0;      // c.g. aft of the shaft and below the hub, / R
  double shaft_angle = 0.0;           // alpha_s, rad, forward tilt (wind tunnel, prescribed; propulsive: start)
  double lateral_angle = 0.0;         // phi_s, rad
  double theta0 = 0.0, theta1c = 0.0, theta1s = 0.0;  // rad: prescribed, or the starting guess
  double given_inflow = 0.0;          // lambda_i of INFLOW GIVEN (uniform, positive down)
  double tolerance = 1e-8;
  int max_iterations = 60;
};

enum class ResponseMethod { Quasilinearization, HarmonicBalance, TimeIntegration };

struct ResponseSpec {
  ResponseMethod method = ResponseMethod::Quasilinearization;
  int harmonics = 6;          // harmonic balance (also the trim's periodic response)
  int azimuths = 72;          // quasilinearization grid / output azimuths
  double tolerance = 1e-8;    // on max |R| and on the update
  int max_iterations = 30;
  bool cross_check = false;   // also run the other two methods and report the differences
  int max_revolutions = 400;  // time integration
};

// AUTO: the eigenvalues of the constant state matrix in an axisymmetric condition
// (doc/theory/constant-coefficient-exponents.md), else the transition matrix; FLOQUET:
// always the transition matrix.
enum class StabilityRoute { Automatic, Floquet };

struct StabilitySpec {
  bool requested = false;
  double tolerance = 1e-11;   // CVODE relative tolerance of the transition matrix
  StabilityRoute route = StabilityRoute::Automatic;
  bool magnus = true;         // the transition matrix by the Magnus integrator (else CVODE Adams)
};

struct AeroSpec {
  std::string c81_file;       // absolute path of a C81 table (empty: the linear airfoil), for messages
  std::string c81_sha256;     // of the table's bytes as the deck was read (listing, results)
  // The table, parsed once by the deck builder (solvers do no file I/O); null: the linear airfoil.
  std::shared_ptr<const aero::AirfoilTable> table;
  double tip_loss = 1.0;      // B
  double tip_mach = 0.0;      // Omega R / a (tables)
  bool noncirculatory = true;
  bool quarter_chord = false;  // angle of attack at the quarter chord (no pitch-rate term); default 3/4 chord
  bool reverse_flow = true;    // false: the normal-flow lift continued over the reversed region
  bool radial_drag = false;    // the spanwise component of the profile drag
  // AIRSTAT card: attached-flow airfoil states at this many stations in the stability analysis (0: none),
  // their rates b_i multiplied by airfoil_rate_scale (doc/theory/unsteady-airfoil.md, "Coupling to the blade").
  int airfoil_states = 0;
  double airfoil_rate_scale = 1.0;
  // AIRSTAT RESPONSE YES: the periodic response (quasilinearization) carries the states too, and the trim is
  // corrected on its loads (doc/theory/unsteady-airfoil.md, "The states in the response and the trim").
  bool airfoil_states_in_response = false;
};

// HUBLOAD card: the vibratory hub loads of every converged point (doc/theory/vibratory-hub-loads.md).
struct HubLoadsSpec {
  bool requested = false;
  int multiples = 3;  // the pN/rev harmonics reported, p = 1..multiples
};

// DYNINF card: Pitt–Peters dynamic inflow states in the stability problem (doc/theory/dynamic-inflow.md).
// The closure of the single-blade problem: the rotor loads that drive the inflow from the one blade's
// thrust T and flap moment m at its azimuth, C = (k_T T, k_M m cos psi, k_M m sin psi):
//   Coincident (k_T, k_M) = (N, N):    N blades at the reference blade's azimuth (a one-bladed rotor of N times the loads);
//   Collective (N, 0):                 the collective mode group (all blades alike; exact in hover);
//   Cyclic     (0, N / 2):             the cyclic mode group (exact in the quasi-static hover limit).
enum class DynamicInflowModel { None, PittPeters, PetersHe };
enum class InflowClosure { Coincident, Collective, Cyclic, Differential };
struct DynamicInflowSpec {
  DynamicInflowModel model = DynamicInflowModel::None;
  InflowClosure closure = InflowClosure::Cyclic;
  double mass_scale = 1.0;  // factor on the apparent mass M (1: the model's; small: the quasi-static limit)
  // Peters–He (MODEL PETERS): the highest harmonic and the highest power of r of the shapes
  // (aero/peters_he.hpp, doc/theory/peters-he-inflow.md).
  int harmonics = 3, highest_power = 3;
  // BASE PITT (true): the trim and the response fly on the steady Pitt–Peters inflow of the rotor's mean
  // aerodynamic loads, so the steady part of the inflow states is the trim's inflow; BASE MOMENT: on the
  // TRIM card's momentum inflow (UNIFORM or DREES), the states perturbations about it.
  bool steady_base = true;
  // ROTOR YES: also the exponents of all N blades coupled through the states (solve/rotor_inflow_stability.hpp).
  bool rotor = false;
  bool active() const { return model != DynamicInflowModel::None; }
};
inline const char* inflow_closure_name(InflowClosure c) {
  switch (c) {
    case InflowClosure::Coincident: return "coincident blades (k_T = N, k_M = N)";
    case InflowClosure::Collective: return "collective group (k_T = N, k_M = 0)";
    case InflowClosure::Cyclic: return "cyclic group (k_T = 0, k_M = N/2)";
    case InflowClosure::Differential: return "differential group (k_T = 0, k_M = N)";
  }
  return "?";
}

enum class SweepParameter { AdvanceRatio, Weight, PlyAngle, Path, Density };
struct SweepSpec {
  SweepParameter parameter = SweepParameter::AdvanceRatio;
  std::vector<double> values;          // numeric sweeps
  std::vector<std::string> labels;     // PATH sweeps: EXPLICIT, SEMI, IMPLICIT
};

struct ForwardFlightCase {
  bool requested = false;     // a TRIM card is present
  double advance_ratio = 0.0; // V / (Omega R)
  TrimSpec trim;
  ResponseSpec response;
  StabilitySpec stability;
  AeroSpec aero;
  HubLoadsSpec hub_loads;
  DynamicInflowSpec dynamic_inflow;
  std::optional<SweepSpec> sweep;
};

inline const char* trim_kind_name(TrimKind k) {
  switch (k) {
    case TrimKind::Prescribed: return "prescribed controls";
    case TrimKind::WindTunnel: return "wind tunnel";
    case TrimKind::Propulsive: return "propulsive";
  }
  return "?";
}
inline const char* response_method_name(ResponseMethod m) {
  switch (m) {
    case ResponseMethod::Quasilinearization: return "quasilinearization";
    case ResponseMethod::HarmonicBalance: return "harmonic balance";
    case ResponseMethod::TimeIntegration: return "time integration";
  }
  return "?";
}

}  // namespace imra::model
