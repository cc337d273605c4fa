#pragma once
// Closing nearly touching contact surfaces for the fluid (issue 23). The mortar contact closes a
// gap only weakly: between coupling iterates, and at the discrete fixed point, the two surfaces
// of an active zone lie a hair apart or inside each other. A film that thin cannot be resolved by
// the fluid grid (both walls' Nitsche conditions act in one cell), and one that opens and shuts
// between iterates makes the fluid's forces jump. So for the fluid a gap below `reach` closes:
// every slave vertex strictly inside the contact boundary moves toward the master by
// clamp(reach - g, 0, reach) along its outward normal, g its distance to the master (negative
// inside). The map is continuous in g and the identity for g >= reach: surfaces that are apart
// are wetted where they are. Where the contact broker reports the slave node active, the vertex is
// put `reach` inside the master whatever the iterate's gap: an active zone is closed for the
// fluid, and the fluid's forces do not jump with the iterates' gaps (the coupling's data can be
// far from converged in a window's first iterations).
#include <Eigen/Dense>
#include <string>
#include <vector>

namespace asperity::fluid {

struct ContactClosure {
  std::string interface;
  int slave = 0, master = 0;  // embedded bodies of the fluid
  std::vector<int> vertices;  // slave outline vertices on its contact boundary (ends included)
  double reach = 0;           // gaps below this are closed
  double end_overlap = 0;     // how far an active end of the contact boundary goes into the master
  std::vector<char> active;   // per slave outline vertex, the broker's flag (empty: none read)
  bool flags_known = false;   // the broker has reported (until then every vertex is closed by gap)
  std::vector<int> vertex_of_node;  // the flags' mesh node -> slave outline vertex (-1: none)
};

// The point of the closed polygon x's boundary nearest to p.
Eigen::Vector2d nearest_point(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& x);

// Signed distance of p to the closed polygon x: negative inside.
double signed_distance(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& x);

// Moves the closure's slave vertices of `slave_x` (current outline, loop order) toward `master_x`.
void close_contact_gap(const ContactClosure& c, std::vector<Eigen::Vector2d>& slave_x,
                       const std::vector<Eigen::Vector2d>& master_x);

}  // namespace asperity::fluid
