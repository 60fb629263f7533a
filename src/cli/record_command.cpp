#include "cli/record_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "cli/camera_source.hpp"
#include "cli/source_factory.hpp"
#include "io/input_guard.hpp"
#include "io/partial_output.hpp"
#include "io/unolog_format.hpp"
#include "io/unolog_writer.hpp"

namespace uno::cli {
namespace {

const std::vector<OptionSpec> kRecordOptions = with_camera_options({
    {"--calib", true},
    {"--max-frames", true},
    {"--quiet", false},
});

constexpr double kBytesPerMegabyte = 1024.0 * 1024.0;

struct RecordOptions {
  std::string source;  // empty: the built-in default, as for `uno run`
  std::string out_path;
  SourceOptions source_options;
  std::optional<std::uint64_t> max_frames;
  bool quiet = false;
};

int fail(std::FILE* err, const Error& error) {
  std::fprintf(err, "uno record: %s\n", error.message.c_str());
  return static_cast<int>(error.code);
}

Result<RecordOptions> parse_record_options(int argc, const char* const* argv) {
  auto parsed = parse_args(argc, argv, 1, kRecordOptions);
  if (!parsed) return parsed.error();
  const auto& positional = parsed->positional;
  if (positional.empty()) return usage_error("record needs an output file OUT.unolog (usage: uno record [SOURCE] OUT.unolog)");
  if (positional.size() > 2) return usage_error("record takes [SOURCE] OUT.unolog, got " + std::to_string(positional.size()) + " arguments");
  RecordOptions options;
  options.out_path = positional.back();
  if (positional.size() == 2) options.source = positional[0];
  // The extension guards against `uno record DIR` (OUT forgotten) or a
  // swapped SOURCE and OUT overwriting something that is not a log.
  if (std::filesystem::path(options.out_path).extension() != io::kUnologExtension) {
    return usage_error("the output '" + options.out_path + "' must end in " + io::kUnologExtension);
  }
  UNO_TRY(io::refuse_overwriting_input(options.out_path, options.source, "the output"));
  UNO_TRY(check_file_option(*parsed, "--calib"));
  options.source_options.calib_path = parsed->get("--calib").value_or("");
  read_camera_options(*parsed, options.source_options);
  options.quiet = parsed->has("--quiet");
  if (auto n = parsed->get("--max-frames")) {
    auto count = parse_integer("--max-frames", *n, 0, kNoUpperBound);
    if (!count) return count.error();
    options.max_frames = static_cast<std::uint64_t>(*count);
  }
  return options;
}

void print_progress(std::FILE* err, std::uint64_t frame, std::optional<std::uint64_t> total, std::uint64_t bytes) {
  const double megabytes = static_cast<double>(bytes) / kBytesPerMegabyte;
  if (total) {
    std::fprintf(err, "\r  frame %llu/%llu  %.1f MB ", static_cast<unsigned long long>(frame),
                 static_cast<unsigned long long>(*total), megabytes);
  } else {
    std::fprintf(err, "\r  frame %llu  %.1f MB ", static_cast<unsigned long long>(frame), megabytes);
  }
  std::fflush(err);
}

}  // namespace

int record_command(int argc, const char* const* argv, std::FILE* out, std::FILE* err) {
  auto options = parse_record_options(argc, argv);
  if (!options) return fail(err, options.error());

  auto opened = open_source(options->source, options->source_options);
  if (!opened) return fail(err, opened.error());
  FrameSource& source = *opened->source;
  if (!opened->warning.empty()) std::fprintf(err, "uno record: warning: %s\n", opened->warning.c_str());

  // Written as OUT.partial and renamed when closed (io/partial_output.hpp).
  auto writer = io::UnologWriter::create(io::partial_path(options->out_path), source.camera(), source.describe());
  if (!writer) return fail(err, writer.error());

  const std::optional<std::uint64_t> total =
      options->max_frames ? std::min(*options->max_frames, source.frame_count().value_or(*options->max_frames))
                          : source.frame_count();
  const bool progress = !options->quiet && isatty(fileno(err));
  if (!options->quiet) {
    std::fprintf(out, "source: %s\ncamera: %s\n", source.describe().c_str(), source.camera().describe().c_str());
  }

  const auto start = std::chrono::steady_clock::now();
  std::optional<Error> failure;        // the source's: the log so far is complete
  std::optional<Error> write_failure;  // the log's own: it is not
  std::uint64_t frames = 0;
  while (!total || frames < *total) {
    auto frame = source.next();
    if (!frame) {
      failure = frame.error();
      break;
    }
    if (!frame->has_value()) break;
    if (Status s = (*writer)->write(**frame); !s) {
      write_failure = s.error();
      break;
    }
    ++frames;
    if (progress) print_progress(err, frames, total, (*writer)->bytes_written());
  }
  // Closed on failure too: the records written so far form a valid log
  // (their count goes into the header), which is what a cut-short
  // recording should leave behind.
  const Status closed = (*writer)->close();
  if (write_failure || !closed) {
    const int code = fail(err, write_failure ? *write_failure : closed.error());
    std::fprintf(err, "uno record: %s\n", io::partial_kept_note(options->out_path, "the frames").c_str());
    return code;
  }
  if (Status s = io::publish_partial(options->out_path); !s) return fail(err, s.error());
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (progress) std::fprintf(err, "\n");

  const Camera& camera = source.camera();
  std::fprintf(out, "recorded %llu frames (%dx%d %s) to %s: %.1f MB in %.2f s (%.1f frames/s)\n",
               static_cast<unsigned long long>(frames), camera.width(), camera.height(),
               io::to_string(io::PixelFormat::kGray8), options->out_path.c_str(),
               static_cast<double>((*writer)->bytes_written()) / kBytesPerMegabyte, elapsed_s,
               elapsed_s > 0 ? static_cast<double>(frames) / elapsed_s : 0.0);
  print_skipped_frames(out, source);
  if (failure) return fail(err, *failure);
  return 0;
}

}  // namespace uno::cli
