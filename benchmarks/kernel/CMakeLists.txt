# Kernel micro-benchmarks (Google Benchmark from Debian): every bench_*.cpp is one executable.
# Built only with -DSPHEROPOLY_BENCHMARKS=ON, never by the test run.
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)
file(GLOB kernel_benchmarks CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${kernel_benchmarks})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE spheropoly_kernel benchmark::benchmark)
  target_compile_options(${name} PRIVATE -O3 -Wall -Wextra -Werror)
endforeach()
target_link_libraries(bench_threads PRIVATE Threads::Threads) # std::thread (two-thread scaling)
