// Benchmarks of the structural operator (doc/benchmarks.md): one element's
// loads and Jacobian for each path, the whole blade (10 elements) loads and
// Jacobian for each path and method, and the modal form of Eq. 48 with 6 modes
// (2 lag, 3 flap, 1 torsion).
//
// Every case is evaluated at a deflected state -- the smooth shape of amplitude
// 0.05 used in src/structure/structural_operator_test.cpp (v = 0.3 eps x^2,
// w = 0.5 eps x^2 (1 + x), phi = 0.8 eps x) -- on the baseline blade
// (nondimensional EI_flap 0.009963734922, EI_lag 0.02990433356,
// GJ 0.002292111211, km2 0.025, chord 0.055, mass 1) with -8 deg linear twist,
// at collective 10 deg, rotating at the nominal speed.
//
// Names: BM_ElementLoads/<path>, BM_ElementJacobian/<path>/<AD|FD|analytic>,
//        BM_BladeLoads/<path>, BM_BladeJacobian/<path>/<AD|FD|analytic>,
//        BM_ModalLoads/<path>, BM_ModalJacobian/<path>/<AD|FD|analytic>
// with <path> one of explicit, semi_implicit, fully_implicit (rectangle
// section), fully_implicit_box_warping (composite T300/5208 box, 30 deg inner
// side-wall plies, warping on), fully_implicit_shear_table (rectangle with the
// tabulated shear law of decks/shear_law_table.dat).
#include <benchmark/benchmark.h>

#include "model/uniform_rotor.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "deck/shear_table.hpp"
#include "fem/assembly.hpp"
#include "fem/beam_element.hpp"
#include "fem/centrifugal_tension.hpp"
#include "fem/gauss_quadrature.hpp"
#include "fem/rotating_modes.hpp"
#include "fem/shape_functions.hpp"
#include "model/analysis_case.hpp"
#include "model/structural_options.hpp"
#include "structure/blade_structural_operator.hpp"
#include "structure/composite_lamina.hpp"
#include "structure/element_operator.hpp"
#include "structure/stress_strain_law.hpp"

#ifndef IMRA_SOURCE_DIR
#error "IMRA_SOURCE_DIR must be defined (bench/CMakeLists.txt)"
#endif

