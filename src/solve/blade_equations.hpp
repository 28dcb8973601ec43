#pragma once
// The nonlinear blade equations of motion in modal coordinates (Celi 1992,
// Eqs. 40 and 46-48): with q = [Phi] y and the rotating modes of the
// foundation as the basis,
//   R(y, y', y'', psi) = [Phi]^T F_S([Phi] y; theta(psi)) + C y'
//                        - [Phi]^T ( Q_I(q, q', q''; psi) + Q_A(q, q', q''; psi) ) = 0
// with F_S the structural operator (structure/), Q_I the implicit inertia
// operator (inertia/section_inertia.hpp) and Q_A the implicit aerodynamic
// operator (aero/section_aerodynamics.hpp), both integrated over the span by
// quadrature; C the modal structural damping (DAMP card) and the root dampers.
// R is linear in y'' (the inertia and apparent-mass loads are), so
//   M(y) y'' = -R(y, y', 0),  M = dR/dy''.
// Derivatives by the chain rule through the local variables (the section loads' local Jacobians written
// out in doubles, or by ad::Gradient passes as the reference) or, for the
// paper's finite-difference results, central differences (STRUCT JACOBIAN FD).
// Also returns the loads the blade puts on the hub (for trim).
//
// The solvers (harmonic balance, quasilinearization, time integration, Floquet)
// see the equations only through their first-order state form
// (doc/theory/blade-equations.md, "First-order state form"):
//   x = (y, y', w),  x' = f(psi, x):  y' = y',  y'' = -M(y, y')^-1 R(y, y', 0),  w' = g(psi, x)
// with w an optional block of extra states that the blade may carry: the states of a finite-state
// inflow model, Pitt–Peters or Peters–He (AeroOptions::inflow_states; aero/finite_state_inflow.hpp,
// doc/theory/dynamic-inflow.md, doc/theory/peters-he-inflow.md), then the 2 N attached-flow airfoil states of N spanwise stations
// (AeroOptions::airfoil_states; aero/indicial_lift.hpp, doc/theory/unsteady-airfoil.md, "Coupling to
// the blade"), else none (extra_states() == 0).
// (doc/theory/blade-equations.md)
#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

#include "ad/time_jet.hpp"
#include "aero/airfoil_table.hpp"
#include "aero/dynamic_inflow.hpp"
#include "aero/indicial_lift.hpp"
#include "aero/section_aerodynamics.hpp"
#include "fem/displacement_field.hpp"
#include "fem/rotating_modes.hpp"
#include "inertia/section_inertia.hpp"
#include "model/rotor_model.hpp"
#include "model/structural_options.hpp"
#include "structure/blade_structural_operator.hpp"

