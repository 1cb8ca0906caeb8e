#pragma once

// The configuration's names of the enumerations SceneDesc holds, one table each, so JSON
// reading, writing and the generated reference (core/SceneDescJson.cpp) agree on them.
#include <terrain/SkyModel.hpp>
#include <terrain/SpawnDistribution.hpp>
#include <terrain/ToneMapping.hpp>

#include "core/DescCheck.hpp"

#include <array>
#include <string>
#include <string_view>
#include <utility>

namespace terrain::detail {

template <class E>
struct EnumNames; // specialised below: `static constexpr std::array<std::pair<E, const char*>, N>
                  // kNames`

template <>
struct EnumNames<SpawnDistribution> {
    static constexpr std::array<std::pair<SpawnDistribution, const char*>, 2> kNames{{
        {SpawnDistribution::UniformDisc, "uniformDisc"},
        {SpawnDistribution::CentreBiased, "centreBiased"},
    }};
};

template <>
struct EnumNames<SkyModel> {
    static constexpr std::array<std::pair<SkyModel, const char*>, 2> kNames{{
        {SkyModel::Gradient, "gradient"},
        {SkyModel::Preetham, "preetham"},
    }};
};

template <>
struct EnumNames<ToneMapping> {
    static constexpr std::array<std::pair<ToneMapping, const char*>, 2> kNames{{
        {ToneMapping::None, "none"},
        {ToneMapping::Aces, "aces"},
    }};
};

// The name of `value` ("" for a value outside the table).
template <class E>
const char* enumName(E value) {
    for (const auto& [e, name] : EnumNames<E>::kNames) {
        if (e == value) {
            return name;
        }
    }
    return "";
}

// The names in words, for errors: "\"a\", \"b\" or \"c\"".
template <class E>
std::string enumChoices() {
    std::string text;
    const auto& names = EnumNames<E>::kNames;
    for (std::size_t i = 0; i < names.size(); ++i) {
        text += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ");
        text += std::string("\"") + names[i].second + "\"";
    }
    return text;
}

// Throws Error naming `field` unless `value` is one of the table's (an enum read from bytes, or
// cast from a number, can hold any value).
template <class E>
void checkEnum(std::string_view field, E value) {
    if (enumName(value)[0] == '\0') {
        failField(field, enumChoices<E>(), static_cast<int>(value));
    }
}

} // namespace terrain::detail
