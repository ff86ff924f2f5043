# Kernel unit tests: every test_*.cpp here is one GoogleTest executable, registered with ctest.
# They use only the header-only kernel (no YADE), with warnings as errors.
find_package(GTest REQUIRED)
find_package(Boost 1.71 REQUIRED)   # boost::multiprecision rationals for exact references
find_package(Threads REQUIRED)      # std::thread (Contacts.TwoThreadsSwappingPairsChangeNothing)
file(GLOB kernel_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${kernel_tests})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE spheropoly_kernel GTest::gtest GTest::gtest_main Boost::boost Threads::Threads)
  # The warnings of YADE's own build (the kernel is compiled into the plugin with them).
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wshadow -Wfloat-conversion -Wswitch-default -Wcast-align
    -Wpointer-arith -Wnarrowing -Wnon-virtual-dtor -Wsuggest-override -Wformat-security -Werror)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS kernel)
endforeach()
