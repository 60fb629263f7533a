#include "cli/mavlink_output.hpp"

#ifdef UNO_HAVE_MAVLINK
#include "mavlink_link/mavlink_sink.hpp"
#endif

namespace uno::cli {

#ifdef UNO_HAVE_MAVLINK
namespace {

class PlatformMavlinkOutput final : public MavlinkOutput {
 public:
  explicit PlatformMavlinkOutput(std::unique_ptr<platform::MavlinkSink> sink) : sink_(std::move(sink)) {}
  PoseSink& sink() override { return *sink_; }
  std::string summary() const override { return sink_->summary(); }

 private:
  std::unique_ptr<platform::MavlinkSink> sink_;
};

}  // namespace

Result<std::unique_ptr<MavlinkOutput>> open_mavlink_output(const MavlinkOptions& options) {
  auto spec = platform::parse_link_spec(options.link);
  if (!spec) return spec.error();
  mavlink::Endpoint from;
  from.system_id = static_cast<std::uint8_t>(options.system_id);
  from.component_id = static_cast<std::uint8_t>(options.component_id);
  auto sink = platform::MavlinkSink::open(*spec, from);
  if (!sink) return sink.error();
  return std::unique_ptr<MavlinkOutput>(new PlatformMavlinkOutput(std::move(*sink)));
}

#else

Result<std::unique_ptr<MavlinkOutput>> open_mavlink_output(const MavlinkOptions&) {
  return usage_error("--mavlink is not available on this platform (platform/mavlink_link is Linux only)");
}

#endif

}  // namespace uno::cli
