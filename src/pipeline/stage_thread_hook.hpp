// The pipeline's stages and their thread hook are public (uno/stage_thread_hook.hpp):
// an application's hook serves the pipeline and the Odometry's back-end thread alike.
#pragma once

#include "uno/stage_thread_hook.hpp"

namespace uno::pipeline {

using uno::kStageCount;
using uno::Stage;
using uno::StageThreadHook;
using uno::to_string;

}  // namespace uno::pipeline