namespace imra::solve {

// Pitch of the blade at azimuth psi: theta0 + theta1c cos psi + theta1s sin psi (rad).
struct PitchControls {
  double theta0 = 0.0, theta1c = 0.0, theta1s = 0.0;
};

// Where the blade is in its rotor: controls, free stream and inflow.
struct FlightState {
  PitchControls controls;
  aero::FreeStream stream;
  // The inflow states' equations M a' + L^-1 a = tau - tau_ref (blades that carry them, AeroOptions::inflow_states).
  aero::InflowStateEquations inflow_states;
  // false: the aerodynamic loads alone (the inflow states' driving loads); internal to BladeEquations.
  bool inertia_loads = true;
  // The airfoil states' upwash deficit delta of each station (empty: none, the quasi-steady
  // loads); internal to BladeEquations (doc/theory/unsteady-airfoil.md, "Coupling to the blade").
  Eigen::VectorXd airfoil_deficits;
};

// The loads of one blade on the hub at one azimuth, in the rotating hub frame
// (x outward, y in the direction of rotation, z up the shaft), force / (m0 Omega^2 R^2),
// moment about the hub centre / (m0 Omega^2 R^3).
struct HubLoads {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
};

struct BladeEvaluation {
  Eigen::VectorXd residual;  // R (n modes)
  HubLoads hub;
};

// R and the hub loads with their derivatives with respect to y, y', y''.
struct BladeLinearization {
  Eigen::VectorXd residual;
  Eigen::MatrixXd K, C, M;      // dR/dy, dR/dy', dR/dy''
  HubLoads hub;
  Eigen::MatrixXd hub_jacobian;  // 6 x 3n: d(force, moment) / d(y, y', y'')
};

// The state equations linearized about a point (x, x') that need not satisfy
// them (an iterate of a periodic solver): with R, K, C, M at (y, y', y''),
//   M dy'' + C dy' + K dy = -R   <=>   x' = A x + b,
//   A = [0 I; -M^-1 K  -M^-1 C],  b = (0, M^-1 (K y + C y' + M y'' - R)).
struct StateLinearization {
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
  BladeLinearization blade;  // R, K, C, M and the hub loads at the point
  Eigen::VectorXd x, xdot;   // the point
  // x' of the linearized equations at a state x1: (y1', M^-1 (K (y - y1) + C (y' - y1') + M y'' - R)).
  Eigen::VectorXd rate(const Eigen::VectorXd& x1) const;
};

struct AeroOptions {
  const aero::AirfoilTable* table = nullptr;  // C81 table, or null for the linear airfoil
  double tip_loss = 1.0;                       // B: no lift outboard of B R
  double tip_mach = 0.0;                       // Omega R / a (tables)
  bool noncirculatory = true;
  bool quarter_chord = false;                  // angle of attack at c/4 (no pitch-rate term); default 3c/4
  bool reverse_flow = true;                    // false: normal-flow lift over the reversed region
  bool radial_drag = false;                    // spanwise component of the profile drag
  bool aerodynamics = true;                    // false: in vacuum (checks)
  // The inflow states of a finite-state model in the extra-state block, by their labels (empty: none;
  // Pitt–Peters: INFL0, INFL1C, INFL1S): perturbations about the flight state's inflow, whose model and
  // equations FlightState::inflow_states gives (it must have as many states).
  std::vector<std::string> inflow_states;
  // Attached-flow airfoil states (Jones' two lag states, aero/indicial_lift.hpp) at this many spanwise
  // stations, each giving the upwash deficit of the load points of its strip (0: none, the
  // quasi-steady loads; doc/theory/unsteady-airfoil.md, "Coupling to the blade").
  int airfoil_states = 0;
  aero::IndicialCoefficients indicial;
  // Gauss points per load interval of the inertia and aerodynamic loads (doc/theory/blade-equations.md,
  // "Load quadrature": the study behind the default).
  int load_gauss_points = 6;
  // The linearizations' local pass by the session-7 forward AD (one ad::Gradient<12> pass per load point)
  // instead of the hand-derived chain rule in doubles (doc/theory/blade-equations.md, "The local pass by
  // tangents"): the reference of the checks, the same numbers to rounding; not a deck card.
  bool reference_local_pass = false;
};

class BladeEquations {
 public:
  // `basis`: indices into modes.modes (fem::select_modal_basis).
  BladeEquations(const model::RotorModel& rotor, const fem::ModalSolution& modes, const std::vector<int>& basis,
                 int n_elements, const model::StructuralOptions& structure, const AeroOptions& aero);
  ~BladeEquations();

  int size() const { return n_; }
  const std::vector<std::string>& mode_labels() const { return labels_; }
  const std::vector<double>& mode_frequencies() const { return frequencies_; }
  const model::RotorModel& rotor() const { return rotor_; }
  bool finite_difference() const { return fd_; }

