#!/usr/bin/env bash
# The threaded engine under ThreadSanitizer: the whole suite built with clang,
# LLVM's OpenMP runtime (libomp) and its Archer tool, which tells ThreadSanitizer what OpenMP's
# barriers and regions order (GCC's libgomp is not instrumented: every barrier would be reported).
# Fails on any report. The wavefront's spin-waits on a team and the force blocks' spills are what
# it watches most (docs/performance.md, session 20). Needs clang and libomp-dev (Debian: clang-14,
# libomp-14-dev); exits 0 with a message where they are missing. Two builds: -march=native and
# portable. Clang 14 instruments accesses of up to 16 bytes only: the native build's 32- and
# 64-byte vector loads and stores (the AVX-512 kernels) are invisible to it, and it checks the
# scalar code around them; the portable build checks the kernels' logic in scalar form (where
# session 20 found a race). Each runs on teams of 2 and 3 threads, and the end-to-end tests (the
# executable) on 2: about 17 minutes on 2 cores.
#   [TSAN_ARCHES="native portable"] scripts/tsan-check.sh [ctest -R regex]
#                                               (build folders build-tsan-native, -portable)
set -euo pipefail
cd "$(dirname "$0")/.."
filter="${1:-}"
cxx="$(command -v clang++ || true)"
archer=""
for lib in /usr/lib/llvm-*/lib/libarcher.so; do [ -e "$lib" ] && archer="$lib"; done
if [ -z "$cxx" ] || [ -z "$archer" ]; then
  echo "tsan-check: skipped (needs clang++ and LLVM's libomp with libarcher.so: apt-get install clang libomp-dev)"
  exit 0
fi
libomp="$(dirname "$archer")/libomp.so"
export OMP_TOOL_LIBRARIES="$archer" LD_LIBRARY_PATH="$(dirname "$archer")${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
export TSAN_OPTIONS="halt_on_error=1 exitcode=66 ignore_noninstrumented_modules=1 ${TSAN_OPTIONS:-}"
for arch in ${TSAN_ARCHES:-native portable}; do
  build_dir="build-tsan-$arch"
  arch_flag=""; [ "$arch" = native ] && arch_flag="-march=native"
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$cxx" \
    -DGRAINDRAG_ENABLE_MPI=OFF -DGRAINDRAG_BUILD_BENCHMARKS=OFF \
    -DCMAKE_CXX_FLAGS="-fsanitize=thread $arch_flag" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread" \
    -DOpenMP_CXX_FLAGS="-fopenmp=libomp" -DOpenMP_CXX_LIB_NAMES=omp -DOpenMP_omp_LIBRARY="$libomp" \
    > "$build_dir.cmake.log" 2>&1 || { cat "$build_dir.cmake.log"; exit 1; }
  cmake --build "$build_dir" -j "$(nproc)"
  # Teams of 2 and 3 threads (the tests pick their own counts where they compare them).
  for threads in 2 3; do
    echo "tsan-check: $arch build, OMP_NUM_THREADS=$threads"
    OMP_NUM_THREADS=$threads ctest --test-dir "$build_dir" --output-on-failure -j 1 -L "unit|validation" \
      ${filter:+-R "$filter"} --timeout 1200
  done
  # The end-to-end tests run the executable (built with ThreadSanitizer too: its huge-page
  # operator new steps aside for the sanitizer's), once, on 2 threads: checkpoints, sweeps,
  # fields and the benchmark scripts' runs. About 2 minutes a build.
  echo "tsan-check: $arch build, end-to-end, OMP_NUM_THREADS=2"
  OMP_NUM_THREADS=2 ctest --test-dir "$build_dir" --output-on-failure -j 1 -L e2e ${filter:+-R "$filter"} \
    --timeout 1200
done
