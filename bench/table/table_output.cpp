#include "table_output.hpp"

#include <cerrno>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

namespace uno::bench {
namespace {

// ---- formatting helpers ------------------------------------------------------

std::string format(const char* fmt, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, fmt, value);
  return buffer;
}

std::string ratio(double numerator, double denominator) {
  return denominator > 0 ? format("%.3f", numerator / denominator) : "-";
}

std::string resolution(const RunMetrics& m) { return std::to_string(m.width) + "x" + std::to_string(m.height); }

std::string allocations(const RunMetrics& m) {
  if (!m.allocations_counted) return "n/a";
  if (m.counted_frames == 0) return "- (no frame after warm-up)";
  return format("%.1f", m.allocations_per_frame);
}

// Why an ATE is missing goes under the table (print_notes), not into the cell.
// Five decimals: the dev renders are scored in tenths of a millimetre.
std::string ate(const RunMetrics& m) { return m.has_ate ? format("%.5f", m.ate_rmse_m) : "- (see below)"; }

std::string kitti(const RunMetrics& m) {
  if (!m.has_kitti) return "-";
  return format("%.2f", m.kitti_t_err_percent) + " / " + format("%.2f", m.kitti_r_err_deg_per_100m);
}

// ---- the Markdown table --------------------------------------------------------

using Cells = std::vector<std::string>;

const Cells kHeader = {"sequence",       "frames",          "resolution",     "CPU ms/frame median / p99",
                       "wall ms/frame median / p99",        "real-time factor", "peak RSS MB: total / less frames / pipeline",
                       "allocs/frame",   "ATE m (Sim3)",    "KITTI t_err % / r_err deg/100m",
                       "OpenCV CPU ms/frame median", "OpenCV ATE m", "ms uno/OpenCV", "ATE uno/OpenCV"};

Cells uno_cells(const BenchRow& row) {
  const RunMetrics& m = row.uno;
  return {row.sequence,
          std::to_string(m.frames),
          resolution(m),
          format("%.2f", m.cpu_ms_median) + " / " + format("%.2f", m.cpu_ms_p99),
          format("%.2f", m.wall_ms_median) + " / " + format("%.2f", m.wall_ms_p99),
          format("%.1f", m.realtime_factor),
          format("%.1f", m.peak_rss_mb) + " / " + format("%.1f", m.peak_rss_mb - m.frames_mb) + " / " +
              format("%.1f", m.pipeline_rss_mb),
          allocations(m),
          ate(m),
          kitti(m)};
}

Cells baseline_cells(const BenchRow& row) {
  if (!row.baseline) return {"-", "-", "-", "-"};
  const RunMetrics& b = *row.baseline;
  if (!b.ok) return {std::string("failed: ") + b.error, "-", "-", "-"};
  const std::string ate_ratio = row.uno.has_ate && b.has_ate ? ratio(row.uno.ate_rmse_m, b.ate_rmse_m) : "-";
  return {format("%.2f", b.cpu_ms_median), ate(b), ratio(row.uno.cpu_ms_median, b.cpu_ms_median), ate_ratio};
}

void print_cells(const Cells& cells, std::FILE* out) {
  std::fputs("|", out);
  for (const std::string& cell : cells) std::fprintf(out, " %s |", cell.c_str());
  std::fputs("\n", out);
}

// ---- JSON and CSV: every field of RunMetrics -----------------------------------

struct Field {
  const char* name;
  std::function<std::string(const RunMetrics&)> value;  // already JSON/CSV-safe
};

std::string num(double v) { return format("%.6g", v); }
std::string integer(std::uint64_t v) { return std::to_string(v); }
std::string boolean(bool v) { return v ? "true" : "false"; }

const std::vector<Field>& fields() {
  static const std::vector<Field> kFields = {
      {"ok", [](const RunMetrics& m) { return boolean(m.ok); }},
      {"frames", [](const RunMetrics& m) { return integer(m.frames); }},
      {"with_pose", [](const RunMetrics& m) { return integer(m.with_pose); }},
      {"width", [](const RunMetrics& m) { return integer(static_cast<std::uint64_t>(m.width)); }},
      {"height", [](const RunMetrics& m) { return integer(static_cast<std::uint64_t>(m.height)); }},
      {"cpu_ms_median", [](const RunMetrics& m) { return num(m.cpu_ms_median); }},
      {"cpu_ms_p99", [](const RunMetrics& m) { return num(m.cpu_ms_p99); }},
      {"wall_ms_median", [](const RunMetrics& m) { return num(m.wall_ms_median); }},
      {"wall_ms_p99", [](const RunMetrics& m) { return num(m.wall_ms_p99); }},
      {"duration_s", [](const RunMetrics& m) { return num(m.duration_s); }},
      {"processing_wall_s", [](const RunMetrics& m) { return num(m.processing_wall_s); }},
      {"realtime_factor", [](const RunMetrics& m) { return num(m.realtime_factor); }},
      {"allocations_counted", [](const RunMetrics& m) { return boolean(m.allocations_counted); }},
      {"allocations", [](const RunMetrics& m) { return integer(m.allocations); }},
      {"counted_frames", [](const RunMetrics& m) { return integer(m.counted_frames); }},
      {"allocations_per_frame", [](const RunMetrics& m) { return num(m.allocations_per_frame); }},
      {"frames_mb", [](const RunMetrics& m) { return num(m.frames_mb); }},
      {"rss_start_mb", [](const RunMetrics& m) { return num(m.rss_start_mb); }},
      {"peak_rss_mb", [](const RunMetrics& m) { return num(m.peak_rss_mb); }},
      {"pipeline_rss_mb", [](const RunMetrics& m) { return num(m.pipeline_rss_mb); }},
      // What the process would peak at streaming its frames instead of holding them all.
      {"peak_rss_less_frames_mb", [](const RunMetrics& m) { return num(m.peak_rss_mb - m.frames_mb); }},
      {"has_ate", [](const RunMetrics& m) { return boolean(m.has_ate); }},
      {"ate_rmse_m", [](const RunMetrics& m) { return num(m.ate_rmse_m); }},
      {"ate_scale", [](const RunMetrics& m) { return num(m.ate_scale); }},
      {"ate_pairs", [](const RunMetrics& m) { return integer(m.ate_pairs); }},
      {"gt_length_m", [](const RunMetrics& m) { return num(m.gt_length_m); }},
      {"has_kitti", [](const RunMetrics& m) { return boolean(m.has_kitti); }},
      {"kitti_t_err_percent", [](const RunMetrics& m) { return num(m.kitti_t_err_percent); }},
      {"kitti_r_err_deg_per_100m", [](const RunMetrics& m) { return num(m.kitti_r_err_deg_per_100m); }},
  };
  return kFields;
}

// Sequence names and error messages are the only free text.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += (static_cast<unsigned char>(c) < 0x20) ? ' ' : c;
  }
  return out + "\"";
}

