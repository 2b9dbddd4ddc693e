// Mathematical constants used across modules, defined once (a translation
// unit's own copy in an anonymous namespace would collide with another's in
// a unity build).
#pragma once

namespace tg {

inline constexpr double kPi = 3.14159265358979323846;

}  // namespace tg