  // ---- first-order state form: the solvers' interface ----
  int extra_states() const { return inflow_count() + airfoil_count(); }
  // The extra-state block's parts: the inflow states first, then the airfoil states (two per station,
  // station by station from the root: x1 (b1), x2 (b2) of aero/indicial_lift.hpp as deficits, below).
  int inflow_count() const { return static_cast<int>(inflow_labels_.size()); }
  int airfoil_count() const { return 2 * static_cast<int>(stations_.size()); }
  int airfoil_offset() const { return 2 * n_ + inflow_count(); }  // index of the first airfoil state in x
  // The airfoil-state stations: where each strip's states are driven, and the strip [from, to].
  struct AirfoilStationInfo {
    double x = 0.0, from = 0.0, to = 0.0, chord = 0.0;
  };
  std::vector<AirfoilStationInfo> airfoil_stations() const;
  // The names of the state form's degrees of freedom: the modes, then the extra states
  // (the inflow states' labels, AeroOptions::inflow_states, e.g. INFL0, INFL1C, INFL1S; AIRF1, AIRF2, ...: the airfoil states, two per station,
  // AIRF(2s-1) the slow (b1) and AIRF(2s) the fast (b2) state of station s), as the exponents are labelled.
  std::vector<std::string> exponent_labels() const;
  // The inflow states' drive, tau_j = k_j int f(r) w_j(r) t_j(psi) dr from the blade's aerodynamic thrust
  // per unit span f (aero/dynamic_inflow.hpp, InflowStateEquations; doc/theory/dynamic-inflow.md).
  Eigen::VectorXd inflow_drive(const Eigen::VectorXd& y, const Eigen::VectorXd& yd, const Eigen::VectorXd& ydd,
                               double psi, const FlightState& f) const;
  // The Pitt–Peters rotor loads, C = (k_T T, k_M m cos psi, k_M m sin psi) from the blade's hub loads (the
  // trim's steady inflow, DYNINF BASE PITT, and the reported rotor loads), and their derivatives with
  // respect to the hub loads (force, moment) (doc/theory/dynamic-inflow.md).
  Eigen::Vector3d inflow_loads(const HubLoads& aerodynamic, double psi, const FlightState& f) const;
  Eigen::Matrix<double, 3, 6> inflow_load_map(double psi, const FlightState& f) const;
  // The blade's aerodynamic hub loads alone (no inertia) at (y, y', y''), for the inflow states.
  HubLoads aerodynamic_hub_loads(const Eigen::VectorXd& y, const Eigen::VectorXd& yd, const Eigen::VectorXd& ydd,
                                 double psi, const FlightState& f) const;
  // The flight state with the inflow states w in its inflow (w empty: f itself; else as many as the model's).
  FlightState with_inflow_states(const FlightState& f, const Eigen::VectorXd& w) const;
  // The flight state with the extra states of x (size 2n: none, f itself) in it: the inflow states in
  // the inflow, the airfoil states' upwash deficit d_1 + d_2 of each station.
  FlightState with_extra_states(const FlightState& f, const Eigen::VectorXd& x) const;
  // The airfoil states' rates at (y, y', y'') and their deficit states d (2 per station):
  //   d_i' = -sigma_s b_i d_i - A_i W3_s'  (doc/theory/unsteady-airfoil.md, "Coupling to the blade").
  Eigen::VectorXd airfoil_state_rates(const Eigen::VectorXd& y, const Eigen::VectorXd& yd, const Eigen::VectorXd& ydd,
                                      const Eigen::VectorXd& d, double psi, const FlightState& f) const;
  int state_size() const { return 2 * n_ + extra_states(); }
  // x = (y, y', w) from the modal coordinates, their rates and the extra states (w empty: zero).
  Eigen::VectorXd state(const Eigen::VectorXd& y, const Eigen::VectorXd& yd, const Eigen::VectorXd& w = {}) const;
  // x' = f(psi, x).
  Eigen::VectorXd state_rate(const Eigen::VectorXd& x, double psi, const FlightState& f) const;
  // df/dx at (psi, x).
  Eigen::MatrixXd state_jacobian(const Eigen::VectorXd& x, double psi, const FlightState& f) const;
  // The equations' residual R(y, y', y'') and hub loads at (x, x') (x' need not be f(psi, x)).
  BladeEvaluation evaluate_state(const Eigen::VectorXd& x, const Eigen::VectorXd& xdot, double psi,
                                 const FlightState& f) const;
  // The equations linearized about (x, x').
  StateLinearization linearize_state(const Eigen::VectorXd& x, const Eigen::VectorXd& xdot, double psi,
                                     const FlightState& f) const;

  // ---- second-order form (Eq. 40) under the state form ----
  BladeEvaluation evaluate(const Eigen::VectorXd& y, const Eigen::VectorXd& yd, const Eigen::VectorXd& ydd,
                           double psi, const FlightState& f) const;
  BladeLinearization linearize(const Eigen::VectorXd& y, const Eigen::VectorXd& yd, const Eigen::VectorXd& ydd,
                               double psi, const FlightState& f) const;

  // M = dR/dy'' and R(y, y', 0) (for the state form y'' = -M^-1 R(y, y', 0)),
  // cheaper than a full linearization.
  Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& y, const Eigen::VectorXd& yd, double psi, const FlightState& f,
                              Eigen::VectorXd* residual_at_zero_acceleration = nullptr) const;

  // Tip lag v/R, flap w/R and torsion phi (rad) of modal coordinates y.
  Eigen::Vector3d tip_deflection(const Eigen::VectorXd& y) const;
  // The same at any station x (fields v, v', w, w', phi).
  fem::FieldValues deflection_at(const Eigen::VectorXd& y, double x) const;

 private:
  struct LoadPoint {
    double x = 0.0, weight = 0.0, twist = 0.0;
    Eigen::Matrix<double, 5, Eigen::Dynamic> fields;  // v, v', w, w', phi of each mode
    Eigen::MatrixXd foreshortening;                   // G: u = -1/2 y^T G y
    inertia::SectionInertia inertia;
    aero::SectionAerodynamics aero;
    bool aerodynamic = true;                          // false for concentrated masses
    int station = -1;                                 // the airfoil-state station of its strip (-1: none)
  };
  // An airfoil-state station: a point of the blade where the states' drive is evaluated (weight 0), and its strip.
  struct AirfoilStation {
    LoadPoint point;
    double from = 0.0, to = 0.0;
  };
  // The drive of each station (W3', sigma) and, with `jacobian`, their derivatives with respect to
  // (y, y', y'') (2 rows per station: W3', sigma; 3n columns) by AD through the local variables.
  void station_drives(const Eigen::VectorXd& y, const Eigen::VectorXd& yd, const Eigen::VectorXd& ydd, double psi,
                      const FlightState& f, Eigen::VectorXd& upwash_rate, Eigen::VectorXd& sigma,
                      Eigen::MatrixXd* jacobian) const;

