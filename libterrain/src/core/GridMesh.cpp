#include "core/GridMesh.hpp"

namespace terrain::detail {

std::vector<float> gridPoints(int quads, float offset, float span) {
    const int n = quads + 1;
    std::vector<float> points;
    points.reserve(std::size_t(n) * std::size_t(n) * 2);
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
            points.push_back(offset + span * float(i) / float(quads));
            points.push_back(offset + span * float(j) / float(quads));
        }
    }
    return points;
}

template <class Index>
std::vector<Index> gridTriangles(int quads) {
    const int n = quads + 1;
    std::vector<Index> index;
    index.reserve(std::size_t(quads) * std::size_t(quads) * 6);
    for (int j = 0; j < quads; ++j) {
        for (int i = 0; i < quads; ++i) {
            const auto a = Index(j * n + i);
            const auto b = Index(a + 1);
            const auto c = Index(a + n);
            const auto d = Index(c + 1);
            index.insert(index.end(), {a, c, b, b, c, d});
        }
    }
    return index;
}

template std::vector<std::uint16_t> gridTriangles<std::uint16_t>(int quads);
template std::vector<std::uint32_t> gridTriangles<std::uint32_t>(int quads);

} // namespace terrain::detail
