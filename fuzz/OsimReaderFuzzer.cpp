// libFuzzer target for the .osim reader: any bytes must either read into a valid ModelSpec or be
// refused with an OsimError; anything else (a crash, another exception, a sanitizer report, a
// hang) is a bug. Built with -DMUSCLESIM_BUILD_FUZZERS=ON and clang; seeded with models/*.osim.
//
//   build-fuzz/bin/musclesim_osim_fuzzer -max_total_time=60 corpus/ models/ data/osim/

#include "musclesim/io/OsimReader.h"
#include "musclesim/support/Log.h"

#include <cstddef>
#include <cstdint>
#include <string>

// Warnings about inputs (a reversed step, a resolved configuration) are part of reading them, but
// printing one per execution would slow the fuzzer and flood its log: they go nowhere.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
    musclesim::setLogSink([](musclesim::LogLevel, const std::string&) {});
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const musclesim::ModelSpec model = musclesim::io::parseOsimText(text, "fuzz.osim");
        (void)model;
    } catch (const musclesim::io::OsimError&) {
        // refused with a message: the documented outcome for bad input
    }
    return 0;
}
