// granvisc element --batch: the element test for a table of tensors (CSV, JSON lines, .npy).
#pragma once

#include <nlohmann/json.hpp>

#include "granvisc/element/element_scene.hpp"

namespace granvisc::app {

/// Read rq.batch, evaluate every row through element::BatchEvaluator, write the results in the
/// input's format (rq.batch_out or stdout); bad rows are reported on stderr by row number.
/// With --json (and --out) a summary document goes to stdout.
void run_element_batch(const element::Request& rq, const nlohmann::json& scene);

}  // namespace granvisc::app
