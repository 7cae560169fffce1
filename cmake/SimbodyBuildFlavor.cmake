# Simbody's headers change the layout of its State internals with NDEBUG (StateImpl.h keeps extra
# debugging members when NDEBUG is not defined). Code that includes them must agree with how the
# library was compiled, or it reads the wrong fields and crashes. Debian's libsimbody-dev is built
# without NDEBUG, while a CMake Release build of musclesim defines it.
#
# This finds out which flavor the Simbody found here is, by checking whether a symbol that exists
# only in builds without NDEBUG links, and sets MUSCLESIM_SIMBODY_WITHOUT_NDEBUG accordingly. The
# plugin target then carries -UNDEBUG (a Simbody without NDEBUG) or -DNDEBUG (with it) to itself
# and to every consumer, whatever their build type.
include(CheckCXXSourceCompiles)
include(CMakePushCheckState)

function(musclesim_detect_simbody_flavor)
    # Checked at every configure: the Simbody found may have changed since the last one.
    unset(MUSCLESIM_SIMBODY_WITHOUT_NDEBUG CACHE)
    cmake_push_check_state(RESET)
    set(CMAKE_REQUIRED_QUIET ON)
    set(CMAKE_REQUIRED_LIBRARIES ${MUSCLESIM_SIMBODY_TARGETS})
    set(CMAKE_REQUIRED_FLAGS "-UNDEBUG")
    check_cxx_source_compiles([[
        #include <SimTKcommon.h>
        #include <SimTKcommon/internal/StateImpl.h>
        int main() {
            void (SimTK::CacheEntryInfo::*check)(const SimTK::StateImpl&) const =
                &SimTK::CacheEntryInfo::validatePrerequisiteVersions;
            return check == nullptr;
        }]] MUSCLESIM_SIMBODY_WITHOUT_NDEBUG)
    cmake_pop_check_state()
    if(MUSCLESIM_SIMBODY_WITHOUT_NDEBUG)
        message(STATUS "Simbody in ${Simbody_DIR} was built without NDEBUG: compiling with -UNDEBUG")
    else()
        message(STATUS "Simbody in ${Simbody_DIR} was built with NDEBUG")
    endif()
    set(MUSCLESIM_SIMBODY_WITHOUT_NDEBUG ${MUSCLESIM_SIMBODY_WITHOUT_NDEBUG} PARENT_SCOPE)
endfunction()
