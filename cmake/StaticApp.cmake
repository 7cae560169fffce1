# Links the musclesim app as one static position-independent executable when everything it needs
# exists as a static archive: Simbody's static libraries (cmake/setup.sh's Release build), a static
# tinyxml2 (setup.sh builds one from Debian's source package), and Debian's static LAPACK, BLAS
# and their Fortran run-time (liblapack-dev, libblas-dev, libgfortran-N-dev).
#
# Why: on a 2-core VM a dynamically linked process spends ~4 ms loading and relocating libstdc++,
# LAPACK, BLAS, gfortran and tinyxml2 before main(), an eighth of a whole study simulation
# (benchmarks/RESULTS.md). Why -static-pie rather than -static: a non-PIE static executable's
# first C++ throw sorts every unwind entry of the binary (~10 ms, measured on `musclesim --help`,
# which CLI11 answers by throwing); a static PIE keeps the binary-search unwind table.
#
# libgfortran calls the POSIX thread functions through weak references, which a static link does
# not resolve by itself: without the -u options below pthread_mutex_destroy stays null and the
# program crashes at exit (gfortran closes its I/O units). Simbody's CFSQP binding names dlopen,
# hence the linker's warning about dlopen in static programs; musclesim never calls it.
#
# When something is missing the app is linked dynamically and the reason is printed; nothing else
# changes. MUSCLESIM_STATIC_APP=OFF asks for the dynamic link.

option(MUSCLESIM_STATIC_APP
    "Link the musclesim app statically (-static-pie) when static dependencies are available" ON)

# Sets <result> to TRUE if the app can be linked statically; otherwise FALSE, with the reason in
# <result>_REASON. When TRUE, Simbody's static targets are pointed at the static LAPACK and BLAS
# (their exported link interface names the shared ones); every program of this build then links
# those statically, which is harmless for the dynamically linked tests and benchmarks.
function(musclesim_prepare_static_app result)
    set(${result} FALSE PARENT_SCOPE)
    if(NOT MUSCLESIM_STATIC_APP)
        set(${result}_REASON "MUSCLESIM_STATIC_APP is OFF" PARENT_SCOPE)
        return()
    endif()
    if(NOT TARGET SimTKcommon_static)
        set(${result}_REASON "Simbody has no static libraries (Debian's binary package)" PARENT_SCOPE)
        return()
    endif()
    get_target_property(tinyxml2_type tinyxml2::tinyxml2 TYPE)
    if(NOT tinyxml2_type STREQUAL "STATIC_LIBRARY")
        set(${result}_REASON "tinyxml2 is a shared library (${tinyxml2_DIR})" PARENT_SCOPE)
        return()
    endif()
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libgfortran.a
                    OUTPUT_VARIABLE gfortran_archive OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libquadmath.a
                    OUTPUT_VARIABLE quadmath_archive OUTPUT_STRIP_TRAILING_WHITESPACE)
    find_file(MUSCLESIM_LAPACK_ARCHIVE liblapack.a PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE})
    find_file(MUSCLESIM_BLAS_ARCHIVE libblas.a PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE})
    foreach(archive MUSCLESIM_LAPACK_ARCHIVE MUSCLESIM_BLAS_ARCHIVE gfortran_archive quadmath_archive)
        # -print-file-name echoes the bare name back when the file does not exist.
        if(NOT IS_ABSOLUTE "${${archive}}" OR NOT EXISTS "${${archive}}")
            set(${result}_REASON "no static archive for ${archive}" PARENT_SCOPE)
            return()
        endif()
    endforeach()
    set(static_math ${MUSCLESIM_LAPACK_ARCHIVE} ${MUSCLESIM_BLAS_ARCHIVE} ${gfortran_archive}
                    ${quadmath_archive})
    foreach(simbody_target SimTKcommon_static SimTKmath_static SimTKsimbody_static)
        foreach(property IMPORTED_LINK_INTERFACE_LIBRARIES_RELEASE INTERFACE_LINK_LIBRARIES)
            get_target_property(libraries ${simbody_target} ${property})
            if(libraries)
                # A shared object (the Python module) cannot take the non-PIC archives: a target
                # with the property MUSCLESIM_SHARED_MATH gets the shared libraries instead.
                set(shared_math ${libraries})
                list(FILTER shared_math INCLUDE REGEX "/lib(blas|lapack)\\.so$")
                list(FILTER libraries EXCLUDE REGEX "/lib(blas|lapack)\\.so$")
                foreach(library ${static_math})
                    list(APPEND libraries
                         "$<$<NOT:$<BOOL:$<TARGET_PROPERTY:MUSCLESIM_SHARED_MATH>>>:${library}>")
                endforeach()
                foreach(library ${shared_math})
                    list(APPEND libraries
                         "$<$<BOOL:$<TARGET_PROPERTY:MUSCLESIM_SHARED_MATH>>:${library}>")
                endforeach()
                set_target_properties(${simbody_target} PROPERTIES ${property} "${libraries}")
            endif()
        endforeach()
    endforeach()
    set(${result} TRUE PARENT_SCOPE)
endfunction()

# Link options of the static app: a static PIE, and libgfortran's weak thread references resolved.
set(MUSCLESIM_STATIC_APP_LINK_OPTIONS -static-pie)
foreach(symbol pthread_key_create pthread_key_delete pthread_getspecific pthread_setspecific
               pthread_once pthread_self pthread_create pthread_join pthread_mutex_init
               pthread_mutex_destroy pthread_mutex_lock pthread_mutex_trylock pthread_mutex_unlock
               pthread_cond_init pthread_cond_destroy pthread_cond_wait pthread_cond_broadcast)
    list(APPEND MUSCLESIM_STATIC_APP_LINK_OPTIONS "LINKER:-u,${symbol}")
endforeach()
