// SPDX-License-Identifier: MIT
// Google Benchmark micro-benchmarks of the engine kernels on the paper's bed (N = 10^4):
// force evaluation (screening + contact law + scatter + intruder), disk–ellipse contact, kicks
// and drift (separate and fused), neighbour-list rebuild, and one full step. Items/s are
// particle-steps/s.
#include <benchmark/benchmark.h>

#include "graindrag/contact/contact_params.hpp"
#include "graindrag/core/rng.hpp"
#include "graindrag/engine/forces.hpp"
#include "graindrag/engine/integrator.hpp"
#include "graindrag/engine/simulation.hpp"
#include "graindrag/engine/system_builder.hpp"
#include "graindrag/geometry/disk_ellipse_contact.hpp"

using namespace graindrag;
using namespace graindrag::engine;

namespace {
const State& paper_bed() {
    static const State s = [] {
        State st = build_packed_state(SystemParams{}, IntruderParams{}, PackingParams{.velocity_spread = 0.01});
        return st;
    }();
    return s;
}
EngineParams paper_params() {
    EngineParams p;
    p.contact.eta_n = p.contact.eta_t = contact::normal_damping_from_restitution(0.9, 1.0, 0.5);
    p.dt = 0.02 * contact::contact_time(p.contact.eta_n, 1.0, 0.5);
    return p;
}
}  // namespace

static void BM_ForceEvaluation(benchmark::State& b) {
    State s = paper_bed();
    NeighborList list;
    list.build(s.box, s.disks, s.intruder, 0.3);
    ForceScratch scratch;
    const auto p = paper_params();
    for (auto _ : b) benchmark::DoNotOptimize(compute_forces(p, s.box, s.disks, s.intruder, list, scratch));
    b.SetItemsProcessed(b.iterations() * static_cast<std::int64_t>(s.disks.n_mobile));
}
BENCHMARK(BM_ForceEvaluation);

static void BM_NeighborRebuild(benchmark::State& b) {
    const State& s = paper_bed();
    NeighborList list;
    for (auto _ : b) list.build(s.box, s.disks, s.intruder, 0.3);
    b.SetItemsProcessed(b.iterations() * static_cast<std::int64_t>(s.disks.n_mobile));
}
BENCHMARK(BM_NeighborRebuild);

static void BM_KickDrift(benchmark::State& b) {
    State s = paper_bed();
    const auto reference = s.disks.position;
    for (auto _ : b) {
        kick_disks(s.disks, 0.02, 2e-5);
        benchmark::DoNotOptimize(drift_disks(s.box, s.disks, 1e-9, reference));
    }
    b.SetItemsProcessed(b.iterations() * static_cast<std::int64_t>(s.disks.n_mobile));
}
BENCHMARK(BM_KickDrift);

// Both half kicks of the time loop (closing, opening) and the drift. Argument: 1 with basal
// friction, 0 without. μ_b g = 10⁻⁹ is small enough that no grain of this bed (speeds ~10⁻²)
// stops within the run, so every kick takes the sliding path.
static void BM_KickDriftFused(benchmark::State& b) {
    State s = paper_bed();
    const auto reference = s.disks.position;
    const double mu_b_g = b.range(0) != 0 ? 1e-9 : 0.0;
    for (auto _ : b) benchmark::DoNotOptimize(kick_drift_disks(s.box, s.disks, 0.02, mu_b_g, 1e-9, reference, true));
    b.SetItemsProcessed(b.iterations() * static_cast<std::int64_t>(s.disks.n_mobile));
}
BENCHMARK(BM_KickDriftFused)->Arg(0)->Arg(1);

static void BM_DiskEllipseContact(benchmark::State& b) {
    Rng rng(1);
    std::vector<Vec2> points(4096);
    for (auto& p : points) p = {rng.uniform(-9.0, 9.0), rng.uniform(-5.5, 5.5)};
    const geometry::EllipsePose e{7.5, 3.75, {}, 0.3};
    std::size_t k = 0;
    for (auto _ : b) benchmark::DoNotOptimize(geometry::disk_ellipse_contact(e, points[k++ & 4095], 0.5));
    b.SetItemsProcessed(b.iterations());
}
BENCHMARK(BM_DiskEllipseContact);

static void BM_FullStep(benchmark::State& b) {
    Simulation sim(paper_params(), paper_bed());
    for (auto _ : b) sim.step();
    b.SetItemsProcessed(b.iterations() * static_cast<std::int64_t>(sim.state().disks.n_mobile));
}
BENCHMARK(BM_FullStep);

BENCHMARK_MAIN();
