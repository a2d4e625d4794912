#pragma once

#include <string>

#include "sim/report/batch_comparison.h"

namespace uavsim::sim {

// compare.html, self-contained and offline, in the batch report's style: both batches,
// the success rates with the difference and its interval, a table of every metric
// (medians, difference with its bootstrap interval, rank test and p-value), and per
// metric that varies the two distributions side by side on the same bins and axes
// (with the run-by-run differences when paired). Every string is escaped.
std::string compareHtml(const BatchComparison& comparison);

}  // namespace uavsim::sim
