// SPDX-License-Identifier: MIT
// Coarse-grained continuum fields from grains and contacts: density, velocity, kinetic and
// contact stress on a grid, averaged over snapshots (analysis layer).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "graindrag/core/sym_tensor2.hpp"
#include "graindrag/core/vec2.hpp"

namespace graindrag::analysis {

/// Regular grid of nodes (x0 + k h, y0 + l h), k < nx, l < ny; node (k, l) is index l·nx + k.
struct FieldGrid {
    double x0 = 0.0;       ///< [d]
    double y0 = 0.0;       ///< [d]
    double spacing = 0.5;  ///< h > 0 [d]
    std::size_t nx = 0;
    std::size_t ny = 0;

    [[nodiscard]] std::size_t size() const { return nx * ny; }
    [[nodiscard]] Vec2 node(std::size_t k, std::size_t l) const {
        return {x0 + spacing * static_cast<double>(k), y0 + spacing * static_cast<double>(l)};
    }
    /// The grid of spacing h whose nodes cover [−half_x, half_x] × [−half_y, half_y] symmetrically.
    static FieldGrid centred(double half_x, double half_y, double spacing);
    /// Throws ConfigError naming the field unless spacing > 0 and nx, ny >= 2.
    void validate() const;
};

/// One snapshot, in the frame of the fields (e.g. the intruder's), as plain arrays. Grain g has
/// `position[g]`, `velocity[g]`, `mass[g]`. Contact c contributes its force `contact_force[c]`
/// (on the grain at `contact_end[c]`) along the segment from contact_end[c] − contact_branch[c]
/// to contact_end[c]: for two grains the line between their centres (branch r_ij = r_i − r_j,
/// force F_ij on i), for a grain on a rigid body the line from the contact point to the grain.
struct FieldSnapshot {
    std::span<const Vec2> position;        ///< [d]
    std::span<const Vec2> velocity;        ///< [d/τ]
    std::span<const double> mass;          ///< [m]
    std::span<const Vec2> contact_end;     ///< [d]
    std::span<const Vec2> contact_branch;  ///< [d]
    std::span<const Vec2> contact_force;   ///< [k_n d]
};

/// Time-averaged fields, one value per grid node. Stresses are compressive-positive, as the
/// paper's σ_αβ = (1/S) Σ_i (m_i v_i,α v_i,β + ½ Σ_j r_ij,α F_ij,β) (ERRATA: sign convention).
struct CoarseFields {
    FieldGrid grid;
    std::size_t snapshots = 0;
    std::vector<double> density;               ///< ρ = ⟨Σ m_i φ(r − r_i)⟩           [m/d²]
    std::vector<Vec2> momentum;                ///< p = ⟨Σ m_i v_i φ(r − r_i)⟩       [m/(d τ)]
    std::vector<Vec2> velocity;                ///< u = ⟨p⟩/⟨ρ⟩ (NaN where ⟨ρ⟩ = 0)  [d/τ]
    /// Kinetic stress about the local mean flow: ⟨Σ m_i v_i v_i φ⟩ − ⟨ρ⟩ u u     [k_n/d]
    std::vector<SymTensor2> kinetic_stress;
    /// Contact stress, symmetric part of ⟨Σ_c b_c ⊗ F_c ∫₀¹ φ(r − r_c + s b_c) ds⟩ [k_n/d]
    std::vector<SymTensor2> contact_stress;
    /// Antisymmetric part ½(σ_xy − σ_yx) of the contact stress (couple stresses of friction)
    std::vector<double> contact_stress_antisymmetric;

    /// σ = kinetic + contact stress at node index n.
    [[nodiscard]] SymTensor2 stress(std::size_t n) const { return kinetic_stress[n] + contact_stress[n]; }
};

/// Coarse-graining with the 2D Gaussian φ(r) = exp(−|r|²/w²)/(π w²) of width w (Zhang,
/// Behringer & Goldhirsch 2010; the paper's "width 2d"), cut off at 3w (a mass fraction
/// e⁻⁹ ≈ 1.2·10⁻⁴ left out). Contact forces are spread along their branch with the exact line
/// integral of φ (an erf), so the stress integrates to the virial: Σ over the grid of σ h² →
/// Σ_c b_c ⊗ F_c. Accumulates sums over snapshots; average() divides by their number.
class CoarseGrainer {
public:
    /// Throws ConfigError unless the grid is valid and width > 0.
    CoarseGrainer(FieldGrid grid, double width);

    /// Add one snapshot. Throws std::invalid_argument if the span lengths do not match.
    void add(const FieldSnapshot& snapshot);
    [[nodiscard]] std::size_t snapshots() const { return snapshots_; }
    [[nodiscard]] CoarseFields average() const;
    [[nodiscard]] const FieldGrid& grid() const { return grid_; }
    [[nodiscard]] double width() const { return width_; }

    /// The raw sums (accumulators_per_node per node) and the snapshot count, for a checkpoint.
    static constexpr std::size_t accumulators_per_node = 10;
    [[nodiscard]] const std::vector<double>& sums() const { return sums_; }
    /// Restore sums() and snapshots() of an identical grainer. Throws std::invalid_argument on a
    /// size mismatch.
    void restore(std::size_t snapshots, std::vector<double> sums);

private:
    FieldGrid grid_;
    double width_;
    std::size_t snapshots_ = 0;
    std::vector<double> sums_;  // per node: ρ, p_x, p_y, K_xx, K_xy, K_yy, C_xx, C_xy, C_yx, C_yy
};

/// Bilinear interpolation of node values `v` (grid order) at `r`; NaN outside the grid.
double interpolate(const FieldGrid& grid, std::span<const double> v, Vec2 r);

}  // namespace graindrag::analysis
