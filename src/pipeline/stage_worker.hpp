// StageWorker: one job, run on a stage thread of its own while the thread
// that submitted it goes on with other work, then collected at a point the
// submitter chooses. The back-end stage uses it: the window bundle
// adjustment of keyframe k runs while the front-end builds the pyramid of
// frame k + 1 and tracks its features.
//
//   worker.start(job, threaded)   once, at configuration time
//   ... fill the job's input ...  (submitter thread only)
//   worker.submit()               hand it over
//   ... other work ...            (the job's data is the worker's now)
//   worker.wait()                 the job has run; its output is visible
//
// Determinism: the submitter collects the result at a fixed point of its
// own program (not "whenever it is ready"), so what it computes afterwards
// does not depend on how fast the worker was. Threaded or not, the job
// runs on the same input and its output is applied at the same point: the
// same bits.
//
// Synchronisation: two SpscRings of capacity 2 (submit -> worker, worker ->
// submitter). A ring's release push and acquire pop make every write the
// job's input had before submit() visible to run(), and every write run()
// made visible after wait(). No mutex; blocking waits are futexes (C++20
// atomic wait). One job in flight: submit() before the previous wait() is
// a programming error (asserted).
#pragma once

#include <thread>

#include "pipeline/spsc_ring.hpp"
#include "pipeline/stage_thread_hook.hpp"
#include "uno/result.hpp"

namespace uno::pipeline {

class StageJob {
 public:
  virtual ~StageJob() = default;
  // Runs on the worker thread (or inline in submit()); must not throw.
  virtual void run() = 0;
};

class StageWorker {
 public:
  StageWorker() = default;
  StageWorker(const StageWorker&) = delete;
  StageWorker& operator=(const StageWorker&) = delete;
  ~StageWorker() { stop(); }

  // job: not owned, must outlive the worker. threaded = false: submit()
  // runs the job at once in the caller (--threads below the back-end's).
  // hook (optional, not owned, must outlive the thread): called on the
  // thread as it starts, with Stage::kBackend. Fails (as a value) when the
  // thread cannot be started.
  Status start(StageJob& job, bool threaded, StageThreadHook* hook = nullptr);
  void submit();
  void wait();
  bool in_flight() const { return in_flight_; }
  bool threaded() const { return thread_.joinable(); }
  // Joins the thread (after collecting a job still in flight).
  void stop();

 private:
  void loop();

  using Ring = SpscRing<2>;
  StageJob* job_ = nullptr;
  bool in_flight_ = false;  // submitter's view only
  Ring requests_;
  Ring done_;
  std::thread thread_;
};

}  // namespace uno::pipeline
