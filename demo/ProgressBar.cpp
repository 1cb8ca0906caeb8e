#include "ProgressBar.hpp"

#include <algorithm>
#include <cmath>

namespace demo {

ProgressBar::ProgressBar(std::FILE* out, std::string tool, bool enabled)
    : m_out(out)
    , m_tool(std::move(tool))
    , m_enabled(enabled) {}

ProgressBar::~ProgressBar() {
    finish();
}

void ProgressBar::stage(const char* name, double begin, double end) {
    m_stage = name;
    m_begin = begin;
    m_end = end;
    m_drawn = -1;
    update(0.0);
}

void ProgressBar::update(double fraction) {
    if (!m_enabled) {
        return;
    }
    const double whole = m_begin + (m_end - m_begin) * std::clamp(fraction, 0.0, 1.0);
    const int percent = int(std::floor(whole * 100.0));
    if (percent == m_drawn) {
        return;
    }
    m_drawn = percent;
    constexpr int kWidth = 30;
    const int filled = percent * kWidth / 100;
    std::string bar(std::size_t(filled), '#');
    bar.append(std::size_t(kWidth - filled), '.');
    // Trailing spaces clear a longer stage name left from the previous draw.
    std::fprintf(m_out, "\r%s: [%s] %3d%% %-10s", m_tool.c_str(), bar.c_str(), percent,
                 m_stage.c_str());
    std::fflush(m_out);
    m_open = true;
}

void ProgressBar::finish() {
    if (m_open) {
        std::fputc('\n', m_out);
        std::fflush(m_out);
        m_open = false;
    }
}

int ProgressBar::gdalCallback(double fraction, const char* /*message*/, void* data) {
    static_cast<ProgressBar*>(data)->update(fraction);
    return 1; // go on
}

} // namespace demo
