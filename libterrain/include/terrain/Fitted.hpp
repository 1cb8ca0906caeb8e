#pragma once

#include <concepts>

namespace terrain {

// A setting whose default follows the terrain. Left at its default it "follows": a Scene replaces
// it with a value fitted to the terrain's extent and height range (SceneDesc::fittedTo), so a
// 30 km DEM in metres gets a camera speed, fog distances and a water extent that suit it; until
// then value() is the default for the procedural island (the reference engine's number). Set by a
// designated initialiser, an assignment, a configuration file or --set, it is kept as given.
//
//   CameraDesc camera;                 // camera.maxSpeed follows (10 units/s on the island)
//   camera.maxSpeed = 250.0f;          // given: kept whatever the terrain
//   CameraDesc{.maxSpeed = 250.0f};    // the same
template <typename T>
class Fitted {
public:
    // A value that follows the terrain; `island` is what it is for the default island.
    static constexpr Fitted follow(T island) {
        Fitted f(island);
        f.m_given = false;
        return f;
    }

    // A given value (implicit, so `.maxSpeed = 250.0f` reads as a plain field would).
    constexpr Fitted(T value)
        : m_value(value) {}
    // A given value built in place, so `.position = {1.0f, 2.0f, 3.0f}` works for a vector.
    template <typename... Args>
    requires(sizeof...(Args) > 1 &&
             std::constructible_from<T, Args...>) constexpr Fitted(Args... args)
        : m_value(args...) {}

    // Assigning gives the value. (A template, so that `= {1.0f, 2.0f, 3.0f}` is the copy
    // assignment from a given Fitted rather than an ambiguous choice between the two.)
    template <typename U>
    requires std::convertible_to<U, T>
    constexpr Fitted& operator=(U&& value) {
        m_value = static_cast<T>(value);
        m_given = true;
        return *this;
    }

    constexpr operator const T&() const { return m_value; }
    constexpr const T& value() const { return m_value; }
    // True when the value was given and is kept; false while it follows the terrain.
    constexpr bool given() const { return m_given; }
    // Resolves the value: `fit` when it follows the terrain, else the given value; either way it
    // is given afterwards (a fitted desc is what a run used, and saving it pins every value).
    constexpr void resolve(const T& fit) {
        if (!m_given) {
            m_value = fit;
        }
        m_given = true;
    }

    // Equal values that both follow or are both given.
    friend constexpr bool operator==(const Fitted&, const Fitted&) = default;
    // The value alone, followed or given.
    friend constexpr bool operator==(const Fitted& a, const T& b) { return a.m_value == b; }

private:
    T m_value{};
    bool m_given = true;
};

} // namespace terrain