namespace {

using namespace imra;
using structure::JacobianMethod;
using structure::StructuralPath;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kCollective = 10.0 * kDeg;
constexpr double kTwist = -8.0 * kDeg;
constexpr double kAmplitude = 0.05;
constexpr int kElements = 10;
// The element timed alone: the 6th of 10 (x in [0.5, 0.6]), all dofs free.
constexpr int kElementIndex = 5;

model::RotorModel baseline_rotor() { return model::baseline_rotor(kTwist); }

// The smooth deflected shape of amplitude eps over all global dofs.
Eigen::VectorXd global_shape(const fem::BladeMesh& mesh, double eps) {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(mesh.n_dofs());
  const auto& x = mesh.nodes();
  for (int i = 0; i < mesh.n_nodes(); ++i) {
    const double s = x[static_cast<size_t>(i)];
    g[mesh.node_dof(i, fem::NodeDof::V)] = eps * 0.3 * s * s;
    g[mesh.node_dof(i, fem::NodeDof::Vx)] = eps * 0.6 * s;
    g[mesh.node_dof(i, fem::NodeDof::W)] = eps * 0.5 * s * s * (1 + s);
    g[mesh.node_dof(i, fem::NodeDof::Wx)] = eps * 0.5 * (2 * s + 3 * s * s);
    g[mesh.node_dof(i, fem::NodeDof::Phi)] = eps * 0.8 * s;
  }
  for (int e = 0; e < mesh.n_elements(); ++e)
    g[mesh.mid_dof(e)] = eps * 0.8 * 0.5 * (x[static_cast<size_t>(e)] + x[static_cast<size_t>(e) + 1]);
  return g;
}

// The same on the free dofs.
Eigen::VectorXd free_shape(const fem::BladeMatrices& bm, double eps) {
  const Eigen::VectorXd g = global_shape(bm.mesh, eps);
  Eigen::VectorXd q(static_cast<Eigen::Index>(bm.free_dofs.size()));
  for (size_t i = 0; i < bm.free_dofs.size(); ++i) q[static_cast<Eigen::Index>(i)] = g[bm.free_dofs[i]];
  return q;
}

// --- section variants of the fully implicit path -------------------------

enum class Variant { Explicit, SemiImplicit, FullyImplicit, FullyImplicitBox, FullyImplicitShearTable };
const Variant kAllVariants[] = {Variant::Explicit, Variant::SemiImplicit, Variant::FullyImplicit,
                                Variant::FullyImplicitBox, Variant::FullyImplicitShearTable};

std::string variant_name(Variant v) {
  switch (v) {
    case Variant::Explicit: return "explicit";
    case Variant::SemiImplicit: return "semi_implicit";
    case Variant::FullyImplicit: return "fully_implicit";
    case Variant::FullyImplicitBox: return "fully_implicit_box_warping";
    case Variant::FullyImplicitShearTable: return "fully_implicit_shear_table";
  }
  return "?";
}

std::string method_name(JacobianMethod m) {
  switch (m) {
    case JacobianMethod::Automatic: return "AD";
    case JacobianMethod::FiniteDifference: return "FD";
    case JacobianMethod::Analytic: return "analytic";
  }
  return "?";
}

model::JacobianMethod to_choice(JacobianMethod m) {
  switch (m) {
    case JacobianMethod::Automatic: return model::JacobianMethod::Automatic;
    case JacobianMethod::FiniteDifference: return model::JacobianMethod::FiniteDifference;
    case JacobianMethod::Analytic: return model::JacobianMethod::Analytic;
  }
  return model::JacobianMethod::Automatic;
}

std::vector<std::pair<double, double>> shear_table() {
  const std::string path = std::string(IMRA_SOURCE_DIR) + "/decks/shear_law_table.dat";
  deck::Diagnostics diag;
  auto table = deck::read_shear_table_file(path, diag);
  if (diag.has_errors()) throw std::runtime_error("cannot read the SHEARTB table " + path);
  return table.points;
}

model::StructuralOptions options_for(Variant v, JacobianMethod m = JacobianMethod::Automatic) {
  model::StructuralOptions o;
  o.jacobian = to_choice(m);
  switch (v) {
    case Variant::Explicit: o.path = model::StructuralPath::Explicit; break;
    case Variant::SemiImplicit: o.path = model::StructuralPath::SemiImplicit; break;
    case Variant::FullyImplicit: o.path = model::StructuralPath::FullyImplicit; break;
    case Variant::FullyImplicitBox: {
      o.path = model::StructuralPath::FullyImplicit;
      o.section.shape = model::SectionChoice::Shape::Box;
      o.section.composite = true;
      const structure::LaminaProperties L = structure::t300_5208();
      o.section.e1 = L.E1, o.section.e2 = L.E2, o.section.g12 = L.G12, o.section.nu12 = L.nu12;
      o.section.ply_angle = 30.0 * kDeg;
      o.section.warping = true;
      break;
    }
    case Variant::FullyImplicitShearTable:
      o.path = model::StructuralPath::FullyImplicit;
      o.section.shear_table = shear_table();
      break;
  }
  return o;
}

StructuralPath path_of(Variant v) {
  switch (v) {
    case Variant::Explicit: return StructuralPath::Explicit;
    case Variant::SemiImplicit: return StructuralPath::SemiImplicit;
    default: return StructuralPath::FullyImplicit;
  }
}

// --- one element -----------------------------------------------------------

struct ElementCase {
  model::RotorModel rotor = baseline_rotor();
  std::unique_ptr<structure::BladeStructuralOperator> blade;  // owns the section
  std::unique_ptr<structure::ElementStructuralOperator> op;
  structure::ElementGeometry geometry;
  std::array<double, structure::kElementDofs> q{};
  std::array<structure::ElementJet, structure::kElementDofs> qj{};

