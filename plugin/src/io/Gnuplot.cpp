// Running gnuplot on a script that draws one file: the file appears complete or not at all.

#include "Gnuplot.h"

#include "musclesim/io/AtomicFile.h"
#include "musclesim/io/Plot.h"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <pthread.h>
#include <sys/wait.h>
#include <unistd.h>

namespace musclesim::io {

bool isGnuplotAvailable() {
    return std::system("gnuplot --version > /dev/null 2>&1") == 0;
}

namespace {
/// Writes `text` to `pipe` with SIGPIPE blocked in this thread, so a gnuplot that exits before
/// reading everything makes the write fail with EPIPE instead of killing the whole program
/// (status 141, no message). A SIGPIPE raised meanwhile is consumed before the mask is restored.
/// Returns false if not everything was written.
bool writeWithoutSigpipe(std::FILE* pipe, const std::string& text) {
    sigset_t sigpipe, previous;
    sigemptyset(&sigpipe);
    sigaddset(&sigpipe, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &sigpipe, &previous);
    const bool written =
        std::fwrite(text.data(), 1, text.size(), pipe) == text.size() && std::fflush(pipe) == 0;
    if (!written && errno == EPIPE) {
        const timespec no_wait{0, 0};
        while (sigtimedwait(&sigpipe, nullptr, &no_wait) == SIGPIPE) {
        }
    }
    pthread_sigmask(SIG_SETMASK, &previous, nullptr);
    return written;
}
} // namespace

namespace {

/// Whether `path` holds a whole PNG (ending with its IEND chunk) or, `gif_expected`, a whole GIF
/// (ending with its trailer byte): gnuplot reports no error when the disk fills up mid-image, and a
/// file it could not open is never written at all.
bool isCompleteImage(const std::string& path, bool gif_expected) {
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"),
                                                         &std::fclose);
    if (!file || std::fseek(file.get(), -12, SEEK_END) != 0) {
        return false; // missing, or shorter than any image
    }
    unsigned char tail[12] = {};
    if (std::fread(tail, 1, sizeof tail, file.get()) != sizeof tail) {
        return false;
    }
    const bool png = tail[4] == 'I' && tail[5] == 'E' && tail[6] == 'N' && tail[7] == 'D';
    const bool gif = tail[11] == 0x3B;
    return gif_expected ? gif : png;
}

} // namespace

namespace detail {

std::string gnuplotQuoted(const std::string& text) {
    std::string out = "'";
    for (char c : text) {
        out += c == '\'' ? std::string("''") : std::string(1, c);
    }
    return out + "'";
}

void runGnuplotInto(const std::string& path, const char* what,
                    const std::function<std::string(const std::string&)>& script) {
    if (!isGnuplotAvailable()) {
        throw PlotError("cannot draw " + path +
                        ": gnuplot is not installed (Debian: apt-get install gnuplot-nox; "
                        "cmake/setup.sh installs it)");
    }
    // gnuplot draws into a temporary file beside the target, renamed when it succeeded, so a
    // reader never sees half a file (the same rule as io/AtomicFile.h).
    removeStalePartials(path);
    const std::string partial = partialPathFor(path);
    // Its standard output goes nowhere: where it cannot open the output file, gnuplot writes
    // the image there instead (it would land in musclesim's own output).
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> pipe(popen("gnuplot > /dev/null", "w"),
                                                         &pclose);
    if (!pipe) {
        throw PlotError("cannot start gnuplot to draw " + path);
    }
    const bool written = writeWithoutSigpipe(pipe.get(), script(partial));
    const int status = pclose(pipe.release());
    const bool gif = path.size() >= 4 && path.compare(path.size() - 4, 4, ".gif") == 0;
    if (written && status == 0 && !isCompleteImage(partial, gif)) {
        std::remove(partial.c_str());
        throw PlotError("cannot write " + path + ": gnuplot could not write the " + what +
                        " whole (the folder is not writable, or the disk is full)");
    }
    if (!written || status != 0) {
        std::remove(partial.c_str());
        throw PlotError("gnuplot failed drawing " + path + " (" +
                        (written ? "" : "it stopped reading its script; ") + "exit status " +
                        std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : status) + ")");
    }
    try {
        requireReplaceableFile(path, "cannot write");
    } catch (const std::invalid_argument& e) {
        std::remove(partial.c_str());
        throw PlotError(e.what());
    }
    if (std::rename(partial.c_str(), path.c_str()) != 0) {
        std::remove(partial.c_str());
        throw PlotError(std::string("cannot move the finished ") + what + " into place at " + path);
    }
}

} // namespace detail

} // namespace musclesim::io
