// `swarmsense view`: one self-contained HTML page that plays a recorded trial in the browser
// (src/record/viewer_template.html: plain JavaScript and a canvas, no library, works offline
// from file://).
//
// The page embeds the recording's data as JSON (names, sizes, constants) and as binary arrays
// in <script type="application/octet-stream"> elements, each little-endian, byte-shuffled,
// deflated (zlib) and base64-encoded, (steps, entities) arrays transposed: positions and task
// objects as float32, indices as int32, counters as float64. Each robot's inputs, outputs and
// hidden states are one float32 block of (steps, inputs + outputs + hidden), placed after the
// page's script (the page plays while the browser still parses them) and inflated only when
// that robot is clicked.
#pragma once

#include <string>

#include "src/record/trial_recording.h"

namespace swarmsense {

// The page for `recording`, titled `title`; reads the template from the source tree (throws
// InputError naming it when it is missing).
std::string ViewerPage(const TrialRecording& recording, const std::string& title);

}  // namespace swarmsense
