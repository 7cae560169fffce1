#include "musclesim/io/Plot.h"

#include <cstdio>
#include <cstdlib>
#include <memory>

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
    // Fixed margins keep the panels' x axes aligned; keys sit inside, boxed.
    s += "set grid\nset key inside right bottom opaque box\nset lmargin 12\nset rmargin 4\nset "
         "tmargin 2\n";
    // Every series as an inline data block, so no temporary files are needed.
    int block = 0;
    for (const PlotPanel& panel : figure.panels) {
        for (const PlotSeries& series : panel.series) {
            s += "$data" + std::to_string(block++) + " << EOD\n";
            for (std::size_t i = 0; i < series.x.size() && i < series.y.size(); ++i) {
                std::snprintf(line, sizeof line, "%.10g %.10g\n", series.x[i], series.y[i]);
                s += line;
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

void renderPng(const Figure& figure, const std::string& png_path) {
    if (!isGnuplotAvailable()) {
        throw PlotError("cannot draw " + png_path +
                        ": gnuplot is not installed (Debian: apt-get install gnuplot-nox; "
                        "cmake/setup.sh installs it)");
    }
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> pipe(popen("gnuplot", "w"), &pclose);
    if (!pipe) {
        throw PlotError("cannot start gnuplot to draw " + png_path);
    }
    const std::string text = script(figure, png_path);
    std::fwrite(text.data(), 1, text.size(), pipe.get());
    const int status = pclose(pipe.release());
    if (status != 0) {
        throw PlotError("gnuplot failed (status " + std::to_string(status) + ") drawing " +
                        png_path);
    }
}

} // namespace musclesim::io
