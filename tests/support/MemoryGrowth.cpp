#include "support/MemoryGrowth.hpp"

#include <algorithm>

namespace terrain::test {

double medianGrowthBytesPerFrame(const std::vector<long long>& residentBytes, int framesPerSample) {
    std::vector<double> rates;
    for (std::size_t k = 1; k < residentBytes.size(); ++k) {
        rates.push_back(double(residentBytes[k] - residentBytes[k - 1]) / double(framesPerSample));
    }
    if (rates.empty()) {
        return 0.0;
    }
    std::sort(rates.begin(), rates.end());
    const std::size_t n = rates.size();
    return n % 2 == 1 ? rates[n / 2] : 0.5 * (rates[n / 2 - 1] + rates[n / 2]);
}

} // namespace terrain::test