void write_json_run(const RunMetrics& m, std::FILE* f) {
  std::fputs("{", f);
  for (const Field& field : fields()) std::fprintf(f, "\"%s\": %s, ", field.name, field.value(m).c_str());
  if (m.has_stages) {
    // Per VO stage: runs, ms per run (median, p99, max), total ms, mean ms per frame.
    std::fputs("\"stages\": {", f);
    for (int s = 0; s < kVoStageCount; ++s) {
      const StageTiming& t = m.stages[static_cast<std::size_t>(s)];
      const double per_frame = m.frames > 0 ? t.total_ms / static_cast<double>(m.frames) : 0.0;
      std::fprintf(f,
                   "%s\"%s\": {\"runs\": %llu, \"ms_median\": %.4f, \"ms_p99\": %.4f, \"ms_max\": %.4f, "
                   "\"ms_total\": %.3f, \"ms_per_frame\": %.4f}",
                   s > 0 ? ", " : "", to_string(static_cast<VoStage>(s)), static_cast<unsigned long long>(t.runs),
                   t.median_ms, t.p99_ms, t.max_ms, t.total_ms, per_frame);
    }
    std::fputs("}, ", f);
  }
  std::fprintf(f, "\"accuracy_note\": %s, \"error\": %s}", quoted(m.accuracy_note).c_str(), quoted(m.error).c_str());
}

