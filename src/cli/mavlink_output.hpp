// `uno run --mavlink LINK`: the pose sink that sends ODOMETRY to a flight
// controller (platform/mavlink_link), behind a CLI-side handle so that
// run_command names no platform header and builds where the platform has
// no MAVLink link (open fails there with a usage error).
#pragma once

#include <memory>
#include <string>

#include "uno/pose_sink.hpp"
#include "uno/result.hpp"

namespace uno::cli {

struct MavlinkOptions {
  std::string link;        // udp:HOST:PORT or serial:DEVICE:BAUD
  int system_id = 1;       // the vehicle's MAVLink system (a companion computer shares it)
  int component_id = 197;  // MAV_COMP_ID_VISUAL_INERTIAL_ODOMETRY
};

class MavlinkOutput {
 public:
  virtual ~MavlinkOutput() = default;
  virtual PoseSink& sink() = 0;
  // What was sent and dropped, for the run's summary.
  virtual std::string summary() const = 0;
};

Result<std::unique_ptr<MavlinkOutput>> open_mavlink_output(const MavlinkOptions& options);

}  // namespace uno::cli
