#pragma once
// The tangent given to both pieces that meet at a joint inside a span.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace tpfit {

// The unit derivative at points[at] of a least-squares quadratic through the
// points within `half_window` positions on either side (chord-length
// parameter); zero when degenerate. A three-point estimate would carry the
// points' noise straight into the tangent, and a tangent off by e rad pulls a
// piece of length L off by about e L.
Eigen::Vector3d LeastSquaresTangent(const std::vector<Eigen::Vector3d>& points, std::size_t at,
                                    int half_window);

}  // namespace tpfit
