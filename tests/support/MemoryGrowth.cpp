#include "support/MemoryGrowth.hpp"

#include <malloc.h>

#include <algorithm>
#include <fstream>

namespace terrain::test {

double medianGrowthBytesPerFrame(const std::vector<long long>& samples, int framesPerSample) {
    std::vector<double> rates;
    for (std::size_t k = 1; k < samples.size(); ++k) {
        rates.push_back(double(samples[k] - samples[k - 1]) / double(framesPerSample));
    }
    if (rates.empty()) {
        return 0.0;
    }
    std::sort(rates.begin(), rates.end());
    const std::size_t n = rates.size();
    return n % 2 == 1 ? rates[n / 2] : 0.5 * (rates[n / 2 - 1] + rates[n / 2]);
}

long long residentBytes() {
    malloc_trim(0);
    std::ifstream statm("/proc/self/statm");
    long long size = 0;
    long long resident = 0;
    statm >> size >> resident;
    return resident * 4096;
}

} // namespace terrain::test
