#pragma once

// Include this (never a system GL header) in gl and render code: it gives the usual GL names,
// each calling through the table of the context current on this thread.
#include "gl/GlFunctions.hpp"

#include "gl/GlCallMacros.inc"
