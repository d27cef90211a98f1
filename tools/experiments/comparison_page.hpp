// The page of a comparison (`courier compare --html FILE.html`): one
// self-contained HTML file (style, script and data inline; nothing fetched)
// with predicted against simulated completion for every trial, a series per
// scheduler (distinct colour and marker; schedulers whose trials all
// coincide share one series, named together, so none hides another; each
// can be hidden), the point under the mouse named by trial and seed, and the
// per-scheduler summary and paired differences as `compare` prints them.
#pragma once

#include <string>

#include "tools/experiments/comparison.hpp"

namespace courier {

std::string comparison_page(const ComparisonSetup& setup, const ComparisonResult& result);

}  // namespace courier