Status io_error(const std::string& path) { return input_error(path + ": " + std::strerror(errno)); }

struct File {
  explicit File(const std::string& path) : f(std::fopen(path.c_str(), "w")) {}
  ~File() {
    if (f != nullptr) std::fclose(f);
  }
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  std::FILE* f;
};

Status close_checked(File* file, const std::string& path) {
  const bool failed = std::ferror(file->f) != 0;
  const int closed = std::fclose(file->f);
  file->f = nullptr;
  return failed || closed != 0 ? io_error(path) : ok_status();
}

void print_notes(const BenchReport& report, std::FILE* out) {
  for (const BenchRow& row : report.rows) {
    for (const auto& [name, m] : {std::pair{"uno", &row.uno}, std::pair{"OpenCV", row.baseline ? &*row.baseline : nullptr}}) {
      if (m != nullptr && m->ok && !m->has_ate) std::fprintf(out, "\n%s, %s: no ATE: %s\n", row.sequence.c_str(), name, m->accuracy_note);
    }
  }
}

}  // namespace

void print_markdown_table(const BenchReport& report, std::FILE* out) {
  print_cells(kHeader, out);
  print_cells(Cells(kHeader.size(), "---"), out);
  for (const BenchRow& row : report.rows) {
    if (!row.uno.ok) {
      Cells cells(kHeader.size(), "-");
      cells[0] = row.sequence;
      cells[1] = std::string("failed: ") + row.uno.error;
      print_cells(cells, out);
      continue;
    }
    Cells cells = uno_cells(row);
    const Cells extra = baseline_cells(row);
    cells.insert(cells.end(), extra.begin(), extra.end());
    print_cells(cells, out);
  }
  print_notes(report, out);
}

Status write_json(const BenchReport& report, const std::string& path) {
  File file(path);
  if (file.f == nullptr) return io_error(path);
  std::fprintf(file.f, "{\"warmup_frames\": %zu, \"baseline_note\": %s, \"rows\": [\n", report.warmup_frames,
               quoted(report.baseline_note).c_str());
  for (std::size_t i = 0; i < report.rows.size(); ++i) {
    const BenchRow& row = report.rows[i];
    std::fprintf(file.f, "  {\"sequence\": %s, \"uno\": ", quoted(row.sequence).c_str());
    write_json_run(row.uno, file.f);
    std::fputs(", \"opencv\": ", file.f);
    if (row.baseline) {
      write_json_run(*row.baseline, file.f);
    } else {
      std::fputs("null", file.f);
    }
    std::fprintf(file.f, "}%s\n", i + 1 < report.rows.size() ? "," : "");
  }
  std::fputs("]}\n", file.f);
  return close_checked(&file, path);
}

Status write_csv(const BenchReport& report, const std::string& path) {
  File file(path);
  if (file.f == nullptr) return io_error(path);
  std::fputs("sequence,pipeline", file.f);
  for (const Field& field : fields()) std::fprintf(file.f, ",%s", field.name);
  std::fputs(",accuracy_note,error\n", file.f);
  // One line per (sequence, pipeline): the same columns for both.
  auto line = [&](const std::string& sequence, const char* pipeline, const RunMetrics& m) {
    std::fprintf(file.f, "%s,%s", quoted(sequence).c_str(), pipeline);
    for (const Field& field : fields()) std::fprintf(file.f, ",%s", field.value(m).c_str());
    std::fprintf(file.f, ",%s,%s\n", quoted(m.accuracy_note).c_str(), quoted(m.error).c_str());
  };
  for (const BenchRow& row : report.rows) {
    line(row.sequence, "uno", row.uno);
    if (row.baseline) line(row.sequence, "opencv", *row.baseline);
  }
  return close_checked(&file, path);
}

}  // namespace uno::bench
