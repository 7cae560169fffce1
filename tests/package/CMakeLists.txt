# Proves the CMake package: a tiny consumer project is configured, built and run against musclesim
# both ways an embedder would use it, find_package(musclesim) on an installed tree and
# add_subdirectory of the source tree.
foreach(mode find_package add_subdirectory)
    add_test(NAME package.${mode}
        COMMAND ${CMAKE_COMMAND}
            -DMODE=${mode}
            -DMUSCLESIM_SOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DMUSCLESIM_BUILD_DIR=${PROJECT_BINARY_DIR}
            -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
            -DEXAMPLE_SOURCE=${PROJECT_SOURCE_DIR}/apps/examples/EmbedMuscle.cpp
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${mode}
            -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
            -DSIMBODY_DIR=${Simbody_DIR}
            "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
            "-DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/BuildConsumer.cmake)
    # Configuring and compiling a project takes a while; nothing else waits on it.
    set_tests_properties(package.${mode} PROPERTIES TIMEOUT 600 LABELS package)
endforeach()
