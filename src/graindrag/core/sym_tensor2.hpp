// SPDX-License-Identifier: MIT
// Symmetric 2×2 tensor (stress, kinetic stress) in Cartesian components (core layer).
#pragma once

namespace graindrag {

/// A symmetric second-rank tensor in the plane, e.g. a stress σ_xx, σ_xy = σ_yx, σ_yy.
struct SymTensor2 {
    double xx = 0.0;
    double xy = 0.0;
    double yy = 0.0;

    constexpr SymTensor2& operator+=(const SymTensor2& o) { xx += o.xx; xy += o.xy; yy += o.yy; return *this; }
};

constexpr SymTensor2 operator+(SymTensor2 a, const SymTensor2& b) { return a += b; }
constexpr SymTensor2 operator*(double s, const SymTensor2& a) { return {s * a.xx, s * a.xy, s * a.yy}; }

}  // namespace graindrag
