// A top-view plot of an evaluation (axes: eval/plot_view.hpp), as one self-contained SVG file.
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "eval/plot_view.hpp"
#include "io/partial_output.hpp"
#include "uno/tools/eval.hpp"

namespace uno {
namespace {

constexpr double kCanvasWidthPx = 800;
constexpr double kCanvasHeightPx = 860;
constexpr double kMarginPx = 60;
constexpr double kPlotSizePx = kCanvasWidthPx - 2 * kMarginPx;  // square: equal aspect
constexpr double kPlotTopPx = 70;
constexpr double kLegendTopPx = kPlotTopPx + kPlotSizePx + 35;
// The scale bar is the largest 1/2/5 x 10^k metres not above this share of the plot.
constexpr double kScaleBarMaxShare = 0.25;
constexpr const char* kGtColour = "#222222";
constexpr const char* kEstColour = "#d62728";
// The span of a plot whose points all coincide: they show as one, centred.
constexpr double kSinglePointSpanM = 1.0;

struct PlotFrame {
  PlotView view;  // world axes drawn horizontally / vertically (up)
  double min_h = 0, min_v = 0;
  double px_per_m = 1;
  double offset_h_px = 0, offset_v_px = 0;  // centres the data in the square

  double h(const Vec3& p) const { return view.sign_h * p[view.axis_h]; }
  double v(const Vec3& p) const { return p[view.axis_v]; }
  double x_px(const Vec3& p) const { return kMarginPx + offset_h_px + (h(p) - min_h) * px_per_m; }
  // SVG y grows downwards; the plot's vertical axis grows upwards.
  double y_px(const Vec3& p) const { return kPlotTopPx + kPlotSizePx - offset_v_px - (v(p) - min_v) * px_per_m; }
};

std::string xml_escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string printf_string(const char* format, auto... args) {
  std::array<char, 512> buf;
  const int n = std::snprintf(buf.data(), buf.size(), format, args...);
  return n < 0 ? std::string() : std::string(buf.data(), std::min<std::size_t>(static_cast<std::size_t>(n), buf.size() - 1));
}

Result<PlotFrame> fit_frame(const PlotView& view, const std::vector<Vec3>& gt, const std::vector<Vec3>& est) {
  PlotFrame frame;
  frame.view = view;
  double lo_h = frame.h(gt.front()), hi_h = lo_h, lo_v = frame.v(gt.front()), hi_v = lo_v;
  for (const auto* points : {&gt, &est}) {
    for (const Vec3& p : *points) {
      lo_h = std::min(lo_h, frame.h(p));
      hi_h = std::max(hi_h, frame.h(p));
      lo_v = std::min(lo_v, frame.v(p));
      hi_v = std::max(hi_v, frame.v(p));
    }
  }
  double span_m = std::max(hi_h - lo_h, hi_v - lo_v);
  if (!std::isfinite(span_m)) return input_error("plot: the trajectory does not fit a plot");
  if (!(span_m > 0.0)) span_m = kSinglePointSpanM;
  frame.min_h = lo_h;
  frame.min_v = lo_v;
  frame.px_per_m = kPlotSizePx / span_m;
  frame.offset_h_px = 0.5 * (kPlotSizePx - (hi_h - lo_h) * frame.px_per_m);
  frame.offset_v_px = 0.5 * (kPlotSizePx - (hi_v - lo_v) * frame.px_per_m);
  return frame;
}

double scale_bar_length_m(double plot_span_m) {
  const double limit = kScaleBarMaxShare * plot_span_m;
  const double decade = std::pow(10.0, std::floor(std::log10(limit)));
  for (const double step : {5.0, 2.0, 1.0}) {
    if (step * decade <= limit) return step * decade;
  }
  return decade;
}

std::string polyline(const PlotFrame& frame, const std::vector<Vec3>& points, const char* colour) {
  std::string svg = printf_string("<polyline fill=\"none\" stroke=\"%s\" stroke-width=\"2\" points=\"", colour);
  for (const Vec3& p : points) svg += printf_string("%.2f,%.2f ", frame.x_px(p), frame.y_px(p));
  svg += "\"/>\n";
  return svg;
}

std::string endpoint_markers(const PlotFrame& frame, const std::vector<Vec3>& points, const char* colour) {
  const Vec3& a = points.front();
  const Vec3& b = points.back();
  return printf_string("<circle cx=\"%.2f\" cy=\"%.2f\" r=\"6\" fill=\"%s\"/>\n", frame.x_px(a), frame.y_px(a), colour) +
         printf_string("<rect x=\"%.2f\" y=\"%.2f\" width=\"10\" height=\"10\" fill=\"%s\"/>\n", frame.x_px(b) - 5,
                       frame.y_px(b) - 5, colour);
}

std::string legend(double ate_rmse_m, double scale, const std::string& unaligned_note) {
  const double y = kLegendTopPx;
  std::string svg;
  svg += printf_string("<line x1=\"%.0f\" y1=\"%.0f\" x2=\"%.0f\" y2=\"%.0f\" stroke=\"%s\" stroke-width=\"3\"/>\n",
                       kMarginPx, y, kMarginPx + 30, y, kGtColour);
  svg += printf_string("<text x=\"%.0f\" y=\"%.0f\">ground truth (circle: start, square: end)</text>\n",
                       kMarginPx + 40, y + 5);
  svg += printf_string("<line x1=\"%.0f\" y1=\"%.0f\" x2=\"%.0f\" y2=\"%.0f\" stroke=\"%s\" stroke-width=\"3\"/>\n",
                       kMarginPx, y + 25, kMarginPx + 30, y + 25, kEstColour);
  if (unaligned_note.empty()) {
    svg += printf_string("<text x=\"%.0f\" y=\"%.0f\">aligned estimate (scale %.4f): ATE %.4f m rmse</text>\n",
                         kMarginPx + 40, y + 30, scale, ate_rmse_m);
  } else {
    svg += printf_string("<text x=\"%.0f\" y=\"%.0f\">estimate, not aligned: ", kMarginPx + 40, y + 30) +
           xml_escaped(unaligned_note) + "</text>\n";
  }
  return svg;
}

std::string scale_bar(const PlotFrame& frame) {
  const double length_m = scale_bar_length_m(kPlotSizePx / frame.px_per_m);
  const double x1 = kCanvasWidthPx - kMarginPx;
  const double x0 = x1 - length_m * frame.px_per_m;
  const double y = kLegendTopPx + 10;
  return printf_string("<line x1=\"%.2f\" y1=\"%.0f\" x2=\"%.2f\" y2=\"%.0f\" stroke=\"black\" stroke-width=\"3\"/>\n",
                       x0, y, x1, y) +
         printf_string("<text x=\"%.2f\" y=\"%.0f\" text-anchor=\"middle\">%g m</text>\n", 0.5 * (x0 + x1), y + 22,
                       length_m);
}

constexpr std::array<const char*, 3> kAxisNames = {"x", "y", "z"};

const char* axis_name(int axis) { return kAxisNames[static_cast<std::size_t>(axis)]; }

// Each axis named (a mirrored one as -x, ...), and which view this is.
std::string axis_labels(const PlotFrame& frame) {
  const PlotView& view = frame.view;
  const std::string h = std::string(view.sign_h < 0 ? "-" : "") + axis_name(view.axis_h);
  const std::string note = view.up_axis < 0
                               ? std::string("view: the two axes of largest spread (no common camera down direction)")
                               : std::string("top view, up: ") + (view.up_sign < 0 ? "-" : "+") +
                                     axis_name(view.up_axis) + " (the cameras' down direction)";
  return printf_string("<text x=\"%.0f\" y=\"%.0f\" text-anchor=\"middle\">%s [m] &#8594;</text>\n",
                       kMarginPx + 0.5 * kPlotSizePx, kPlotTopPx + kPlotSizePx + 15, h.c_str()) +
         printf_string(
             "<text x=\"%.0f\" y=\"%.0f\" text-anchor=\"middle\" transform=\"rotate(-90 %.0f %.0f)\">"
             "%s [m] &#8594;</text>\n",
             kMarginPx - 15, kPlotTopPx + 0.5 * kPlotSizePx, kMarginPx - 15, kPlotTopPx + 0.5 * kPlotSizePx,
             axis_name(view.axis_v)) +
         printf_string("<text x=\"%.0f\" y=\"%.0f\" text-anchor=\"middle\" font-size=\"12\">%s</text>\n",
                       0.5 * kCanvasWidthPx, kPlotTopPx - 8, note.c_str());
}

}  // namespace

Status write_trajectory_svg(const std::string& path, const PosePairs& pairs, const Sim3& alignment,
                            const std::string& title, const std::string& unaligned_note) {
  if (pairs.size() == 0 || pairs.est.size() != pairs.gt.size()) return input_error("plot: no matched poses to draw");
  std::vector<Vec3> gt, est;
  double sum_sq = 0.0;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    gt.push_back(pairs.gt[i].translation());
    est.push_back(alignment.apply(pairs.est[i].translation()));
    if (!gt.back().allFinite() || !est.back().allFinite()) return input_error("plot: non-finite position");
    sum_sq += (gt.back() - est.back()).squaredNorm();
  }
  Result<PlotFrame> frame = fit_frame(choose_plot_view(pairs.gt), gt, est);
  if (!frame.ok()) return frame.error();
  const double ate_rmse_m = std::sqrt(sum_sq / static_cast<double>(pairs.size()));

