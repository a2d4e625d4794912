#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace uavsim::sim {

// Decimation of plotted series, so a report of a long flight stays small while every
// peak a reader looks for (the worst tracking error, the closest pass) stays in it.

// Indices of a time series x (non-decreasing) and y to keep: the first and the last,
// and in each of `buckets` equal intervals of x the minimum and the maximum of y, in
// order. At most 2 * buckets + 2 indices; all of them when there are no more than that.
// Non-finite values of y are skipped. Throws std::invalid_argument when x and y differ
// in length or buckets < 1.
std::vector<std::size_t> decimateMinMax(const std::vector<double>& x, const std::vector<double>& y,
                                        std::size_t buckets);

// Indices of the points of a polyline to keep so that no dropped point is farther than
// `tolerance` from the simplified polyline (Ramer-Douglas-Peucker, iterative). Keeps the
// first and last points. Throws std::invalid_argument for a negative tolerance.
std::vector<std::size_t> simplifyPolyline(const std::vector<Eigen::Vector2d>& points,
                                          double tolerance);

}  // namespace uavsim::sim
