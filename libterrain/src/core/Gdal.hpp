#pragma once

#include <string>

// What every user of GDAL in the library shares: registration once per process, and errors kept
// off stderr so they reach the caller inside a terrain::Error instead.
namespace terrain::detail {

// Registers GDAL's drivers the first time it is called; thread-safe.
void ensureGdalRegistered();

// While alive, GDAL errors on this thread are collected instead of printed (GDAL's error
// handlers are per thread). lastMessage() is the most recent one, or empty.
class GdalErrorScope {
public:
    GdalErrorScope();
    ~GdalErrorScope();
    GdalErrorScope(const GdalErrorScope&) = delete;
    GdalErrorScope& operator=(const GdalErrorScope&) = delete;

    static std::string lastMessage();
};

} // namespace terrain::detail
