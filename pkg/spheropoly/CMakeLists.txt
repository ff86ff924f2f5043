# The YADE plugin: one shared library holding the spheropolytope classes, compiled with the
# target YADE's own definitions and flags (cmake/YadeTarget.cmake) and installed into its
# plugin directory, so that YADE loads it like a built-in package.
add_library(spheropoly SHARED
  SpheroPoly.cpp
  BodyChecks.cpp
  ConvexHull.cpp
  PeriodicBounds.cpp
  SpheroPolyGeom.cpp
  SpheroPolyPhys.cpp
  Law2_SpheroPolyGeom_SpheroPolyPhys_CundallStrack.cpp
  InteractionBalancer.cpp
  SpheroPolyCollider.cpp
  SpheroPolyInteractionLoop.cpp
  Gl1_SpheroPoly.cpp)
target_include_directories(spheropoly PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(spheropoly PRIVATE spheropoly_kernel yade_abi)
# The 3-D view's functors (Gl1_SpheroPoly.cpp) compile only for a YADE built with its GUI.
if(YADE_OPENGL)
  find_package(OpenGL REQUIRED COMPONENTS OpenGL GLX)
  target_link_libraries(spheropoly PRIVATE OpenGL::GL OpenGL::GLX)
endif()
set_target_properties(spheropoly PROPERTIES PREFIX "lib" OUTPUT_NAME "spheropoly")
install(TARGETS spheropoly LIBRARY DESTINATION "${YADE_PLUGIN_DIR}")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/py/spheropoly DESTINATION "${YADE_PY_DIR}"
  FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)

# Launchers: build/bin/yade and build/bin/yade-batch start the YADE this plugin was built for.
foreach(tool yade yade-batch)
  if(tool STREQUAL "yade")
    set(YADE_TARGET_EXECUTABLE "${YADE_EXECUTABLE}")
  else()
    set(YADE_TARGET_EXECUTABLE "${YADE_EXECUTABLE}-batch")
  endif()
  configure_file(${PROJECT_SOURCE_DIR}/cmake/yade-launcher.in ${CMAKE_BINARY_DIR}/bin/${tool}
    FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE @ONLY)
endforeach()
