#include "fem/blade_mesh.hpp"

#include <algorithm>
#include <stdexcept>

namespace imra::fem {

BladeMesh::BladeMesh(double root, double tip, int n, bool axial) : axial_(axial) {
  if (n < 1 || !(tip > root)) throw std::invalid_argument("BladeMesh: need tip > root and n >= 1");
  for (int i = 0; i <= n; ++i) nodes_.push_back(root + (tip - root) * i / n);
  nodes_.back() = tip;
}

std::array<int, kElementDofs> BladeMesh::element_dofs(int e) const {
  const int a = e, b = e + 1;
  return {node_dof(a, NodeDof::V),  node_dof(a, NodeDof::Vx), node_dof(b, NodeDof::V),  node_dof(b, NodeDof::Vx),
          node_dof(a, NodeDof::W),  node_dof(a, NodeDof::Wx), node_dof(b, NodeDof::W),  node_dof(b, NodeDof::Wx),
          node_dof(a, NodeDof::Phi), mid_dof(e),              node_dof(b, NodeDof::Phi)};
}

int BladeMesh::element_at(double x) const {
  auto it = std::upper_bound(nodes_.begin(), nodes_.end(), x);
  int e = static_cast<int>(it - nodes_.begin()) - 1;
  return std::clamp(e, 0, n_elements() - 1);
}

}  // namespace imra::fem
