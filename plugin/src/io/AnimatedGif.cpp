// Drawing an Animation as an animated GIF with gnuplot's gif terminal: one plot per frame, the
// axes fixed over the whole run so the arm moves, not the picture.

#include "musclesim/io/Animation.h"
#include "musclesim/io/Plot.h"

#include "Gnuplot.h"

#include "musclesim/base/NumberText.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace musclesim::io {

namespace {

std::string point(const ScenePoint& p) {
    return formatNumber(p.x_m, 8) + " " + formatNumber(p.y_m, 8);
}

/// Blue at activation 0 to red at 1, as gnuplot's integer 0xRRGGBB.
long activationColour(double activation) {
    const double a = std::clamp(activation, 0.0, 1.0);
    const long red = std::lround(30 + 210 * a);
    const long blue = std::lround(30 + 210 * (1 - a));
    return (red << 16) | (50L << 8) | blue;
}

/// The square range holding every point of every frame, with a margin.
struct Range {
    double x_min, x_max, y_min, y_max;
};

Range rangeOf(const Animation& animation) {
    Range r{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
            std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    auto extend = [&](const ScenePoint& p) {
        r.x_min = std::min(r.x_min, p.x_m);
        r.x_max = std::max(r.x_max, p.x_m);
        r.y_min = std::min(r.y_min, p.y_m);
        r.y_max = std::max(r.y_max, p.y_m);
    };
    for (const SceneFrame& f : animation.frames) {
        for (const SceneBody& b : f.bodies) {
            std::for_each(b.segment.begin(), b.segment.end(), extend);
        }
        for (const SceneMuscle& m : f.muscles) {
            std::for_each(m.path.begin(), m.path.end(), extend);
        }
        std::for_each(f.joints.begin(), f.joints.end(), extend);
    }
    const double cx = (r.x_min + r.x_max) / 2, cy = (r.y_min + r.y_max) / 2;
    const double half = std::max({r.x_max - r.x_min, r.y_max - r.y_min, 0.1}) * 0.6;
    return {cx - half, cx + half, cy - half, cy + half};
}

void appendFrame(const SceneFrame& frame, std::string& s) {
    // A caption line per label, top down (a gnuplot string in single quotes has no line break):
    // labels 11 onwards, the legend being label 2.
    std::istringstream lines(frame.caption);
    int k = 0;
    for (std::string line; std::getline(lines, line); ++k) {
        s += "set label " + std::to_string(11 + k) + " " + detail::gnuplotQuoted(line) +
             " at graph 0.03, " + std::to_string(0.95 - 0.055 * k) + " left front\n";
    }
    s += "plot '-' with lines linewidth 12 linecolor rgb '#a0a0a0'";
    if (!frame.muscles.empty()) {
        s += ", '-' using 1:2:3 with lines linewidth 4 linecolor rgb variable";
    }
    s += ", '-' with points pointtype 7 pointsize 2.5 linecolor rgb '#303030'\n";
    for (const SceneBody& b : frame.bodies) {
        for (const ScenePoint& p : b.segment) {
            s += point(p) + "\n";
        }
        s += "\n";
    }
    s += "e\n";
    if (!frame.muscles.empty()) {
        for (const SceneMuscle& m : frame.muscles) {
            const std::string colour = std::to_string(activationColour(m.activation));
            for (const ScenePoint& p : m.path) {
                s += point(p) + " " + colour + "\n";
            }
            s += "\n";
        }
        s += "e\n";
    }
    for (const ScenePoint& p : frame.joints) {
        s += point(p) + "\n";
    }
    s += "e\n";
}

/// The settings every picture shares: axes fixed over the whole run, equal scales, the colour
/// legend.
std::string sceneSettings(const Animation& animation) {
    const Range r = rangeOf(animation);
    std::string s = "set termoption noenhanced\nunset key\nset size ratio -1\n";
    s += "set label 2 'muscles coloured by activation: blue 0, red 1' at graph 0.03, 0.04 left "
         "front\n";
    s += "set xrange [" + formatNumber(r.x_min, 8) + ":" + formatNumber(r.x_max, 8) + "]\n";
    s += "set yrange [" + formatNumber(r.y_min, 8) + ":" + formatNumber(r.y_max, 8) + "]\n";
    s += "set xlabel 'x [m]'\nset ylabel 'y [m]'\nset grid\n";
    return s;
}

std::string gifScript(const Animation& animation, const std::string& gif_path) {
    // The gif terminal's delay is in hundredths of a second: real time.
    const long delay = std::max(1L, std::lround(animation.frame_interval_s * 100));
    std::string s = "set terminal gif animate delay " + std::to_string(delay) +
                    " size 480,520 font 'DejaVuSans,10'\n";
    s += "set output " + detail::gnuplotQuoted(gif_path) + "\n" + sceneSettings(animation);
    s += "set title " + detail::gnuplotQuoted(animation.title) + "\n";
    for (const SceneFrame& frame : animation.frames) {
        appendFrame(frame, s);
    }
    return s;
}

std::string stripScript(const Animation& animation, const std::vector<std::size_t>& frames,
                        const std::string& png_path) {
    std::string s = "set terminal pngcairo size " + std::to_string(360 * frames.size()) +
                    ",420 font 'Sans,9'\n";
    s += "set output " + detail::gnuplotQuoted(png_path) + "\n" + sceneSettings(animation);
    s += "set multiplot layout 1," + std::to_string(frames.size()) + " title " +
         detail::gnuplotQuoted(animation.title) + "\n";
    for (std::size_t k : frames) {
        appendFrame(animation.frames.at(k), s);
    }
    return s + "unset multiplot\n";
}

} // namespace

void renderAnimatedGif(const Animation& animation, const std::string& gif_path) {
    if (animation.frames.empty()) {
        throw std::invalid_argument("cannot write " + gif_path + ": the animation has no frames");
    }
    detail::runGnuplotInto(gif_path, "animation", [&](const std::string& partial) {
        return gifScript(animation, partial);
    });
}

void renderFrameStrip(const Animation& animation, const std::vector<std::size_t>& frames,
                      const std::string& png_path) {
    for (std::size_t k : frames) {
        if (k >= animation.frames.size()) {
            throw std::invalid_argument("cannot draw frame " + std::to_string(k) + " into " +
                                        png_path + ": the animation has " +
                                        std::to_string(animation.frames.size()) + " frames");
        }
    }
    detail::runGnuplotInto(png_path, "figure", [&](const std::string& partial) {
        return stripScript(animation, frames, partial);
    });
}

} // namespace musclesim::io
