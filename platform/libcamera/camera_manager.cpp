#include "libcamera/camera_manager.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <cstdlib>
#include <cstring>
#include <mutex>

#include "libcamera/libcamera_source.hpp"

namespace uno::platform {
namespace {

bool is_index(const std::string& spec) {
  if (spec.empty() || spec.size() > 3) return false;
  for (char c : spec) {
    if (c < '0' || c > '9') return false;
  }
  return true;
}

std::string cameras_text(const std::vector<std::shared_ptr<libcamera::Camera>>& cameras) {
  if (cameras.empty()) return "libcamera finds no camera";
  std::string text = "cameras:";
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    text += std::string(i == 0 ? " " : ", ") + kLibcameraPrefix + std::to_string(i) + " = '" + cameras[i]->id() + "'";
  }
  return text;
}

// A media device another process has locked, or "". libcamera locks every
// media device of a camera's pipeline (lockf) while a program has acquired
// it, and a pipeline handler that meets such a device while enumerating
// cannot set up its links and creates no camera: the camera in use is then
// simply missing from the list, which must read as "busy", not "no such".
std::string media_device_locked_elsewhere() {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator("/dev", ec)) {
    const std::string path = entry.path().string();
    if (entry.path().filename().string().rfind("media", 0) != 0) continue;
    const int fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) continue;
    // F_TEST: 0 when unlocked or locked by this process.
    const bool locked = lockf(fd, F_TEST, 0) != 0 && (errno == EACCES || errno == EAGAIN);
    ::close(fd);
    if (locked) return path;
  }
  return "";
}

}  // namespace

Result<std::shared_ptr<libcamera::CameraManager>> shared_camera_manager() {
  static std::mutex mutex;
  static std::weak_ptr<libcamera::CameraManager> shared;
  std::lock_guard<std::mutex> lock(mutex);
  if (auto manager = shared.lock()) return manager;
  // libcamera reads its log levels from the environment when its logger
  // starts (with the manager); no overwrite: a user's setting wins. Called
  // from the thread that opens the camera, before libcamera has threads.
  setenv("LIBCAMERA_LOG_LEVELS", "*:ERROR", 0);
  auto manager = std::make_shared<libcamera::CameraManager>();
  const int ret = manager->start();
  if (ret != 0) return runtime_error(std::string("libcamera: cannot start the camera manager: ") + std::strerror(-ret));
  // Stopped before it is destroyed (libcamera asks for that order).
  std::shared_ptr<libcamera::CameraManager> started(manager.get(), [manager](libcamera::CameraManager*) mutable {
    manager->stop();
    manager.reset();
  });
  shared = started;
  return started;
}

Result<std::shared_ptr<libcamera::Camera>> find_camera(libcamera::CameraManager& manager, const std::string& spec) {
  const auto cameras = manager.cameras();
  if (is_index(spec)) {
    const auto index = static_cast<std::size_t>(std::atoi(spec.c_str()));
    if (index < cameras.size()) return cameras[index];
  } else if (auto camera = manager.get(spec)) {
    return camera;
  }
  const std::string locked = media_device_locked_elsewhere();
  if (!locked.empty()) {
    return runtime_error("libcamera camera '" + spec + "' is busy or missing: " + locked +
                         " is locked by another program, whose camera libcamera then does not list (" + cameras_text(cameras) + ")");
  }
  return input_error("no libcamera camera '" + spec + "' (" + cameras_text(cameras) + "); `uno cameras` lists the attached ones");
}

}  // namespace uno::platform
