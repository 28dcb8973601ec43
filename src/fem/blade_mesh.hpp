#pragma once
// Beam elements over the flexible span and the global numbering of their
// degrees of freedom: five per node (v, v', w, w', phi), then one torsion
// mid-node per element; with the axial degree of freedom, then the axial
// displacement u and its slope u' at every node (Hermite cubic: the exact
// curvature of an extensible blade contains u'', so u must be C1).
#include <array>
#include <vector>

namespace imra::fem {

enum class NodeDof { V = 0, Vx = 1, W = 2, Wx = 3, Phi = 4 };

// Local element dof order (11): lag (v1, v1', v2, v2'), flap (w1, w1', w2, w2'),
// torsion (phi1, phim, phi2) -- the three blocks of Eq. 11.
inline constexpr int kElementDofs = 11;

class BladeMesh {
 public:
  BladeMesh() : BladeMesh(0.0, 1.0, 1) {}
  BladeMesh(double root, double tip, int n_elements, bool axial = false);
  bool axial() const { return axial_; }
  int n_elements() const { return static_cast<int>(nodes_.size()) - 1; }
  int n_nodes() const { return static_cast<int>(nodes_.size()); }
  int n_dofs() const { return 5 * n_nodes() + n_elements() + (axial_ ? 2 * n_nodes() : 0); }
  const std::vector<double>& nodes() const { return nodes_; }
  double length(int e) const { return nodes_[e + 1] - nodes_[e]; }
  int node_dof(int node, NodeDof d) const { return 5 * node + static_cast<int>(d); }
  int mid_dof(int e) const { return 5 * n_nodes() + e; }
  int axial_node_dof(int node) const { return 5 * n_nodes() + n_elements() + 2 * node; }
  int axial_slope_dof(int node) const { return axial_node_dof(node) + 1; }
  // (u1, u1', u2, u2') of element e (axial meshes only).
  std::array<int, 4> axial_element_dofs(int e) const {
    return {axial_node_dof(e), axial_slope_dof(e), axial_node_dof(e + 1), axial_slope_dof(e + 1)};
  }
  // Global indices of the 11 local dofs of element e.
  std::array<int, kElementDofs> element_dofs(int e) const;
  // Element containing x (the last one for x at the tip).
  int element_at(double x) const;

 private:
  std::vector<double> nodes_;
  bool axial_ = false;
};

}  // namespace imra::fem
