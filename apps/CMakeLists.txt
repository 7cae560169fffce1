# The musclesim command-line app. CLI11 (Debian libcli11-dev, header-only) parses the arguments.
find_package(CLI11 CONFIG REQUIRED)

add_executable(musclesim
    musclesim/main.cpp
    musclesim/DemoCommand.cpp)
target_link_libraries(musclesim PRIVATE musclesim::plugin CLI11::CLI11)
musclesim_set_warnings(musclesim)

include(GNUInstallDirs)
install(TARGETS musclesim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
