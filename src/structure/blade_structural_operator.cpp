#include "structure/blade_structural_operator.hpp"

#include <cmath>
#include <stdexcept>

#include "fem/beam_element.hpp"
#include "fem/centrifugal_tension.hpp"
#include "fem/element_quadrature.hpp"
#include "fem/shape_functions.hpp"
#include "structure/section_calibration.hpp"

namespace imra::structure {

static_assert(kAxialDof0 == fem::kElementDofs && kElementDofs == fem::kElementDofs + 4,
              "the structural element is the foundation's element plus the four axial dofs");

const SectionModel* BladeStructuralOperator::section_for(const model::SectionProperties& p,
                                                         const model::SectionChoice& c, bool extensible) {
  const auto key = std::make_tuple(p.ei_flap, p.ei_lag, p.gj, p.chord, extensible ? p.ea : 0.0);
  if (auto it = section_cache_.find(key); it != section_cache_.end()) return it->second;
  auto s = std::make_unique<SectionModel>(calibrated_section(p, c, extensible).section);
  sections_.push_back(std::move(s));
  section_cache_[key] = sections_.back().get();
  return sections_.back().get();
}

BladeStructuralOperator::BladeStructuralOperator(const model::RotorModel& rotor, int n_elements,
                                                 const model::StructuralOptions& options, double pitch,
                                                 double speed_ratio)
    : matrices_(fem::assemble_blade(rotor, n_elements, pitch)),
      op_(make_structural_operator(options.path)),
      method_(options.jacobian),
      fd_step_(options.fd_step) {
  if (!op_->supports(method_))
    throw std::invalid_argument(std::string("the ") + jacobian_name(method_) + " Jacobian is not available for the " +
                                path_name(op_->path()) + " path");
  const fem::BladeMesh& mesh = matrices_.mesh;
  const fem::CentrifugalTension tension(rotor);
  const bool implicit = op_->path() == StructuralPath::FullyImplicit;

  for (int e = 0; e < mesh.n_elements(); ++e) {
    const double x0 = mesh.nodes()[e], x1 = mesh.nodes()[e + 1], l = x1 - x0;
    ElementGeometry g;
    fem::for_each_quadrature_point(rotor.blade, x0, x1, [&](double x, double weight, double a, double b) {
      // twist slope on this piece (linear between stations)
      const double twist_x = (rotor.blade.at(b).twist - rotor.blade.at(a).twist) / (b - a);
      OperatorPoint p;
      p.weight = weight;
      const double s = (x - x0) / l;
      const fem::HermiteValues H = fem::hermite_cubic(s, l);
      const fem::QuadraticValues N = fem::lagrange_quadratic(s, l);
      const double d3h[4] = {12.0 / (l * l * l), 6.0 / (l * l), -12.0 / (l * l * l), 6.0 / (l * l)};
      const double d2n[3] = {4.0 / (l * l), -8.0 / (l * l), 4.0 / (l * l)};
      for (int i = 0; i < 4; ++i) {
        p.B[kVx][i] = H.dh[i], p.B[kVxx][i] = H.d2h[i], p.B[kVxxx][i] = d3h[i];
        p.B[kWx][4 + i] = H.dh[i], p.B[kWxx][4 + i] = H.d2h[i], p.B[kWxxx][4 + i] = d3h[i];
      }
      for (int i = 0; i < 3; ++i) p.B[kPhi][8 + i] = N.n[i], p.B[kPhix][8 + i] = N.dn[i], p.B[kPhixx][8 + i] = d2n[i];
      if (rotor.extensible)
        for (int i = 0; i < 4; ++i)
          p.B[kUx][kAxialDof0 + i] = H.dh[i], p.B[kUxx][kAxialDof0 + i] = H.d2h[i], p.B[kUxxx][kAxialDof0 + i] = d3h[i];
      const model::SectionProperties sp = rotor.blade.at(x);
      p.ei_flap = sp.ei_flap, p.ei_lag = sp.ei_lag, p.twist = sp.twist;
      p.gj = sp.gj;
      p.extensible = rotor.extensible;
      p.ea = sp.ea;
      p.tension = rotor.extensible ? 0.0 : speed_ratio * speed_ratio * tension(x);
      p.pitch = {0.0, twist_x, 0.0};
      if (implicit) p.section = section_for(sp, options.section, rotor.extensible);
      g.points.push_back(p);
    });
    elements_.push_back(std::move(g));
    std::array<int, kElementDofs> idx{};
    idx.fill(-1);
    const auto dofs = mesh.element_dofs(e);
    for (int i = 0; i < kAxialDof0; ++i) idx[i] = matrices_.reduced_of[static_cast<size_t>(dofs[i])];
    if (mesh.axial()) {
      const auto ax = mesh.axial_element_dofs(e);
      for (int i = 0; i < 4; ++i) idx[kAxialDof0 + i] = matrices_.reduced_of[static_cast<size_t>(ax[i])];
    }
    element_free_.push_back(idx);
  }
  set_pitch(pitch);
  auto spring = [&](fem::NodeDof d, double k) {
    const int r = matrices_.reduced_of[static_cast<size_t>(mesh.node_dof(0, d))];
    if (r >= 0 && k != 0.0) springs_.emplace_back(r, k);
  };
  if (rotor.root.type == model::RootType::Articulated) {
    spring(fem::NodeDof::Vx, rotor.root.k_lag);
    spring(fem::NodeDof::Wx, rotor.root.k_flap);
  }
  if (rotor.root.k_pitch) spring(fem::NodeDof::Phi, *rotor.root.k_pitch);
}

void BladeStructuralOperator::set_pitch(double pitch) {
  pitch_ = pitch;
  for (ElementGeometry& g : elements_)
    for (OperatorPoint& p : g.points) {
      const double th = pitch + p.twist, c = std::cos(th), sn = std::sin(th);
      p.kvv = p.ei_lag * c * c + p.ei_flap * sn * sn;
      p.kww = p.ei_flap * c * c + p.ei_lag * sn * sn;
      p.kvw = (p.ei_lag - p.ei_flap) * sn * c;
      p.dkvv = (p.ei_flap - p.ei_lag) * std::sin(2 * th);
      p.dkww = (p.ei_lag - p.ei_flap) * std::sin(2 * th);
      p.dkvw = (p.ei_lag - p.ei_flap) * std::cos(2 * th);
      p.pitch.theta = th;
    }
}

Eigen::VectorXd BladeStructuralOperator::loads(const Eigen::VectorXd& qf) const {
  Eigen::VectorXd F = Eigen::VectorXd::Zero(size());
  double qe[kElementDofs], Fe[kElementDofs];
  for (size_t e = 0; e < elements_.size(); ++e) {
    const auto& idx = element_free_[e];
    for (int i = 0; i < kElementDofs; ++i) qe[i] = idx[i] >= 0 ? qf[idx[i]] : 0.0;
    op_->loads(elements_[e], qe, Fe);
    for (int i = 0; i < kElementDofs; ++i)
      if (idx[i] >= 0) F[idx[i]] += Fe[i];
  }
  for (auto [r, k] : springs_) F[r] += k * qf[r];
  return F;
}

Eigen::MatrixXd BladeStructuralOperator::jacobian(const Eigen::VectorXd& q, Eigen::VectorXd* f) const {
  return jacobian(q, method_, f);
}

Eigen::MatrixXd BladeStructuralOperator::jacobian(const Eigen::VectorXd& qf, JacobianMethod m,
                                                  Eigen::VectorXd* f) const {
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(size(), size());
  Eigen::VectorXd F = Eigen::VectorXd::Zero(size());
  double qe[kElementDofs], Fe[kElementDofs], Ke[kElementDofs * kElementDofs];
  for (size_t e = 0; e < elements_.size(); ++e) {
    const auto& idx = element_free_[e];
    for (int i = 0; i < kElementDofs; ++i) qe[i] = idx[i] >= 0 ? qf[idx[i]] : 0.0;
    op_->loads_and_jacobian(elements_[e], qe, Fe, Ke, m, fd_step_);
    for (int i = 0; i < kElementDofs; ++i) {
      if (idx[i] < 0) continue;
      F[idx[i]] += Fe[i];
      for (int j = 0; j < kElementDofs; ++j)
        if (idx[j] >= 0) K(idx[i], idx[j]) += Ke[i * kElementDofs + j];
    }
  }
  for (auto [r, k] : springs_) {
    F[r] += k * qf[r];
    K(r, r) += k;
  }
  if (f) *f = F;
  return K;
}

Eigen::VectorXd BladeStructuralOperator::modal_loads(const Eigen::MatrixXd& phi, const Eigen::VectorXd& y) const {
  return phi.transpose() * loads(phi * y);
}

Eigen::MatrixXd BladeStructuralOperator::modal_jacobian(const Eigen::MatrixXd& phi, const Eigen::VectorXd& y) const {
  return phi.transpose() * jacobian(phi * y) * phi;
}

}  // namespace imra::structure
