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

std::vector<int> gridBorder(int quads) {
    const int n = quads + 1;
    std::vector<int> border;
    border.reserve(std::size_t(quads) * 4);
    for (int i = 0; i < quads; ++i) {
        border.push_back(i); // z = 0, x rising
    }
    for (int j = 0; j < quads; ++j) {
        border.push_back(j * n + quads); // x = quads, z rising
    }
    for (int i = quads; i > 0; --i) {
        border.push_back(quads * n + i); // z = quads, x falling
    }
    for (int j = quads; j > 0; --j) {
        border.push_back(j * n); // x = 0, z falling
    }
    return border;
}

template <class Index>
std::vector<Index> skirtTriangles(int quads, Index first) {
    const std::vector<int> border = gridBorder(quads);
    const std::size_t count = border.size();
    std::vector<Index> index;
    index.reserve(count * 6);
    for (std::size_t k = 0; k < count; ++k) {
        const std::size_t next = (k + 1) % count;
        const auto a = Index(border[k]);
        const auto b = Index(border[next]);
        const auto below = Index(first + k);
        const auto nextBelow = Index(first + next);
        index.insert(index.end(), {a, b, below, b, nextBelow, below});
    }
    return index;
}

template std::vector<std::uint16_t> skirtTriangles<std::uint16_t>(int quads, std::uint16_t first);
template std::vector<std::uint32_t> skirtTriangles<std::uint32_t>(int quads, std::uint32_t first);

} // namespace terrain::detail
