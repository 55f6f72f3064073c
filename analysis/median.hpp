#pragma once
// The two medians the project uses, named by what they are: the textbook one for reports and
// claims, and the upper one the RD-pattern rules were tuned with (changing it would move their
// thresholds).
#include <vector>

namespace amoeba::analysis {

// The middle value, or the mean of the two middle ones of an even count, over the finite
// values; NaN when none is finite.
double median(std::vector<double> v);

// The upper median: the (n / 2)-th smallest value (of an even count, the upper of the two
// middle ones); 0 when empty.
double upper_median(std::vector<double> v);

}  // namespace amoeba::analysis
