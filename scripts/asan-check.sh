#!/usr/bin/env bash
# The whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer (GCC, -march=native:
# the AVX-512 kernels here; their intrinsics' own accesses may escape it, the code around them
# does not). Any report fails the test that shows it (-fno-sanitize-recover). OpenMPI leaks at
# MPI_Finalize (every frame of those leaks in libmpi, libopen-pal or its plug-ins), so the one
# test that runs mpirun does without the leak check. About 11 minutes on 2 cores.
#   scripts/asan-check.sh          (build folder build-asan)
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=build-asan
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -march=native"
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGRAINDRAG_BUILD_TESTS=ON \
  -DGRAINDRAG_BUILD_BENCHMARKS=OFF -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" > "$build_dir.cmake.log" 2>&1 \
  || { cat "$build_dir.cmake.log"; exit 1; }
cmake --build "$build_dir" -j "$(nproc)"
ctest --test-dir "$build_dir" --output-on-failure -j "$(nproc)" --timeout 1200 -E 'Mpi'
ASAN_OPTIONS="detect_leaks=0 ${ASAN_OPTIONS:-}" ctest --test-dir "$build_dir" --output-on-failure --timeout 1200 -R 'Mpi'
