#include "core/Gdal.hpp"

#include <cpl_error.h>
#include <gdal.h>

#include <mutex>

namespace terrain::detail {

void ensureGdalRegistered() {
    static std::once_flag once;
    std::call_once(once, [] { GDALAllRegister(); });
}

GdalErrorScope::GdalErrorScope() {
    CPLPushErrorHandler(CPLQuietErrorHandler);
    CPLErrorReset();
}

GdalErrorScope::~GdalErrorScope() {
    CPLPopErrorHandler();
}

std::string GdalErrorScope::lastMessage() {
    const char* message = CPLGetLastErrorMsg();
    return message != nullptr ? std::string(message) : std::string();
}

} // namespace terrain::detail
