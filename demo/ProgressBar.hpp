#pragma once

#include <cstdio>
#include <string>

namespace demo {

// A one-line progress bar for long tool runs ("tool: [#####.....]  50% writing"), redrawn in
// place on a terminal. Stages share one bar: each is given the part of the whole it covers.
class ProgressBar {
public:
    // Draws nothing when `enabled` is false (output not a terminal, or --quiet).
    ProgressBar(std::FILE* out, std::string tool, bool enabled);
    ~ProgressBar();
    ProgressBar(const ProgressBar&) = delete;
    ProgressBar& operator=(const ProgressBar&) = delete;

    // Starts a stage covering [begin, end) of the whole (fractions of 1).
    void stage(const char* name, double begin, double end);
    // Progress within the current stage, 0..1; redraws when the whole percentage changes.
    void update(double fraction);
    // Ends the line (also done by the destructor).
    void finish();

    // A GDALProgressFunc that forwards to update(); `data` is the ProgressBar.
    static int gdalCallback(double fraction, const char* message, void* data);

private:
    std::FILE* m_out;
    std::string m_tool;
    bool m_enabled;
    std::string m_stage;
    double m_begin = 0.0;
    double m_end = 1.0;
    int m_drawn = -1;
    bool m_open = false;
};

} // namespace demo
