#include "train/loss_log.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace uno::train {
namespace {

constexpr double kWidth = 800, kHeight = 420;
constexpr double kLeft = 70, kRight = 150, kTop = 30, kBottom = 50;
constexpr int kTicks = 5;

Status write_whole(const std::string& path, const std::string& text) {
  const std::string temp = path + ".tmp";
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.flush()) return runtime_error("cannot write '" + temp + "'");
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) return runtime_error("cannot rename '" + temp + "' to '" + path + "': " + ec.message());
  return ok_status();
}

std::string number(double v, const char* format = "%.6g") {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), format, v);
  return buffer;
}

struct Series {
  const char* name;
  const char* colour;
  double (*value)(const HistoryRow&);
};

constexpr std::array<Series, 3> kSeries = {{
    {"total", "#1f77b4", [](const HistoryRow& r) { return r.losses.total; }},
    {"photometric", "#ff7f0e", [](const HistoryRow& r) { return r.losses.photometric; }},
    {"geometric", "#2ca02c", [](const HistoryRow& r) { return r.losses.geometric; }},
}};

void axes(std::ostringstream& svg, double x_max, double y_max) {
  const double plot_w = kWidth - kLeft - kRight, plot_h = kHeight - kTop - kBottom;
  svg << "<rect x='" << kLeft << "' y='" << kTop << "' width='" << plot_w << "' height='" << plot_h
      << "' fill='none' stroke='#444'/>\n";
  for (int i = 0; i <= kTicks; ++i) {
    const double f = static_cast<double>(i) / kTicks;
    const double x = kLeft + f * plot_w, y = kTop + plot_h - f * plot_h;
    svg << "<text x='" << x << "' y='" << kTop + plot_h + 18 << "' text-anchor='middle'>" << number(f * x_max, "%.0f")
        << "</text>\n<text x='" << kLeft - 6 << "' y='" << y + 4 << "' text-anchor='end'>" << number(f * y_max, "%.3g")
        << "</text>\n<line x1='" << kLeft << "' x2='" << kLeft + plot_w << "' y1='" << y << "' y2='" << y
        << "' stroke='#ddd'/>\n";
  }
  svg << "<text x='" << kLeft + plot_w / 2 << "' y='" << kHeight - 10 << "' text-anchor='middle'>step</text>\n";
}

}  // namespace

Status write_loss_csv(const std::string& path, std::span<const HistoryRow> rows) {
  std::ostringstream csv;
  csv << "step,total,photometric,geometric,smoothness,auto_masked\n";
  for (const HistoryRow& r : rows) {
    csv << r.step << ',' << number(r.losses.total, "%.8g") << ',' << number(r.losses.photometric, "%.8g") << ','
        << number(r.losses.geometric, "%.8g") << ',' << number(r.losses.smoothness, "%.8g") << ','
        << number(r.losses.auto_masked, "%.6g") << '\n';
  }
  return write_whole(path, csv.str());
}

Status write_loss_svg(const std::string& path, std::span<const HistoryRow> rows) {
  double x_max = 1, y_max = 1e-9;
  for (const HistoryRow& r : rows) {
    x_max = std::max(x_max, static_cast<double>(r.step));
    for (const Series& s : kSeries) y_max = std::max(y_max, s.value(r));
  }
  std::ostringstream svg;
  svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << kWidth << "' height='" << kHeight
      << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n";
  axes(svg, x_max, y_max);
  const double plot_w = kWidth - kLeft - kRight, plot_h = kHeight - kTop - kBottom;
  for (std::size_t k = 0; k < kSeries.size(); ++k) {
    const Series& s = kSeries[k];
    svg << "<polyline fill='none' stroke='" << s.colour << "' stroke-width='1.5' points='";
    for (const HistoryRow& r : rows) {
      svg << number(kLeft + plot_w * static_cast<double>(r.step) / x_max, "%.1f") << ','
          << number(kTop + plot_h - plot_h * s.value(r) / y_max, "%.1f") << ' ';
    }
    const double ly = kTop + 20 + 20 * static_cast<double>(k);
    svg << "'/>\n<line x1='" << kWidth - kRight + 10 << "' x2='" << kWidth - kRight + 30 << "' y1='" << ly << "' y2='"
        << ly << "' stroke='" << s.colour << "' stroke-width='2'/>\n<text x='" << kWidth - kRight + 36 << "' y='"
        << ly + 4 << "'>" << s.name << "</text>\n";
  }
  svg << "</svg>\n";
  return write_whole(path, svg.str());
}

Status append_timing(const std::string& path, std::int64_t step, double seconds_per_step) {
  std::FILE* f = std::fopen(path.c_str(), "a");
  if (f == nullptr) return runtime_error("cannot append to '" + path + "'");
  std::fprintf(f, "%lld,%.4g\n", static_cast<long long>(step), seconds_per_step);
  std::fclose(f);
  return ok_status();
}

}  // namespace uno::train
