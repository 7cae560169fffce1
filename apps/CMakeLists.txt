# The musclesim command-line app. CLI11 (Debian libcli11-dev, header-only) parses the arguments.
find_package(CLI11 CONFIG REQUIRED)
include(GNUInstallDirs)

add_executable(musclesim
    musclesim/main.cpp
    musclesim/CommandLineOptions.cpp
    musclesim/DemoCommand.cpp
    musclesim/ForwardCommand.cpp
    musclesim/ModelCommand.cpp
    musclesim/ModelOptions.cpp
    musclesim/Outputs.cpp
    musclesim/PendulumCommand.cpp
    musclesim/Provenance.cpp
    musclesim/RunCommand.cpp
    musclesim/StretchCommand.cpp
    musclesim/StretchReport.cpp
    musclesim/StudyCommand.cpp
    musclesim/StudySpasticity.cpp
    musclesim/SweepCommand.cpp
    musclesim/SweepMergeCommand.cpp)
target_compile_definitions(musclesim PRIVATE
    MUSCLESIM_VERSION="${PROJECT_VERSION}"
    MUSCLESIM_MODELS_BESIDE_PROGRAM="${CMAKE_INSTALL_DATADIR}/musclesim/models")
find_package(Threads REQUIRED)
target_link_libraries(musclesim PRIVATE musclesim::sweep CLI11::CLI11 Threads::Threads)
musclesim_set_warnings(musclesim)
# An executable's code is position-independent in another way than the library's (-fPIE, not
# -fPIC), so it cannot load the library's precompiled Simbody.h; most of these files include it.
# CLI11 is precompiled too: each command's file adds its own options, and parsing CLI11's
# headers once instead of in each of them keeps the app's build time what one file's was.
target_precompile_headers(musclesim PRIVATE <Simbody.h> <CLI/CLI.hpp>)
target_compile_options(musclesim PRIVATE ${MUSCLESIM_TEST_AND_APP_COMPILE_OPTIONS})
if(MUSCLESIM_APP_IS_STATIC) # cmake/StaticApp.cmake says why and when
    target_link_options(musclesim PRIVATE ${MUSCLESIM_STATIC_APP_LINK_OPTIONS})
endif()

set(musclesim_shipped_models
    ${PROJECT_SOURCE_DIR}/models/readme_arm.osim ${PROJECT_SOURCE_DIR}/models/study_arm.osim
    ${PROJECT_SOURCE_DIR}/models/flexor_extensor_arm.osim
    ${PROJECT_SOURCE_DIR}/models/spastic_arm.osim)
install(TARGETS musclesim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${musclesim_shipped_models} DESTINATION ${CMAKE_INSTALL_DATADIR}/musclesim/models)
# The same layout beside the built program (bin/../share/musclesim/models), so `musclesim study`
# finds its model relative to itself in the build tree as when installed, wherever either is.
add_custom_command(TARGET musclesim POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E make_directory
            $<TARGET_FILE_DIR:musclesim>/../${CMAKE_INSTALL_DATADIR}/musclesim/models
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${musclesim_shipped_models}
            $<TARGET_FILE_DIR:musclesim>/../${CMAKE_INSTALL_DATADIR}/musclesim/models
    VERBATIM)

# The embedding example (docs/EMBEDDING.md): the library used from a plain Simbody program.
add_executable(musclesim_embed_example examples/EmbedMuscle.cpp)
target_link_libraries(musclesim_embed_example PRIVATE musclesim::plugin)
musclesim_set_warnings(musclesim_embed_example)
