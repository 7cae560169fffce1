# The musclesim library: physics (activation dynamics, Millard curves) and, later, the Simbody force
# elements. Exported as musclesim::plugin for find_package(musclesim) and add_subdirectory alike.
add_library(musclesim_plugin
    src/BogackiShampineIntegrator.cpp
    src/StiffnessSwitchingIntegrator.cpp
    src/SystemEvaluator.cpp
    src/Log.cpp
    src/ModelBuilder.cpp
    src/ModelSpec.cpp
    src/MuscleForce.cpp
    src/MusclePath.cpp
    src/Simulation.cpp
    src/Trajectory.cpp
    src/TrajectoryColumns.cpp
    src/TrajectoryStatistics.cpp
    src/physics/Excitation.cpp
    src/physics/ActivationDynamics.cpp
    src/physics/FixedWidthPennation.cpp
    src/physics/MillardConfiguration.cpp
    src/physics/MillardMuscle.cpp
    src/physics/ParameterError.cpp
    src/physics/curves/CurveCorner.cpp
    src/physics/curves/ForceVelocityKnots.cpp
    src/physics/curves/SegmentedQuinticBezierCurve.cpp
    src/physics/curves/ActiveForceLengthCurve.cpp
    src/physics/curves/ForceVelocityCurve.cpp
    src/physics/curves/ForceVelocityInverseCurve.cpp
    src/physics/curves/FiberForceLengthCurve.cpp
    src/physics/curves/TendonForceLengthCurve.cpp
)
add_library(musclesim::plugin ALIAS musclesim_plugin)

set_target_properties(musclesim_plugin PROPERTIES
    OUTPUT_NAME musclesim
    EXPORT_NAME plugin
    POSITION_INDEPENDENT_CODE ON
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR})
target_compile_features(musclesim_plugin PUBLIC cxx_std_17)
target_include_directories(musclesim_plugin
    PUBLIC
        $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
        $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE
        ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(musclesim_plugin PUBLIC ${MUSCLESIM_SIMBODY_TARGETS})
# Everything that includes Simbody's headers, here and in consumers, must agree with how Simbody
# was built about NDEBUG, or State internals disagree (cmake/SimbodyBuildFlavor.cmake).
if(MUSCLESIM_SIMBODY_WITHOUT_NDEBUG)
    target_compile_options(musclesim_plugin PUBLIC -UNDEBUG) # Debian's package
else()
    target_compile_definitions(musclesim_plugin PUBLIC NDEBUG) # a Release build, also in Debug
endif()
musclesim_set_warnings(musclesim_plugin)

# The file formats, a separate target so embedders need not link them.
# tinyxml2 (found by the top-level CMakeLists) parses .osim files: small, maintained, and it keeps
# the line of every element, which the reader's error messages need.
add_library(musclesim_io
    src/io/AtomicFile.cpp
    src/io/CsvWriter.cpp
    src/io/Sto.cpp
    src/io/Plot.cpp
    src/io/OsimElement.cpp
    src/io/OsimReader.cpp
    src/io/OsimSettings.cpp
)
add_library(musclesim::io ALIAS musclesim_io)
set_target_properties(musclesim_io PROPERTIES OUTPUT_NAME musclesim_io EXPORT_NAME io
                                              POSITION_INDEPENDENT_CODE ON)
target_link_libraries(musclesim_io PUBLIC musclesim_plugin PRIVATE tinyxml2::tinyxml2)
target_include_directories(musclesim_io PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
musclesim_set_warnings(musclesim_io)

# ---- install and package export ----
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS musclesim_plugin musclesim_io EXPORT musclesimTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/musclesim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

set(musclesim_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/musclesim)
install(EXPORT musclesimTargets NAMESPACE musclesim:: DESTINATION ${musclesim_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/musclesimConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/musclesimConfig.cmake
    INSTALL_DESTINATION ${musclesim_cmake_dir})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/musclesimConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/musclesimConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/musclesimConfigVersion.cmake
        DESTINATION ${musclesim_cmake_dir})