  explicit ElementCase(Variant v) {
    blade = std::make_unique<structure::BladeStructuralOperator>(rotor, kElements, options_for(v), kCollective);
    op = structure::make_structural_operator(path_of(v));
    const fem::BladeMesh& mesh = blade->matrices().mesh;
    geometry = blade->element_geometry()[static_cast<size_t>(kElementIndex)];
    const Eigen::VectorXd g = global_shape(mesh, kAmplitude);
    const auto dofs = mesh.element_dofs(kElementIndex);
    // The 11 bending/torsion dofs from the mesh; the four axial dofs stay zero (inextensional blade).
    for (int i = 0; i < structure::kElementDofs; ++i) {
      q[static_cast<size_t>(i)] = i < fem::kElementDofs ? g[dofs[static_cast<size_t>(i)]] : 0.0;
      qj[static_cast<size_t>(i)] = structure::ElementJet(q[static_cast<size_t>(i)], i);
    }
  }
};

void bm_element_loads(benchmark::State& state, Variant v) {
  const ElementCase c(v);
  std::array<double, structure::kElementDofs> F{};
  for (auto _ : state) {
    c.op->loads(c.geometry, c.q.data(), F.data());
    benchmark::DoNotOptimize(F.data());
    benchmark::ClobberMemory();
  }
}

void bm_element_jacobian(benchmark::State& state, Variant v, JacobianMethod m) {
  const ElementCase c(v);
  std::array<double, structure::kElementDofs> F{};
  std::array<double, structure::kElementDofs * structure::kElementDofs> K{};
  for (auto _ : state) {
    c.op->loads_and_jacobian(c.geometry, c.q.data(), F.data(), K.data(), m);
    benchmark::DoNotOptimize(F.data());
    benchmark::DoNotOptimize(K.data());
    benchmark::ClobberMemory();
  }
}

// --- whole blade -----------------------------------------------------------

struct BladeCase {
  model::RotorModel rotor = baseline_rotor();
  std::unique_ptr<structure::BladeStructuralOperator> op;
  Eigen::VectorXd q;
  BladeCase(Variant v, JacobianMethod m) {
    op = std::make_unique<structure::BladeStructuralOperator>(rotor, kElements, options_for(v, m), kCollective);
    q = free_shape(op->matrices(), kAmplitude);
  }
};

void bm_blade_loads(benchmark::State& state, Variant v) {
  const BladeCase c(v, JacobianMethod::Automatic);
  for (auto _ : state) {
    Eigen::VectorXd F = c.op->loads(c.q);
    benchmark::DoNotOptimize(F.data());
    benchmark::ClobberMemory();
  }
  state.counters["dofs"] = static_cast<double>(c.op->size());
}

void bm_blade_jacobian(benchmark::State& state, Variant v, JacobianMethod m) {
  const BladeCase c(v, m);
  Eigen::VectorXd F;
  for (auto _ : state) {
    Eigen::MatrixXd K = c.op->jacobian(c.q, m, &F);
    benchmark::DoNotOptimize(K.data());
    benchmark::DoNotOptimize(F.data());
    benchmark::ClobberMemory();
  }
  state.counters["dofs"] = static_cast<double>(c.op->size());
}

// --- modal form (Eq. 48), 2 lag + 3 flap + 1 torsion modes ------------------

struct ModalCase {
  model::RotorModel rotor = baseline_rotor();
  std::unique_ptr<structure::BladeStructuralOperator> op;
  Eigen::MatrixXd phi;  // free dofs x 6
  Eigen::VectorXd y;    // modal coordinates of the deflected shape
  ModalCase(Variant v, JacobianMethod m) {
    op = std::make_unique<structure::BladeStructuralOperator>(rotor, kElements, options_for(v, m), kCollective);
    const fem::ModalSolution modes = fem::rotating_modes(rotor, kElements, kCollective);
    const Eigen::MatrixXd phi_global =
        fem::modal_matrix(modes, fem::select_modal_basis(modes, model::ModeSelection{2, 3, 1}));
    const auto& free = op->matrices().free_dofs;
    phi.resize(static_cast<Eigen::Index>(free.size()), phi_global.cols());
    for (size_t i = 0; i < free.size(); ++i) phi.row(static_cast<Eigen::Index>(i)) = phi_global.row(free[i]);
    // The projection of the deflected shape on the basis (unit generalised
    // masses: y = Phi^T M q), so that Phi y is a realistic deflected state.
    y = phi.transpose() * (op->matrices().mass * free_shape(op->matrices(), kAmplitude));
  }
};

void bm_modal_loads(benchmark::State& state, Variant v) {
  const ModalCase c(v, JacobianMethod::Automatic);
  for (auto _ : state) {
    Eigen::VectorXd S = c.op->modal_loads(c.phi, c.y);
    benchmark::DoNotOptimize(S.data());
    benchmark::ClobberMemory();
  }
  state.counters["modes"] = static_cast<double>(c.phi.cols());
}

void bm_modal_jacobian(benchmark::State& state, Variant v, JacobianMethod m) {
  const ModalCase c(v, m);
  for (auto _ : state) {
    Eigen::MatrixXd dS = c.op->modal_jacobian(c.phi, c.y);
    benchmark::DoNotOptimize(dS.data());
    benchmark::ClobberMemory();
  }
  state.counters["modes"] = static_cast<double>(c.phi.cols());
}

// --- registration ------------------------------------------------------------

std::vector<JacobianMethod> methods_of(Variant v) {
  std::vector<JacobianMethod> ms{JacobianMethod::Automatic, JacobianMethod::FiniteDifference};
  if (v == Variant::Explicit) ms.push_back(JacobianMethod::Analytic);
  return ms;
}

// IMRA_BENCH_ITERATIONS=N fixes every benchmark's iteration count (no
// calibration runs), so that instruction counts under valgrind --tool=callgrind
// divide exactly by N (doc/benchmarks.md).
int fixed_iterations() {
  const char* s = std::getenv("IMRA_BENCH_ITERATIONS");
  return s ? std::max(0, std::atoi(s)) : 0;
}

template <typename Fn, typename... Args>
void add(const std::string& name, benchmark::TimeUnit unit, Fn fn, Args... args) {
  benchmark::internal::Benchmark* b = benchmark::RegisterBenchmark(name.c_str(), fn, args...);
  b->Unit(unit);
  if (const int n = fixed_iterations(); n > 0) b->Iterations(n);
}

void register_all() {
  using benchmark::kMicrosecond;
  using benchmark::kNanosecond;
  for (Variant v : kAllVariants) add("BM_ElementLoads/" + variant_name(v), kNanosecond, bm_element_loads, v);
  for (Variant v : kAllVariants)
    for (JacobianMethod m : methods_of(v))
      add("BM_ElementJacobian/" + variant_name(v) + "/" + method_name(m), kNanosecond, bm_element_jacobian, v, m);
  for (Variant v : kAllVariants) add("BM_BladeLoads/" + variant_name(v), kMicrosecond, bm_blade_loads, v);
  for (Variant v : kAllVariants)
    for (JacobianMethod m : methods_of(v))
      add("BM_BladeJacobian/" + variant_name(v) + "/" + method_name(m), kMicrosecond, bm_blade_jacobian, v, m);
  for (Variant v : kAllVariants) add("BM_ModalLoads/" + variant_name(v), kMicrosecond, bm_modal_loads, v);
  for (Variant v : kAllVariants)
    for (JacobianMethod m : methods_of(v))
      add("BM_ModalJacobian/" + variant_name(v) + "/" + method_name(m), kMicrosecond, bm_modal_jacobian, v, m);
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
