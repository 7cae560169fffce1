# The musclesim command-line app. CLI11 (Debian libcli11-dev, header-only) parses the arguments.
find_package(CLI11 CONFIG REQUIRED)

add_executable(musclesim
    musclesim/main.cpp
    musclesim/DemoCommand.cpp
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
    MUSCLESIM_SOURCE_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
    MUSCLESIM_VERSION="${PROJECT_VERSION}")
find_package(Threads REQUIRED)
target_link_libraries(musclesim PRIVATE musclesim::sweep CLI11::CLI11 Threads::Threads)
musclesim_set_warnings(musclesim)
# An executable's code is position-independent in another way than the library's (-fPIE, not
# -fPIC), so it cannot load the library's precompiled Simbody.h; 10 of these 14 files include it.
target_precompile_headers(musclesim PRIVATE <Simbody.h>)
target_compile_options(musclesim PRIVATE ${MUSCLESIM_TEST_AND_APP_COMPILE_OPTIONS})
if(MUSCLESIM_APP_IS_STATIC) # cmake/StaticApp.cmake says why and when
    target_link_options(musclesim PRIVATE ${MUSCLESIM_STATIC_APP_LINK_OPTIONS})
endif()

include(GNUInstallDirs)
install(TARGETS musclesim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/models/readme_arm.osim ${PROJECT_SOURCE_DIR}/models/study_arm.osim
        ${PROJECT_SOURCE_DIR}/models/flexor_extensor_arm.osim ${PROJECT_SOURCE_DIR}/models/spastic_arm.osim
        DESTINATION ${CMAKE_INSTALL_DATADIR}/musclesim/models)

# The embedding example (docs/EMBEDDING.md): the library used from a plain Simbody program.
add_executable(musclesim_embed_example examples/EmbedMuscle.cpp)
target_link_libraries(musclesim_embed_example PRIVATE musclesim::plugin)
musclesim_set_warnings(musclesim_embed_example)
