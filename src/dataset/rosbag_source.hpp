// RosbagSource: the images of one topic of a ROS 1 bag (format 2.0) as a
// replay-mode FrameSource: `uno run FILE.bag [--image-topic T] [--calib F]`.
//
// Our own reader of the format (rosbag_records.hpp), not Debian's
// librosbag-storage: that one pulls in roscpp's serialisation, console
// bridge, Boost and a ROS environment, for the few records read here.
//
// open() reads the index at the end of the file (connections, chunk
// infos), picks the topic (the one image topic, or --image-topic), checks
// every chunk holding it (uncompressed: a bz2 or lz4 chunk is refused,
// naming the compression) and sizes the one chunk buffer for the largest;
// next() reads each such chunk with one fread and decodes its messages of
// the topic in file order (ros_image.hpp), so replaying allocates nothing
// per frame for raw images (a CompressedImage's codec allocates as it
// does for a file). A frame's time is its header's stamp (the record's
// time where the stamp is zero).
//
// A bag cut short (no index at its end: a power loss while recording, or
// a copy that stopped) or damaged fails with kInput, naming the byte; a
// missing topic is kUsage and lists the bag's topics and types.
//
// Without --calib the calibration is the bag's sensor_msgs/CameraInfo
// (camera_info(), read once at open: ros_camera_info.hpp).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dataset/ros_image.hpp"
#include "io/c_file.hpp"
#include "uno/camera/camera.hpp"
#include "uno/frame_source.hpp"
#include "uno/image.hpp"
#include "uno/result.hpp"

namespace uno::dataset {

// True for a path that names a bag (".bag") or a file starting with the bag magic.
bool looks_like_rosbag(const std::string& path);

class RosbagSource final : public FrameSource {
 public:
  // image_topic empty: the bag's one sensor_msgs/Image or CompressedImage topic.
  static Result<std::unique_ptr<RosbagSource>> open(const std::string& path, const std::string& image_topic);

  // The first image's size, for a calibration file without one.
  int first_width() const { return first_width_; }
  int first_height() const { return first_height_; }
  // The calibration in the bag: the first message of its
  // sensor_msgs/CameraInfo topic (the image topic's sibling camera_info,
  // else the bag's only one); nullopt when the bag has none.
  Result<std::optional<CameraIntrinsics>> camera_info() const;
  const std::string& camera_info_topic() const { return camera_info_topic_; }
  // The calibration (--calib, or camera_info()); its size must be the images'.
  Status use_calibration(const Camera& camera);

  SourceMode mode() const override { return SourceMode::kReplay; }
  const Camera& camera() const override { return *camera_; }
  std::string describe() const override;
  std::optional<std::uint64_t> frame_count() const override { return frames_; }
  Result<std::optional<Frame>> next() override;

 private:
  struct Chunk {
    std::uint64_t data_offset = 0;  // the chunk's records in the file
    std::uint32_t data_bytes = 0;
  };
  RosbagSource(io::CFile file, std::string path);
  Status read_index(std::uint64_t file_bytes, const std::string& image_topic);
  Status read_chunks(const std::vector<std::uint64_t>& positions, std::uint64_t file_bytes);
  void pick_camera_info(const std::vector<std::pair<std::uint32_t, std::string>>& info_topics);
  Result<bool> load_next_chunk();
  Result<std::optional<Frame>> next_message();

  io::CFile file_;
  std::string path_;
  std::string topic_, type_;
  RosImageType image_type_ = RosImageType::kImage;
  std::vector<std::uint32_t> connections_;  // of the topic
  std::vector<Chunk> chunks_;               // holding the topic, in file order
  std::string camera_info_topic_;           // empty: none
  std::vector<std::uint32_t> camera_info_connections_;
  std::uint64_t camera_info_chunk_ = 0;  // the first chunk holding it (its position)
  std::uint64_t file_bytes_ = 0;
  std::uint64_t frames_ = 0;
  std::vector<std::uint8_t> chunk_;  // the records of the current chunk, sized at open
  std::size_t chunk_index_ = 0, chunk_bytes_ = 0, chunk_at_ = 0;
  bool chunk_loaded_ = false;
  std::uint64_t next_index_ = 0;
  TimeNs last_t_ns_ = 0;
  Image image_;
  std::optional<Camera> camera_;  // set by use_calibration before the run
  int first_width_ = 0, first_height_ = 0;
  std::optional<Error> failure_;  // sticky once the bag is found damaged
};

}  // namespace uno::dataset
