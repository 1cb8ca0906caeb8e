#pragma once

namespace terrain {

// The keys libterrain's viewer reacts to, independent of the window library.
enum class Key {
    Unknown,
    W,
    A,
    S,
    D,
    Minus,
    Plus, // '-' and '+' (also '=' and the keypad's - and +)
    N,
    L,
    M,
    F,
    P,
    R,
    H,
    F1,
    Escape,
};

enum class KeyAction { Press, Release, Repeat };

} // namespace terrain
