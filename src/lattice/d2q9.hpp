#pragma once
// D2Q9 velocity set and weights, lattice units (dx = dt = 1, c_s^2 = 1/3).
// ZH16 Sec. 2.1 below Eq. (2): w0 = 4/9, w1..4 = 1/9, w5..8 = 1/36.
#include <array>

namespace thermosed::d2q9 {

inline constexpr int Q = 9;
inline constexpr std::array<int, Q> cx{0, 1, 0, -1, 0, 1, -1, -1, 1};
inline constexpr std::array<int, Q> cy{0, 0, 1, 0, -1, 1, 1, -1, -1};
inline constexpr std::array<double, Q> w{4.0 / 9,  1.0 / 9,  1.0 / 9,  1.0 / 9, 1.0 / 9,
                                         1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36};
inline constexpr std::array<int, Q> opposite{0, 3, 4, 1, 2, 7, 8, 5, 6};
inline constexpr double cs2 = 1.0 / 3.0;

}  // namespace thermosed::d2q9
