#pragma once

#include "DemoOptions.hpp"

namespace demo {

// Renders frames without a window; returns the process exit status.
int runHeadless(const DemoOptions& options);
// Opens a window and runs the interactive viewer until Escape; returns the exit status.
int runWindow(const DemoOptions& options);

} // namespace demo
