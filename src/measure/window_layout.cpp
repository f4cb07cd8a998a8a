// Regular orthogonal grids of measurement windows.
#include "measure/window_layout.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace demdfn {

WindowLayout grid_layout(const Domain& sample, const WindowLayoutOptions& options) {
  if (!(options.radius > 0.0)) throw Error("window layout: radius must be positive");
  const double spacing = options.spacing > 0.0 ? options.spacing : 2.0 * options.radius;
  if (!(spacing > 0.0) || !std::isfinite(spacing))
    throw Error("window layout: spacing must be positive");
  const Box box = sample.bounds();
  WindowLayout l;
  l.spacing = spacing;
  l.radius = options.radius;
  l.nx = std::max(1, static_cast<int>(std::ceil(box.width() / spacing - 1e-9)));
  l.ny = std::max(1, static_cast<int>(std::ceil(box.height() / spacing - 1e-9)));
  l.x0 = 0.5 * (box.x0 + box.x1) - 0.5 * (l.nx - 1) * spacing;
  l.y0 = 0.5 * (box.y0 + box.y1) - 0.5 * (l.ny - 1) * spacing;
  l.flags.assign(l.size(), 0);
  for (std::size_t k = 0; k < l.size(); ++k)
    if (!sample.contains_disc(l.centre(k), options.radius + options.margin))
      l.flags[k] |= kWindowCut;
  return l;
}

Domain model_extent(const StateView& model) {
  const ParticleStore& p = model.particles;
  if (p.size() == 0) throw Error("model extent: the model has no particles");
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    x0 = std::min(x0, p.x[k] - p.radius[k]);
    y0 = std::min(y0, p.y[k] - p.radius[k]);
    x1 = std::max(x1, p.x[k] + p.radius[k]);
    y1 = std::max(y1, p.y[k] + p.radius[k]);
  }
  return Domain::rectangle(x0, y0, x1, y1);
}

Domain packed_domain(const StateView& model, const Domain& nominal) {
  if (nominal.shape == Domain::Shape::rectangle) return model_extent(model);
  const ParticleStore& p = model.particles;
  if (p.size() == 0) throw Error("model extent: the model has no particles");
  double reach = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k)
    reach = std::max(
        reach, std::hypot(p.x[k] - nominal.centre.x, p.y[k] - nominal.centre.y) + p.radius[k]);
  return Domain::circle(nominal.centre, reach);
}

}  // namespace demdfn
