#include "fluid_solver/body_motion.hpp"

#include <cmath>
#include <cstdio>

#include "fem/errors.hpp"
#include "fem/segment.hpp"

namespace asperity::fluid {
namespace {

// Cells moved from a to z per axis, in the cells where it starts and ends (a graded grid's small
// cells elsewhere do not limit the step); h: the size of the cells it is counted in.
double cells_moved(const cut::BackgroundGrid& g, const Vec2& a, const Vec2& z, double& h) {
  const int ca = g.locate(a), cz = g.locate(z);
  const Vec2 size = (g.upper(ca) - g.lower(ca)).cwiseMin(g.upper(cz) - g.lower(cz));
  const double hx = size.x(), hy = size.y();
  const double nx = std::abs(z.x() - a.x()) / hx, ny = std::abs(z.y() - a.y()) / hy;
  h = nx >= ny ? hx : hy;
  return std::max(nx, ny);
}

// Where a vertex was, for an outline with other vertices (a solid restarted on another mesh):
// the nearest point of the accepted outline.
Vec2 nearest_on(const std::vector<Vec2>& outline, const Vec2& p) {
  Vec2 best = outline.front();
  for (size_t k = 0; k < outline.size(); ++k) {
    const Vec2 q = nearest_on_segment(outline[k], outline[(k + 1) % outline.size()], p);
    if ((q - p).squaredNorm() < (best - p).squaredNorm()) best = q;
  }
  return best;
}

}  // namespace

// Up to two cells the nodes still find history (the exposed-node extension looks two cells far),
// which serves a coupling iterate that overshoots; beyond limit_cells the step is refused.
std::string body_motion(const cut::BackgroundGrid& g, const std::vector<EmbeddedBody>& bodies, double t, double t_new,
                        double limit_cells) {
  for (const EmbeddedBody& b : bodies) {
    // A driven body: what it moved itself, without a contact closure's shift into its master.
    const bool own = b.driven && !b.moving_vertices.empty() && !b.accepted_moving_vertices.empty();
    const std::vector<Vec2> a = own ? b.accepted_moving_vertices : b.driven ? b.accepted_vertices : b.vertices_at(t);
    const std::vector<Vec2> z = own ? b.moving_vertices : b.vertices_at(t_new);
    if (a.empty()) continue;
    double worst = 0, move = 0, h = 0;
    for (size_t k = 0; k < z.size(); ++k) {
      const Vec2 from = a.size() == z.size() ? a[k] : nearest_on(a, z[k]);
      double hk;
      const double n = cells_moved(g, from, z[k], hk);
      if (n > worst) worst = n, move = (z[k] - from).norm(), h = hk;
    }
    if (worst > 1 + 1e-9) {
      char buf[360];
      std::snprintf(buf, sizeof buf,
                    "embedded body '%s' moves %.4g m in the step from t = %.6g to %.6g, more than one cell "
                    "(%.3g cells of %.4g m where it moves); reduce time.step below %.4g s",
                    b.name.c_str(), move, t, t_new, worst, h, (t_new - t) / worst);
      if (worst > limit_cells * (1 + 1e-9)) throw StepTooLargeError(buf);
      return buf;
    }
  }
  return "";
}

}  // namespace asperity::fluid
