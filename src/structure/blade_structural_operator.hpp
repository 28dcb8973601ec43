#pragma once
// The structural operator of the whole blade: the element operators of the
// chosen path assembled over the finite elements, with the root springs, on
// the free dofs of the foundation's mesh; and its modal form (Eq. 48)
//   S(y) = sum_e [Phi]^e F_S^e([Phi]^e y)
// with the Jacobian by automatic differentiation, finite differences or (the
// explicit path) analytic expressions.
#include <Eigen/Dense>
#include <map>
#include <memory>
#include <tuple>
#include <vector>

#include "fem/assembly.hpp"
#include "model/rotor_model.hpp"
#include "model/structural_options.hpp"
#include "structure/element_operator.hpp"

namespace imra::structure {

StructuralPath to_structure(model::StructuralPath p);
JacobianMethod to_structure(model::JacobianMethod j);

class BladeStructuralOperator {
 public:
  // `speed_ratio` scales the centrifugal tension by its square (0: not rotating).
  BladeStructuralOperator(const model::RotorModel& rotor, int n_elements, const model::StructuralOptions& options,
                          double pitch, double speed_ratio = 1.0);

  const fem::BladeMatrices& matrices() const { return matrices_; }  // mesh, free dofs, linear matrices
  int size() const { return static_cast<int>(matrices_.free_dofs.size()); }
  StructuralPath path() const { return op_->path(); }
  JacobianMethod jacobian_method() const { return method_; }

  // Re-evaluates the pitch-dependent point data (K(theta_G), dK/dtheta, theta_G)
  // for a new collective pitch: the forward-flight equations change the pitch
  // with azimuth (theta0 + theta1c cos psi + theta1s sin psi). Not thread-safe.
  void set_pitch(double pitch);
  double pitch() const { return pitch_; }

  // F_S(q) on the free dofs (q on the free dofs).
  Eigen::VectorXd loads(const Eigen::VectorXd& q) const;
  // dF_S/dq by the operator's method (or the one given); also returns F_S when asked.
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& q, Eigen::VectorXd* f = nullptr) const;
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& q, JacobianMethod m, Eigen::VectorXd* f = nullptr) const;

  // Eq. 48 with the modal matrix over the free dofs (columns = modes).
  Eigen::VectorXd modal_loads(const Eigen::MatrixXd& phi_free, const Eigen::VectorXd& y) const;
  Eigen::MatrixXd modal_jacobian(const Eigen::MatrixXd& phi_free, const Eigen::VectorXd& y) const;

  // The quadrature data of every element (what the element operators integrate).
  const std::vector<ElementGeometry>& element_geometry() const { return elements_; }
  const ElementStructuralOperator& element_operator() const { return *op_; }

  // The sections the fully implicit path uses (one per distinct station stiffness).
  const std::vector<std::unique_ptr<SectionModel>>& sections() const { return sections_; }

 private:
  fem::BladeMatrices matrices_;
  std::unique_ptr<ElementStructuralOperator> op_;
  JacobianMethod method_;
  double fd_step_;
  double pitch_ = 0.0;
  std::vector<ElementGeometry> elements_;
  std::vector<std::array<int, kElementDofs>> element_free_;  // free index per local dof, -1 if constrained
  std::vector<std::pair<int, double>> springs_;              // (free index, stiffness)
  std::vector<std::unique_ptr<SectionModel>> sections_;
  std::map<std::tuple<double, double, double, double, double>, const SectionModel*> section_cache_;

  const SectionModel* section_for(const model::SectionProperties& p, const model::SectionChoice& c, bool extensible);
};

}  // namespace imra::structure
