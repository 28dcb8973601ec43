#pragma once
// Beam elements over the flexible span and the global numbering of their
// degrees of freedom: five per node (v, v', w, w', phi), then one torsion
// mid-node per element.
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
  BladeMesh(double root, double tip, int n_elements);
  int n_elements() const { return static_cast<int>(nodes_.size()) - 1; }
  int n_nodes() const { return static_cast<int>(nodes_.size()); }
  int n_dofs() const { return 5 * n_nodes() + n_elements(); }
  const std::vector<double>& nodes() const { return nodes_; }
  double length(int e) const { return nodes_[e + 1] - nodes_[e]; }
  int node_dof(int node, NodeDof d) const { return 5 * node + static_cast<int>(d); }
  int mid_dof(int e) const { return 5 * n_nodes() + e; }
  // Global indices of the 11 local dofs of element e.
  std::array<int, kElementDofs> element_dofs(int e) const;
  // Element containing x (the last one for x at the tip).
  int element_at(double x) const;

 private:
  std::vector<double> nodes_;
};

}  // namespace imra::fem
