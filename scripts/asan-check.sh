#!/usr/bin/env bash
# The whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer (GCC, -march=native:
# the AVX-512 kernels here; their intrinsics' own accesses may escape it, the code around them
# does not). Any report fails the test that shows it (-fno-sanitize-recover). OpenMPI leaks at
# MPI_Finalize (every such allocation is made in libmpi, libopen-pal or its plug-ins): those
# leaks are suppressed by module (scripts/lsan-openmpi.supp). About 11 minutes on 2 cores.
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
# The MPI sweep: OpenMPI's leaks suppressed by module. Their allocation stacks reach a named
# module only through the slow unwinder (the plug-ins' frames are gone by the report); a leak
# of ours on the MPI path is still reported (tried: a malloc left in MpiContext fails the test),
# unless its allocation passes through OpenMPI (an MPI object never freed).
LSAN_OPTIONS="suppressions='$PWD/scripts/lsan-openmpi.supp' print_suppressions=0 fast_unwind_on_malloc=0 ${LSAN_OPTIONS:-}" \
  ctest --test-dir "$build_dir" --output-on-failure --timeout 1200 -R 'Mpi'
