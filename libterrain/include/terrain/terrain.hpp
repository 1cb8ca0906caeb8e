#pragma once

// Everything public in libterrain.
#include <terrain/Backend.hpp>
#include <terrain/ContextDesc.hpp>
#include <terrain/EglContext.hpp>
#include <terrain/Error.hpp>
#include <terrain/Extent.hpp>
#include <terrain/GerstnerGrid.hpp>
#include <terrain/GerstnerGridOutput.hpp>
#include <terrain/GerstnerSample.hpp>
#include <terrain/GerstnerWave.hpp>
#include <terrain/GerstnerWaves.hpp>
#include <terrain/GlContext.hpp>
#include <terrain/GlObjectCount.hpp>
#include <terrain/GlfwContext.hpp>
#include <terrain/HeadlessContext.hpp>
#include <terrain/Image.hpp>
#include <terrain/ImageLoadOptions.hpp>
#include <terrain/Key.hpp>
#include <terrain/Log.hpp>
#include <terrain/OsMesaContext.hpp>
#include <terrain/PixelType.hpp>
