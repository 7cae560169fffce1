# The musclesim library, in layers (docs/ARCHITECTURE.md):
# - musclesim::base — what every layer shares and that needs only the standard library: parameter
#   errors, numbers as text, the numeric constants of OpenSim and Simbody.
# - musclesim::physics — the muscle as plain code of scalars (activation dynamics, Millard curves,
#   pennation, the equilibrium solve, excitation functions). It links nothing and is compiled
#   without Simbody's include directories, so a physics file that includes Simbody fails to build.
# - musclesim::plugin — the Simbody layer on top (force element and path, building a model from its
#   description, integrators, simulation, logging).
# - musclesim::io — file formats (below), so embedders need not link them.
# Exported for find_package(musclesim) and add_subdirectory alike.
add_library(musclesim_base
    src/base/NumberText.cpp
    src/base/ParameterError.cpp
)
add_library(musclesim::base ALIAS musclesim_base)
set_target_properties(musclesim_base PROPERTIES
    OUTPUT_NAME musclesim_base
    EXPORT_NAME base
    POSITION_INDEPENDENT_CODE ON)
target_compile_features(musclesim_base PUBLIC cxx_std_17)
target_include_directories(musclesim_base PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
musclesim_set_warnings(musclesim_base)

add_library(musclesim_physics
    src/physics/CoordinateLimit.cpp
    src/physics/Excitation.cpp
    src/physics/reflexes/ReflexLaw.cpp
    src/physics/motions/RampAndHold.cpp
    src/physics/functions/FunctionData.cpp
    src/physics/functions/PiecewiseFunctions.cpp
    src/physics/functions/SimmSpline.cpp
    src/physics/functions/ControlLinear.cpp
    src/physics/functions/ClosedFormFunctions.cpp
    src/physics/ActivationDynamics.cpp
    src/physics/FixedWidthPennation.cpp
    src/physics/MillardConfiguration.cpp
    src/physics/MillardMuscle.cpp
    src/physics/MillardSolution.cpp
    src/physics/MillardEquilibrium.cpp
    src/physics/curves/CurveCorner.cpp
    src/physics/curves/ForceVelocityKnots.cpp
    src/physics/curves/SegmentedQuinticBezierCurve.cpp
    src/physics/curves/ActiveForceLengthCurve.cpp
    src/physics/curves/ForceVelocityCurve.cpp
    src/physics/curves/ForceVelocityInverseCurve.cpp
    src/physics/curves/FiberForceLengthCurve.cpp
    src/physics/curves/TendonForceLengthCurve.cpp
    src/physics/thelen/ThelenForceLengthCurves.cpp
    src/physics/thelen/ThelenForceVelocity.cpp
    src/physics/thelen/ThelenMuscle.cpp
)
add_library(musclesim::physics ALIAS musclesim_physics)
set_target_properties(musclesim_physics PROPERTIES
    OUTPUT_NAME musclesim_physics
    EXPORT_NAME physics
    POSITION_INDEPENDENT_CODE ON)
target_compile_features(musclesim_physics PUBLIC cxx_std_17)
target_include_directories(musclesim_physics
    PUBLIC
        $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
        $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE
        ${CMAKE_CURRENT_SOURCE_DIR}/src/physics)
target_link_libraries(musclesim_physics PUBLIC musclesim_base)
musclesim_set_warnings(musclesim_physics)

add_library(musclesim_plugin
    src/support/Log.cpp
    src/simbody/CoordinateLimitForce.cpp
    src/simbody/GcvSpline.cpp
    src/simbody/JointFunction.cpp
    src/simbody/MuscleForce.cpp
    src/simbody/ReflexSensor.cpp
    src/simbody/MusclePath.cpp
    src/simbody/PrescribedAngleMotion.cpp
    src/model/ModelSpec.cpp
    src/model/MuscleSpec.cpp
    src/model/ArmModels.cpp
    src/model/BuiltModel.cpp
    src/model/PinTreeDynamics.cpp
    src/integrators/BogackiShampineIntegrator.cpp
    src/integrators/StepControl.cpp
    src/integrators/BogackiShampineRosenbrockIntegrator.cpp
    src/integrators/StiffnessSwitchingPolicy.cpp
    src/integrators/SystemEvaluator.cpp
    src/simulation/AccuracyCalibration.cpp
    src/simulation/Simulation.cpp
    src/simulation/Stepper.cpp
    src/simulation/ClinicalStretch.cpp
    src/simulation/PendulumDrop.cpp
    src/simulation/Trajectory.cpp
    src/simulation/TrajectoryColumns.cpp
    src/simulation/TrajectoryStatistics.cpp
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
target_link_libraries(musclesim_plugin PUBLIC musclesim_physics ${MUSCLESIM_SIMBODY_TARGETS})
# Everything that includes Simbody's headers, here and in consumers, must agree with how Simbody
# was built about NDEBUG, or State internals disagree (cmake/SimbodyBuildFlavor.cmake).
if(MUSCLESIM_SIMBODY_WITHOUT_NDEBUG)
    target_compile_options(musclesim_plugin PUBLIC -UNDEBUG) # Debian's package
else()
    target_compile_definitions(musclesim_plugin PUBLIC NDEBUG) # a Release build, also in Debug
endif()
musclesim_set_warnings(musclesim_plugin)
# Simbody.h is ~10 s of parsing in every file that includes it (15 s under the sanitizers' flags,
# measured with -ftime-report), and 20 of these 24 files do: it is parsed once, into a precompiled
# header that the file formats and the sweep engine reuse (their flags are the same). Embedders
# who would rather not can configure with -DCMAKE_DISABLE_PRECOMPILE_HEADERS=ON.
target_precompile_headers(musclesim_plugin PRIVATE <Simbody.h>)

# The file formats, a separate target so embedders need not link them.
# tinyxml2 (found by the top-level CMakeLists) parses .osim files: small, maintained, and it keeps
# the line of every element, which the reader's error messages need.
add_library(musclesim_io
    src/io/AtomicFile.cpp
    src/io/InputFile.cpp
    src/io/CsvWriter.cpp
    src/io/TableRowBuffer.cpp
    src/io/Sto.cpp
    src/io/Plot.cpp
    src/io/Gnuplot.cpp
    src/io/AnimatedGif.cpp
    src/io/ArmScene.cpp
    src/io/OsimElement.cpp
    src/io/Motion.cpp
    src/io/OsimFunctions.cpp
    src/io/OsimControllers.cpp
    src/io/ControlsFile.cpp
    src/io/ControlSetFile.cpp
    src/io/ForwardSetup.cpp
    src/io/ForwardTool.cpp
    src/io/Storage.cpp
    src/io/OsimReader.cpp
    src/io/OsimUpgrade.cpp
    src/io/OsimDocument.cpp
    src/io/OsimDocumentPrinter.cpp
    src/io/OsimWriter.cpp
    src/io/OsimPropertyOrder.cpp
    src/io/OsimPropertyTable.cpp
    src/io/ModelListing.cpp
    src/io/OsimSettings.cpp
    src/io/ExcitationText.cpp
    src/io/KeyValues.cpp
    src/io/ReflexLawForms.cpp
    src/io/ReflexText.cpp
    src/io/ResultTable.cpp
)
add_library(musclesim::io ALIAS musclesim_io)
set_target_properties(musclesim_io PROPERTIES OUTPUT_NAME musclesim_io EXPORT_NAME io
                                              POSITION_INDEPENDENT_CODE ON)
target_link_libraries(musclesim_io PUBLIC musclesim_plugin PRIVATE tinyxml2::tinyxml2)
target_include_directories(musclesim_io PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
musclesim_set_warnings(musclesim_io)
# Only these seven of the file formats include Simbody; the others would spend ~2 s each loading the
# ~200 MB precompiled header for nothing, and stay unable to use Simbody without including it.
target_precompile_headers(musclesim_io REUSE_FROM musclesim_plugin)
get_target_property(io_sources_without_simbody musclesim_io SOURCES)
list(REMOVE_ITEM io_sources_without_simbody src/io/AnimatedGif.cpp src/io/ArmScene.cpp
     src/io/CsvWriter.cpp src/io/ResultTable.cpp src/io/Sto.cpp src/io/ForwardSetup.cpp
     src/io/ForwardTool.cpp)
set_source_files_properties(${io_sources_without_simbody} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)

# The sweep engine (plan, shards, thread pool, summary), above the file formats: the app's
# `sweep` and anything else that drives sweeps link it.
find_package(Threads REQUIRED)
add_library(musclesim_sweep
    src/sweep/SweepIdentity.cpp
    src/sweep/SweepMerge.cpp
    src/sweep/SweepPlan.cpp
    src/sweep/SweepRunner.cpp
    src/sweep/ShardLock.cpp
    src/sweep/SweepShard.cpp
    src/sweep/SweepSummary.cpp
)
add_library(musclesim::sweep ALIAS musclesim_sweep)
set_target_properties(musclesim_sweep PROPERTIES OUTPUT_NAME musclesim_sweep EXPORT_NAME sweep
                                                 POSITION_INDEPENDENT_CODE ON)
target_link_libraries(musclesim_sweep PUBLIC musclesim_io PRIVATE Threads::Threads)
musclesim_set_warnings(musclesim_sweep)
target_precompile_headers(musclesim_sweep REUSE_FROM musclesim_plugin)

# ---- install and package export ----
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS musclesim_base musclesim_physics musclesim_plugin musclesim_io musclesim_sweep EXPORT musclesimTargets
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
