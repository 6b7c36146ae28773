// A trace's pixels as the public Image's arrays, and back (save_image writes
// the same bytes `smoothrt render` does through the same encoders).
#pragma once

#include "render/aov.h"
#include "render/trace_backend.h"
#include "smoothrt/smoothrt.h"

namespace smoothrt::api {

// Fills the arrays `aov` holds (every one for Aov::All); the trace holds
// its rows of a frame `frame_height` rows tall.
Image image_from_trace(const TraceResult& trace, Aov aov, std::uint32_t frame_height);
// The pixels again, from whichever arrays `image` has (the rest left zero).
TraceResult trace_from_image(const Image& image);

}  // namespace smoothrt::api
