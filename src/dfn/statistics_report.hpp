// Statistics of a fracture set as JSON and as a short text summary (for `demdfn dfn stats`
// and run outputs).
#pragma once
#include <string>
#include <vector>

#include "dfn/mauldon.hpp"
#include "dfn/statistics.hpp"

namespace demdfn {

// JSON document: area, counts, P20, P21, length and orientation summaries and histograms,
// topology counts, and one entry per Mauldon circle. Undefined values are null.
std::string statistics_json(const DfnStatistics& stats,
                            const std::vector<MauldonEstimate>& circles);

// Human-readable summary, a few lines.
std::string statistics_text(const DfnStatistics& stats,
                            const std::vector<MauldonEstimate>& circles);

}  // namespace demdfn