  std::string svg = printf_string(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\" "
      "font-family=\"sans-serif\" font-size=\"14\">\n",
      kCanvasWidthPx, kCanvasHeightPx, kCanvasWidthPx, kCanvasHeightPx);
  svg += "<title>" + xml_escaped(title) + "</title>\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg += printf_string("<rect x=\"%.0f\" y=\"%.0f\" width=\"%.0f\" height=\"%.0f\" fill=\"none\" stroke=\"#cccccc\"/>\n",
                       kMarginPx, kPlotTopPx, kPlotSizePx, kPlotSizePx);
  svg += printf_string("<text x=\"%.0f\" y=\"40\" text-anchor=\"middle\" font-size=\"18\">", 0.5 * kCanvasWidthPx) +
         xml_escaped(title) + "</text>\n";
  svg += polyline(*frame, gt, kGtColour);
  svg += polyline(*frame, est, kEstColour);
  svg += endpoint_markers(*frame, gt, kGtColour);
  svg += endpoint_markers(*frame, est, kEstColour);
  svg += axis_labels(*frame);
  svg += legend(ate_rmse_m, alignment.scale, unaligned_note);
  svg += scale_bar(*frame);
  svg += "</svg>\n";
  return io::write_whole_file(path, svg, "plot");
}

}  // namespace uno