  // The local variables of a load point: z = (v, v', w, w', phi, u) with rates and
  // accelerations, and G y, G y', G y'' (the foreshortening's gradients).
  struct LocalState {
    double z[6], zd[6], zdd[6];
    Eigen::VectorXd Gy, Gyd, Gydd;
  };
  static constexpr int kPointOutputs = 12;  // 6 generalized forces, hub force, hub moment
  using AccelerationJacobian = Eigen::Matrix<double, kPointOutputs, inertia::kLocalVariables>;
  void local_state(const LoadPoint& p, const double* y, const double* yd, const double* ydd, LocalState& s) const;
  template <typename S>
  void point_loads(const LoadPoint& p, const std::array<ad::TimeJet<S>, inertia::kLocalVariables>& z, double psi,
                   const FlightState& f, S* out, AccelerationJacobian* accel) const;
  // With `drive`, also the inflow states' drive tau (inflow_drive; f must carry the inflow-state equations).
  void generalized_loads(const Eigen::VectorXd& y, const Eigen::VectorXd& yd, const Eigen::VectorXd& ydd,
                         double psi, const FlightState& f, Eigen::VectorXd& Q, double* hub,
                         Eigen::VectorXd* drive = nullptr) const;
  // The flight state's inflow model (throws if it has none).
  const aero::FiniteStateInflow& inflow_model(const FlightState& f) const;
  // One point's strip drive, tau_j += weight F_z c_j, at its deformed position z (local variables), and
  // dc_j / d(v, w, u) (K x 3).
  void strip_drive(const LoadPoint& p, const double* z, double psi, const FlightState& f, Eigen::VectorXd& c,
                   Eigen::MatrixXd& dc) const;
  // The Pitt–Peters drive from the blade's hub loads (hub[6]: force, moment).
  Eigen::VectorXd hub_loads_drive(const double* hub, double psi, const FlightState& f) const;
  // The loads of one point with their derivatives (12 x 18: z, z', z'') by the hand-derived chain rule.
  void point_jacobian(const LoadPoint& p, const LocalState& s, double psi, const FlightState& f, double* out,
                      Eigen::Matrix<double, kPointOutputs, 18>& D) const;
  // Reference: the forward-AD pass (AeroOptions::reference_local_pass) instead of point_jacobian.
  template <int Blocks, bool Reference>
  void local_derivatives(const Eigen::VectorXd& y, const Eigen::VectorXd& yd, const Eigen::VectorXd& ydd,
                         double psi, const FlightState& f, Eigen::VectorXd& Q, double* hub, Eigen::MatrixXd& dQ,
                         Eigen::MatrixXd* dH, Eigen::VectorXd* drive = nullptr,
                         Eigen::MatrixXd* drive_jacobian = nullptr) const;
  void structural(const Eigen::VectorXd& y, double psi, const FlightState& f, Eigen::VectorXd& F,
                  Eigen::MatrixXd* K) const;

  model::RotorModel rotor_;
  int n_ = 0;
  std::vector<std::string> labels_;
  std::vector<double> frequencies_;
  Eigen::MatrixXd phi_free_;          // the basis on the structural operator's free dofs
  Eigen::MatrixXd damping_;           // modal C
  std::vector<LoadPoint> points_;
  fem::BladeMesh mesh_;
  Eigen::MatrixXd phi_global_;
  inertia::BladeFrame frame_;
  aero::AirfoilModel airfoil_;
  bool aerodynamics_ = true;
  std::vector<std::string> inflow_labels_;
  bool reference_pass_ = false;
  std::vector<AirfoilStation> stations_;
  aero::IndicialCoefficients indicial_;
  bool fd_ = false;
  double fd_step_ = 0.0;
  // Structural operators, one per concurrent caller: set_pitch changes an operator, so each
  // call leases one of its own (every copy is built from the same data: results do not depend
  // on which one a call gets, nor on the number of threads).
  class StructuralOperators;
  std::unique_ptr<StructuralOperators> structure_;
};

}  // namespace imra::solve
