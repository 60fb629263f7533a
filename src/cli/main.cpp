// uno: the command-line front door. Subcommands:
//   uno run [SOURCE] [options]   odometry on a dataset, synthetic sequence, ...
//   uno record [SOURCE] OUT.unolog [options]   a source into a replay log
//   uno cameras                  the attached cameras and their formats
//   uno eval EST GT [options]    trajectory accuracy (ATE, RPE, KITTI)
//   uno perturb SOURCE OUT [options]   a perturbed copy of a sequence
//   uno --version | --help
#include <cstdio>
#include <cstring>

#include "cli/cameras_command.hpp"
#include "cli/perturb_command.hpp"
#include "cli/record_command.hpp"
#include "cli/run_command.hpp"
#include "eval/eval_command.hpp"

namespace {

constexpr const char* kUsage =
    "usage: uno <command> [options]\n"
    "\n"
    "commands:\n"
    "  run [SOURCE] [--calib FILE] [--out TRAJ.txt] [--format tum|kitti] [--max-frames N]\n"
    "      [--threads N] [--config FILE] [--depth-prior none|learned|FOLDER] [--quiet] [--stats] [--realtime]\n"
    "      [--pixel-format GREY|YUYV|NV12|MJPG] [--size WxH] [--fps N]\n"
    "      [--camera-height M] [--mavlink udp:HOST:PORT|serial:DEVICE:BAUD [--mavlink-system ID] [--mavlink-component "
    "ID]]\n"
    "      [--graph chain|dense|gumbel] [--graph-samples N] [--foxglove [HOST:]PORT [--foxglove-wait]]\n"
    "      SOURCE: a dataset folder (shared, TUM RGB-D, EuRoC, KITTI layouts), a replay log (FILE.unolog),\n"
    "      a ROS 1 bag (FILE.bag [--image-topic T], sensor_msgs/Image or CompressedImage; calibration from\n"
    "      --calib or its sensor_msgs/CameraInfo topic),\n"
    "      synthetic:car|drone|handheld|rotation or a camera: /dev/videoN (V4L2), libcamera:INDEX or\n"
    "      libcamera:ID;\n"
    "      none: the built-in synthetic sequence.\n"
    "      Images up to 2048x1536 px (buffers of fixed size): rotate a portrait 1080x1920 video to landscape\n"
    "      (and its calibration with it) or scale larger images down.\n"
    "      --pixel-format, --size, --fps: camera capture format (default: the cheapest to convert, 640x480;\n"
    "      libcamera: its format names, e.g. R8, NV12, YUYV, BGR888; no --fps).\n"
    "      --out: a trajectory file (TUM or KITTI text), or RUN.mcap: an MCAP file of the live view's channels\n"
    "      (poses, path, tracking states; the image, its features, calibration and stage times at 5 Hz).\n"
    "      --threads 1: every stage inline; 2: capture | VO + output; 3: capture | VO | output;\n"
    "      4: capture | front-end | back-end | output (N > 4 behaves as 4). --stats: per-stage latency table.\n"
    "      --graph: which keyframe pairs of the window get a relative-pose edge in the bundle adjustment\n"
    "      (chain: none, the default; dense: every pair; gumbel: the pairs the model's graph scorer keeps,\n"
    "      with --graph-samples N > 1 by the majority of N seeded Gumbel draws).\n"
    "      --realtime: SCHED_FIFO, CPU affinity and mlockall for the stage threads (warns if not permitted).\n"
    "      [--model FILE.unomodel] [--experts geometric|learned|moe|all] [--learned-experts N] [--expert-plot F.svg]\n"
    "      --model: the learned networks (default: the model built in, if any); --experts: which pose experts\n"
    "      (moe: the gate picks one per pair; all: run every one, report how they differ); --learned-experts:\n"
    "      only the first N; --expert-plot: how often each expert was chosen, by motion (SVG).\n"
    "      --depth-prior: none (the default), learned (the model's int8 depth network on keyframes; a model\n"
    "      holding only a depth network leaves the experts geometric) or a folder of depth maps.\n"
    "      --camera-height M: poses in metres from the ground plane under a camera M metres above it.\n"
    "      --mavlink: ODOMETRY to a flight controller (needs a scale source: --camera-height; ids default 1, 197).\n"
    "      --foxglove: a live view for the Foxglove app (WebSocket, foxglove.websocket.v1): /uno/pose, /uno/path,\n"
    "      /uno/state, /uno/image, /uno/features, /uno/camera_info, /uno/stages; PORT alone listens on every\n"
    "      interface. --foxglove-wait: start once a client subscribed.\n"
    "  record [SOURCE] OUT.unolog [--max-frames N] [--calib FILE] [--quiet] [--pixel-format F] [--size WxH] [--fps N]\n"
    "      writes the frames of SOURCE (as for run) into a replay log that `uno run OUT.unolog` replays.\n"
    "  cameras\n"
    "      lists the attached cameras (V4L2, then libcamera) with their pixel formats and sizes.\n"
    "  eval EST GT [--format tum|kitti] [--no-scale] [--rpe-delta N] [--max-dt S] [--plot FILE.svg]\n"
    "  perturb SOURCE OUT [--every N] [--blur SIGMA:PERIOD] [--noise SIGMA] [--gain G:FROM:COUNT]\n"
    "      [--black FROM:COUNT] [--uniform FROM:COUNT] [--static FROM:COUNT] [--seed S] [--force]\n"
    "      writes a perturbed copy of SOURCE (a folder in the shared layout or synthetic:PROFILE) with its\n"
    "      calibration and ground truth into the new folder OUT (--force: replace OUT). Frame numbers count\n"
    "      the kept frames (after --every N). --blur: Gaussian blur of SIGMA px on every PERIOD-th frame;\n"
    "      --noise: Gaussian noise of SIGMA grey levels on every frame (--seed S); --gain: brightness x G on\n"
    "      COUNT frames from FROM; --black, --uniform: black or near-uniform frames; --static: frames of pure\n"
    "      noise (uniform grey levels, --seed S). OUT/perturbations.txt\n"
    "      says what each frame got.\n"
    "\n"
    "exit codes: 0 success, 2 usage/configuration error, 3 input error, 4 runtime failure (camera busy, lost "
    "mid-stream, ...)\n";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  const char* command = argv[1];
  if (std::strcmp(command, "--help") == 0 || std::strcmp(command, "-h") == 0 || std::strcmp(command, "help") == 0) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (std::strcmp(command, "--version") == 0 || std::strcmp(command, "version") == 0) {
    std::printf("uno %s\n", UNO_VERSION_STRING);
    return 0;
  }
  // `uno COMMAND --help` (anywhere on the line): the usage, which documents every command's options.
  for (int i = 2; i < argc; ++i) {
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::fputs(kUsage, stdout);
      return 0;
    }
  }
  if (std::strcmp(command, "run") == 0) return uno::cli::run_command(argc - 1, argv + 1, stdout, stderr);
  if (std::strcmp(command, "record") == 0) return uno::cli::record_command(argc - 1, argv + 1, stdout, stderr);
  if (std::strcmp(command, "cameras") == 0) return uno::cli::cameras_command(argc - 1, argv + 1, stdout, stderr);
  if (std::strcmp(command, "perturb") == 0) return uno::cli::perturb_command(argc - 1, argv + 1, stdout, stderr);
  if (std::strcmp(command, "eval") == 0) return uno::eval_command(argc - 1, argv + 1, stdout, stderr);
  std::fprintf(stderr, "uno: unknown command '%s'\n\n%s", command, kUsage);
  return 2;
}
