#pragma once
/** @file
Figures as PNG files, drawn by gnuplot (Debian's gnuplot-nox, through its cairo PNG terminal):
a column of panels sharing the x axis, each with one or more labelled series.
*/

#include <stdexcept>
#include <string>
#include <vector>

namespace musclesim::io {

struct PlotSeries {
    std::string label;
    std::vector<double> x;
    std::vector<double> y;
    bool points = false; ///< marks at the data points (measurements), not a line
};

struct PlotPanel {
    std::string y_label;
    std::vector<PlotSeries> series;
};

struct Figure {
    std::string title;
    std::string x_label;
    std::vector<PlotPanel> panels; ///< stacked top to bottom
    int width_px = 900;
    int panel_height_px = 260;
};

class PlotError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Whether gnuplot can be run here.
bool isGnuplotAvailable();

/// Draws `figure` into `png_path`. Throws PlotError if gnuplot is missing or fails.
void renderPng(const Figure& figure, const std::string& png_path);

} // namespace musclesim::io
