// BenchCommon.hpp -- small helpers the kernel benchmarks share (benchmark code only).
#pragma once

#include <algorithm>
#include <cmath>
#include <ctime>
#include <string>
#include <vector>

namespace spheropoly_bench {

// Median of v (the mean of the two middle values for an even count); NaN for none.
inline double median(std::vector<double> v)
{
	if (v.empty()) return std::nan("");
	std::sort(v.begin(), v.end());
	const std::size_t n = v.size();
	return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Today's date (UTC) as YYYY-MM-DD, recorded inside the result files (their names carry none).
inline std::string today()
{
	char              buf[32];
	const std::time_t t = std::time(nullptr);
	std::strftime(buf, sizeof buf, "%Y-%m-%d", std::gmtime(&t));
	return buf;
}

} // namespace spheropoly_bench
