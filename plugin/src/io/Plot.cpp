#include "musclesim/io/Plot.h"

#include "Gnuplot.h"

#include "musclesim/base/NumberText.h"

#include <cstdio>

namespace musclesim::io {

namespace {

std::string script(const Figure& figure, const std::string& png_path) {
    std::string s;
    char line[256];
    const int height = figure.panel_height_px * static_cast<int>(figure.panels.size()) + 60;
    std::snprintf(line, sizeof line, "set terminal pngcairo size %d,%d font 'Sans,10'\n",
                  figure.width_px, height);
    s += line;
    s += "set output " + detail::gnuplotQuoted(png_path) + "\n";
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
         detail::gnuplotQuoted(figure.title) + "\n";
    block = 0;
    for (std::size_t p = 0; p < figure.panels.size(); ++p) {
        const PlotPanel& panel = figure.panels[p];
        s += "set ylabel " + detail::gnuplotQuoted(panel.y_label) + "\n";
        s += p + 1 == figure.panels.size()
                 ? "set xlabel " + detail::gnuplotQuoted(figure.x_label) + "\n"
                 : std::string("unset xlabel\n");
        s += "plot ";
        for (std::size_t k = 0; k < panel.series.size(); ++k) {
            s += (k ? ", " : "") + std::string("$data") + std::to_string(block++) + " using 1:2 " +
                 (panel.series[k].points ? "with points pointtype 7 pointsize 1.5"
                                         : "with lines linewidth 2") +
                 " title " + detail::gnuplotQuoted(panel.series[k].label);
        }
        s += "\n";
    }
    s += "unset multiplot\n";
    return s;
}

} // namespace

void renderPng(const Figure& figure, const std::string& png_path) {
    detail::runGnuplotInto(png_path, "figure",
                           [&](const std::string& partial) { return script(figure, partial); });
}

} // namespace musclesim::io
