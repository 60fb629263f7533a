#include "pipeline/stage_worker.hpp"

#include <cassert>
#include <string>
#include <system_error>

namespace uno::pipeline {
namespace {

constexpr SlotIndex kRunJob = 0;

}  // namespace

Status StageWorker::start(StageJob& job, bool threaded, StageThreadHook* hook) {
  stop();
  job_ = &job;
  if (!threaded) return ok_status();
  try {
    thread_ = std::thread([this, hook] {
      if (hook != nullptr) hook->on_stage_start(Stage::kBackend);
      loop();
    });
  } catch (const std::system_error& e) {
    // Configuration time, not per frame: turned into a value at once.
    return runtime_error(std::string("back-end: cannot start its stage thread (") + e.what() + ")");
  }
  return ok_status();
}

void StageWorker::submit() {
  assert(job_ != nullptr && !in_flight_);
  in_flight_ = true;
  if (!thread_.joinable()) {
    job_->run();
    return;
  }
  requests_.push_wait(kRunJob);
}

void StageWorker::wait() {
  if (!in_flight_) return;
  in_flight_ = false;
  if (thread_.joinable()) (void)done_.pop_wait();
}

void StageWorker::stop() {
  if (!thread_.joinable()) return;
  wait();
  requests_.push_wait(kEndOfStream);
  thread_.join();
}

void StageWorker::loop() {
  while (requests_.pop_wait() != kEndOfStream) {
    job_->run();
    done_.push_wait(kRunJob);
  }
}

}  // namespace uno::pipeline
