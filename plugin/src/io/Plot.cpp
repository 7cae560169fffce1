#include "musclesim/io/Plot.h"

#include "musclesim/physics/NumberText.h"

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

namespace {

/// A gnuplot single-quoted string ('' stands for one quote).
std::string quoted(const std::string& text) {
    std::string out = "'";
    for (char c : text) {
        out += c == '\'' ? std::string("''") : std::string(1, c);
    }
    return out + "'";
}

std::string script(const Figure& figure, const std::string& png_path) {
    std::string s;
    char line[256];
    const int height = figure.panel_height_px * static_cast<int>(figure.panels.size()) + 60;
    std::snprintf(line, sizeof line, "set terminal pngcairo size %d,%d font 'Sans,10'\n",
                  figure.width_px, height);
    s += line;
    s += "set output " + quoted(png_path) + "\n";
    // Titles are names and paths ("study_arm"), not gnuplot's enhanced text ("_" = subscript).
    s += "set termoption noenhanced\n";
    // Fixed margins keep the panels' x axes aligned; keys sit inside, boxed.
    s += "set grid\nset key inside right bottom opaque box\nset lmargin 12\nset rmargin 4\nset "
         "tmargin 2\n";
    // Every series as an inline data block, so no temporary files are needed.
    int block = 0;
    for (const PlotPanel& panel : figure.panels) {
        for (const PlotSeries& series : panel.series) {
            s += "$data" + std::to_string(block++) + " << EOD\n";
            for (std::size_t i = 0; i < series.x.size() && i < series.y.size(); ++i) {
                // gnuplot reads a '.' decimal point whatever the process's locale.
                s += formatNumber(series.x[i], 10) + " " + formatNumber(series.y[i], 10) + "\n";
            }
            s += "EOD\n";
        }
    }
    s += "set multiplot layout " + std::to_string(figure.panels.size()) + ",1 title " +
         quoted(figure.title) + "\n";
    block = 0;
    for (std::size_t p = 0; p < figure.panels.size(); ++p) {
        const PlotPanel& panel = figure.panels[p];
        s += "set ylabel " + quoted(panel.y_label) + "\n";
        s += p + 1 == figure.panels.size() ? "set xlabel " + quoted(figure.x_label) + "\n"
                                           : std::string("unset xlabel\n");
        s += "plot ";
        for (std::size_t k = 0; k < panel.series.size(); ++k) {
            s += (k ? ", " : "") + std::string("$data") + std::to_string(block++) +
                 " using 1:2 with lines linewidth 2 title " + quoted(panel.series[k].label);
        }
        s += "\n";
    }
    s += "unset multiplot\n";
    return s;
}

} // namespace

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

void renderPng(const Figure& figure, const std::string& png_path) {
    if (!isGnuplotAvailable()) {
        throw PlotError("cannot draw " + png_path +
                        ": gnuplot is not installed (Debian: apt-get install gnuplot-nox; "
                        "cmake/setup.sh installs it)");
    }
    // gnuplot draws into a temporary file beside the target, renamed when it succeeded, so a
    // reader never sees half a PNG (the same rule as io/AtomicFile.h).
    const std::string partial = png_path + ".partial-" + std::to_string(getpid());
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> pipe(popen("gnuplot", "w"), &pclose);
    if (!pipe) {
        throw PlotError("cannot start gnuplot to draw " + png_path);
    }
    const bool written = writeWithoutSigpipe(pipe.get(), script(figure, partial));
    const int status = pclose(pipe.release());
    if (!written || status != 0) {
        std::remove(partial.c_str());
        throw PlotError("gnuplot failed drawing " + png_path + " (" +
                        (written ? "" : "it stopped reading its script; ") + "exit status " +
                        std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : status) + ")");
    }
    if (std::rename(partial.c_str(), png_path.c_str()) != 0) {
        std::remove(partial.c_str());
        throw PlotError("cannot move the finished figure into place at " + png_path);
    }
}

} // namespace musclesim::io
